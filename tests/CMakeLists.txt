# Catch2 suites, one executable per layer; every TEST_CASE is a CTest test.
# Tests that read ../shared/data skip with a message when it is absent.
add_library(alidade_catch_main OBJECT catch_main.cpp)
target_link_libraries(alidade_catch_main PUBLIC Catch2::Catch2)

set(ALIDADE_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")

function(alidade_test_suite name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} $<TARGET_OBJECTS:alidade_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ALIDADE_SHARED_DATA_DIR="${ALIDADE_SHARED_DATA_DIR}"
    ALIDADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A hang (threads left waiting at a barrier) fails after 5 minutes instead
  # of holding CI.
  catch_discover_tests(${name} TEST_PREFIX "${folder}: " PROPERTIES TIMEOUT 300)
endfunction()

# The ordering tests analyse candidate orderings with CHOLMOD directly.
alidade_test_suite(alidade_base_tests base alidade::base)
alidade_test_suite(alidade_lsq_tests lsq alidade::lsq SuiteSparse::CHOLMOD)
alidade_test_suite(alidade_models_tests models alidade::models)
alidade_test_suite(alidade_io_tests io alidade::io)
alidade_test_suite(alidade_system_tests system alidade::io)
alidade_test_suite(alidade_nist_tests nist alidade::nist)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(install)

# The README's first command (tools/setup) compiles the program and what it
# links, a share of the translation units the second compiles:
# tools/count_translation_units configures both in temporary directories.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "build: the first command compiles at most 60 % of the translation units"
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/count_translation_units
                   --max-ratio 0.60)
endif()

# The layers' include graph points down (docs/architecture.md); each fixture
# plants one violation and shows that the check fails on it.
add_test(NAME "architecture: the include graph points down"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_graph.cmake)
function(include_graph_fixture name fixture expected)
  add_test(NAME "architecture: ${name} fails the check"
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/architecture/${fixture}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_graph.cmake)
  # CMake wraps the message at spaces: any run of blanks may be a new line.
  string(REPLACE " " "[ \n]+" expected "${expected}")
  set_tests_properties("architecture: ${name} fails the check" PROPERTIES
                       PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
include_graph_fixture("an upward include" upward_include
                      "lsq/upward.hpp includes alidade/models/block.hpp \\(lsq may not\\)")
include_graph_fixture("a detail header in a public lsq header" exposed_detail
                      "lsq/exposed.hpp includes alidade/lsq/detail/normal_equations.hpp \\(a public header of lsq exposes no detail\\)")
include_graph_fixture("a detail header in a benchmark" bench_detail
                      "bench/uses_detail.cpp includes alidade/lsq/detail/blas.hpp \\(lsq/detail/ is internal to lsq\\)")
include_graph_fixture("lsq in io/files" files_above_base
                      "io/files/uses_lsq.cpp includes alidade/lsq/problem.hpp \\(io/files may include only base\\)")
include_graph_fixture("a header without its alidade/ prefix" old_spelling
                      "models/old_spelling.cpp includes lsq/problem.hpp \\(spelled alidade/lsq/problem.hpp\\)")
