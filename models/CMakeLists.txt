# alidade::models: geometry, observation models, the block and its lsq problem, photogrammetric algorithms, the adjustment pipeline and the simulator (one subfolder each).
file(GLOB_RECURSE models_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(alidade_models ${models_sources})
add_library(alidade::models ALIAS alidade_models)
alidade_include_directory(alidade_models models PUBLIC)
target_link_libraries(alidade_models PUBLIC alidade::lsq PkgConfig::GeographicLib PRIVATE OpenMP::OpenMP_CXX)
