# alidade::lsq: the general sparse Gauss-Markov engine (knows nothing of photogrammetry); internals in detail/, CHOLMOD in detail/cholmod/
file(GLOB_RECURSE lsq_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(alidade_lsq ${lsq_sources})
add_library(alidade::lsq ALIAS alidade_lsq)
alidade_include_directory(alidade_lsq lsq PUBLIC)
target_link_libraries(alidade_lsq PUBLIC alidade::base Eigen3::Eigen PRIVATE SuiteSparse::CHOLMOD LAPACK::LAPACK OpenMP::OpenMP_CXX)
