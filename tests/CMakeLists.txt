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
  add_test(NAME "build: the first command compiles at most 63 % of the translation units"
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/count_translation_units
                   --max-ratio 0.63)
endif()

# The layers' include graph points down (docs/architecture.md); the fixture
# with an upward include shows that the check fails when it should.
add_test(NAME "architecture: the include graph points down"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_graph.cmake)
add_test(NAME "architecture: an upward include fails the check"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/architecture/upward_include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_graph.cmake)
set_tests_properties("architecture: an upward include fails the check" PROPERTIES
                     PASS_REGULAR_EXPRESSION "lsq/upward.hpp includes models/block.hpp \\(lsq may not\\)")
