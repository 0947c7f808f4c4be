# Benchmarks: built with the project, run by hand (see bench/README.md), never by the tests.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/ceres_bal.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ceres_aerial.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  set_target_properties(bench_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(bench_${name} PRIVATE alidade::io fmt::fmt)
endforeach()
# The NIST StRD problems (nist/).
target_link_libraries(bench_nist PRIVATE alidade::nist)
# The barrier and BLAS figures behind the factorisation's shared supernodes.
target_link_libraries(bench_shared_supernode_cost PRIVATE OpenMP::OpenMP_CXX LAPACK::LAPACK)

# The Ceres baseline of the BAL comparison (run_comparison.sh), when Ceres is installed.
# Ceres' FindSuiteSparse extends the project's SuiteSparse::CHOLMOD target
# (cmake/FindCHOLMOD.cmake) with the component targets it creates here, which
# are local to this folder; made global, the other folders can link them too.
find_package(Ceres QUIET)
if(Ceres_FOUND)
  foreach(target SuiteSparse::Config SuiteSparse::AMD SuiteSparse::CAMD SuiteSparse::CCOLAMD
                 SuiteSparse::COLAMD SuiteSparse::SPQR METIS::METIS)
    if(TARGET ${target})
      get_target_property(is_global ${target} IMPORTED_GLOBAL)
      if(NOT is_global)
        set_target_properties(${target} PROPERTIES IMPORTED_GLOBAL TRUE)
      endif()
    endif()
  endforeach()
  add_executable(ceres_bal ceres_bal.cpp)
  target_link_libraries(ceres_bal PRIVATE alidade::io Ceres::ceres fmt::fmt)
  # The Ceres baseline of the aerial-block comparison (run_aerial.sh).
  add_executable(ceres_aerial ceres_aerial.cpp)
  target_link_libraries(ceres_aerial PRIVATE alidade::io Ceres::ceres fmt::fmt)
else()
  message(STATUS "bench: Ceres not found (libceres-dev), ceres_bal and ceres_aerial are not built")
endif()
