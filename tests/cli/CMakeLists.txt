# Command-line tests of the `alidade` executable: a command with the output
# it must print (PASS_REGULAR_EXPRESSION), bad input with WILL_FAIL.

# bal: adjusts the smallest shared BAL problem (fewest observations) and prints the final cost.
set(bal_smallest "${ALIDADE_SHARED_DATA_DIR}/bal/problem-49-7776-pre.txt.bz2")
if(EXISTS "${bal_smallest}")
  add_test(NAME "cli: bal adjusts problem-49-7776-pre"
           COMMAND $<TARGET_FILE:alidade> bal "${bal_smallest}" --threads 2)
  set_tests_properties("cli: bal adjusts problem-49-7776-pre" PROPERTIES
    PASS_REGULAR_EXPRESSION "final cost: [0-9]\\.[0-9]+e\\+[0-9]+")
else()
  message(STATUS "cli tests: ${bal_smallest} absent, the bal adjustment test is skipped")
endif()

# bal: a file that ends before its last point coordinate is bad input (exit status 1).
add_test(NAME "cli: bal rejects a malformed file"
         COMMAND $<TARGET_FILE:alidade> bal "${CMAKE_CURRENT_SOURCE_DIR}/malformed_bal.txt")
set_tests_properties("cli: bal rejects a malformed file" PROPERTIES WILL_FAIL TRUE)
