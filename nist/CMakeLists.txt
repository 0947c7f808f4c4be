# alidade::nist: the NIST StRD nonlinear regression problems, the engine's check
# against certified results (the 27 functions, the curve-fit observation model,
# the dataset reader and the runner that scores a run). Used by the tests and
# the benchmarks only, so the program's build does not compile it.
file(GLOB nist_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(alidade_nist ${nist_sources})
add_library(alidade::nist ALIAS alidade_nist)
alidade_include_directory(alidade_nist nist PUBLIC)
target_link_libraries(alidade_nist PUBLIC alidade::models)
