# alidade::models: frames, rotations, cameras, observation models, the block and the simulator.
file(GLOB models_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(alidade_models ${models_sources})
add_library(alidade::models ALIAS alidade_models)
target_include_directories(alidade_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(alidade_models PUBLIC alidade::lsq PkgConfig::GeographicLib)
