# alidade::base: process-level policies below the engine (huge pages for large buffers, the allocation policy, the thread policy); knows nothing of least squares.
file(GLOB base_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(alidade_base ${base_sources})
add_library(alidade::base ALIAS alidade_base)
alidade_include_directory(alidade_base base PUBLIC)
target_link_libraries(alidade_base PRIVATE OpenMP::OpenMP_CXX)
