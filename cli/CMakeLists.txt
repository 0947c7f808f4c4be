# The `alidade` executable: thin sub-commands over io, models and lsq.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(alidade ${cli_sources})
alidade_include_directory(alidade cli PRIVATE)
target_link_libraries(alidade PRIVATE alidade::io CLI11::CLI11 fmt::fmt)
target_compile_definitions(alidade PRIVATE ALIDADE_VERSION="${PROJECT_VERSION}")
