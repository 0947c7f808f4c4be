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

# adjust: the calibration example converges (exit status 0) and reports its sigma0 and redundancy.
set(calibration_example "${PROJECT_SOURCE_DIR}/examples/calibration/calibration.adj")
add_test(NAME "cli: adjust the calibration example"
         COMMAND $<TARGET_FILE:alidade> adjust "${calibration_example}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration.out" --threads 2)
set_tests_properties("cli: adjust the calibration example" PROPERTIES
  PASS_REGULAR_EXPRESSION "sigma0 1\\.0[0-9]+, redundancy 2933, [0-9]+ iterations; written to")

# adjust: --threads beyond the processors runs on the processors, says so, and converges.
add_test(NAME "cli: adjust runs on at most the processors"
         COMMAND $<TARGET_FILE:alidade> adjust "${calibration_example}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration-threads.out" --threads 100000)
set_tests_properties("cli: adjust runs on at most the processors" PROPERTIES
  PASS_REGULAR_EXPRESSION
  "--threads 100000 but [0-9]+ processors: running on [0-9]+ threads.*sigma0 1\\.0[0-9]+, redundancy 2933")

# adjust: --factorization cholmod (CHOLMOD's numeric factorisation instead of the
# tree-parallel one) converges to the same sigma0 and redundancy
# (tests/system/factorization_test.cpp compares every number of result.json).
add_test(NAME "cli: adjust the calibration example with CHOLMOD's factorisation"
         COMMAND $<TARGET_FILE:alidade> adjust "${calibration_example}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration-cholmod.out" --threads 2
                 --factorization cholmod)
set_tests_properties("cli: adjust the calibration example with CHOLMOD's factorisation" PROPERTIES
  PASS_REGULAR_EXPRESSION "sigma0 1\\.0[0-9]+, redundancy 2933, [0-9]+ iterations; written to")

# adjust, bal: --factorization takes tree or cholmod only, and --help lists both.
add_test(NAME "cli: adjust rejects an unknown factorisation"
         COMMAND sh -c "\"$0\" adjust \"$1\" --out \"$2\" --factorization lu 2>&1; test $? -ne 0 && echo rejected"
                 $<TARGET_FILE:alidade> "${calibration_example}"
                 "${CMAKE_CURRENT_BINARY_DIR}/calibration-lu.out")
set_tests_properties("cli: adjust rejects an unknown factorisation" PROPERTIES
  PASS_REGULAR_EXPRESSION "--factorization.*rejected")
foreach(command adjust bal)
  add_test(NAME "cli: ${command} --help lists the factorisations"
           COMMAND $<TARGET_FILE:alidade> ${command} --help)
  set_tests_properties("cli: ${command} --help lists the factorisations" PROPERTIES
    PASS_REGULAR_EXPRESSION "--factorization[^\n]*tree[^\n]*cholmod")
endforeach()

# check: the calibration example validates, with the redundancy of the adjustment.
add_test(NAME "cli: check the calibration example"
         COMMAND $<TARGET_FILE:alidade> check "${calibration_example}")
set_tests_properties("cli: check the calibration example" PROPERTIES
  PASS_REGULAR_EXPRESSION "53 photos, 340 points.*redundancy 2933")

# georeference: every photo of the example is oriented from GPS/IMU alone and
# its six check points are compared (the given lever arm and boresight are
# the nominal, wrong ones, so the differences are decimetres to metres).
add_test(NAME "cli: georeference the calibration example"
         COMMAND $<TARGET_FILE:alidade> georeference "${calibration_example}")
set_tests_properties("cli: georeference the calibration example" PROPERTIES
  PASS_REGULAR_EXPRESSION "53 of 53 photos oriented.*Check points.*k6 +1[0-9].*RMS +[0-9.]+ +[0-9.]+ +[0-9.]+")

# simulate: the calibration spec gives the example's block.
add_test(NAME "cli: simulate the calibration spec"
         COMMAND $<TARGET_FILE:alidade> simulate
                 "${PROJECT_SOURCE_DIR}/examples/calibration/calibration.spec"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration.sim")
set_tests_properties("cli: simulate the calibration spec" PROPERTIES
  PASS_REGULAR_EXPRESSION "53 photos, 340 points, 2032 image observations")

# adjust: a malformed project is bad input.
set(malformed_project "${PROJECT_SOURCE_DIR}/tests/io/project/malformed/02_bad_number.adj")
add_test(NAME "cli: adjust rejects a malformed project"
         COMMAND $<TARGET_FILE:alidade> adjust "${malformed_project}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/malformed.out")
set_tests_properties("cli: adjust rejects a malformed project" PROPERTIES WILL_FAIL TRUE)

# adjust: a malformed project exits with status 1, names file:line, and creates no output directory.
add_test(NAME "cli: adjust writes nothing for a malformed project"
         COMMAND sh -c "rm -rf \"$1\"; \"$0\" adjust \"$2\" --out \"$1\" 2>&1; test $? -eq 1 && test ! -e \"$1\" && echo no-output"
                 $<TARGET_FILE:alidade> "${CMAKE_CURRENT_BINARY_DIR}/malformed-absent.out"
                 "${malformed_project}")
set_tests_properties("cli: adjust writes nothing for a malformed project" PROPERTIES
  PASS_REGULAR_EXPRESSION "02_bad_number\\.adj:2: .*no-output")

# test / compare: F-tests on a result.json read back. The fixture adjusts the
# calibration example into the build tree; its boresight is several
# arc-minutes, so "boresight = 0" is rejected, and a result compared with
# itself does not differ (T = 0).
set(tested_result_dir "${CMAKE_CURRENT_BINARY_DIR}/tested.out")
add_test(NAME "cli: adjust the calibration example for test and compare"
         COMMAND $<TARGET_FILE:alidade> adjust "${calibration_example}"
                 --out "${tested_result_dir}" --threads 2)
set_tests_properties("cli: adjust the calibration example for test and compare" PROPERTIES
  FIXTURES_SETUP calibration_result)

add_test(NAME "cli: test the boresight of the calibration example"
         COMMAND $<TARGET_FILE:alidade> test "${tested_result_dir}/result.json" mount.m1.boresight)
set_tests_properties("cli: test the boresight of the calibration example" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "mount\\.m1\\.boresight\\.kappa = 0.*T = [0-9.]+, F\\(1 - 0\\.001; 3, 2933\\).*decision: significant")

add_test(NAME "cli: compare a result with itself"
         COMMAND $<TARGET_FILE:alidade> compare "${tested_result_dir}/result.json"
                 "${tested_result_dir}/result.json" mount.m1.boresight)
set_tests_properties("cli: compare a result with itself" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "mount\\.m1\\.boresight\\.omega .*T = 0\\.0000, F\\(1 - 0\\.001; 3, 5866\\).*decision: not significant")

add_test(NAME "cli: test rejects an unknown parameter"
         COMMAND $<TARGET_FILE:alidade> test "${tested_result_dir}/result.json" mount.m1.nonexistent=0)
set_tests_properties("cli: test rejects an unknown parameter" PROPERTIES
  FIXTURES_REQUIRED calibration_result WILL_FAIL TRUE)

add_test(NAME "cli: compare rejects an unknown group"
         COMMAND $<TARGET_FILE:alidade> compare "${tested_result_dir}/result.json"
                 "${tested_result_dir}/result.json" mount.m9.boresight)
set_tests_properties("cli: compare rejects an unknown group" PROPERTIES
  FIXTURES_REQUIRED calibration_result WILL_FAIL TRUE)

# test with units: the given values are read in their units and every value
# is shown in its natural unit (mm for c, arc-seconds for angles).
add_test(NAME "cli: test reads and shows values with units"
         COMMAND $<TARGET_FILE:alidade> test "${tested_result_dir}/result.json"
                 camera.cam.c=153.02mm mount.m1.boresight.omega=120arcsec)
set_tests_properties("cli: test reads and shows values with units" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "camera\\.cam\\.c = 153\\.02 mm   \\(estimate [0-9.]+ mm \\+- [0-9.e-]+ mm\\).*mount\\.m1\\.boresight\\.omega = 120\"   \\(estimate [-0-9.]+\" .*F\\(1 - 0\\.001; 2, 2933\\)")

add_test(NAME "cli: test rejects a value with a unit of another kind"
         COMMAND $<TARGET_FILE:alidade> test "${tested_result_dir}/result.json" camera.cam.c=2arcsec)
set_tests_properties("cli: test rejects a value with a unit of another kind" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "hypothesis 'camera\\.cam\\.c=2arcsec'.*2arcsec")

add_test(NAME "cli: test says that a fixed parameter is fixed"
         COMMAND $<TARGET_FILE:alidade> test "${tested_result_dir}/result.json" mount.m1.sync=0)
set_tests_properties("cli: test says that a fixed parameter is fixed" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "fixed in this adjustment.*mount\\.m1\\.sync")

# The heading drifts of all strips share no observation; their joint test
# needs the full auxiliary cofactor matrix.
add_test(NAME "cli: test all strips' heading drifts jointly"
         COMMAND $<TARGET_FILE:alidade> test "${tested_result_dir}/result.json" imu_drift)
set_tests_properties("cli: test all strips' heading drifts jointly" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "T = [0-9.]+, F\\(1 - 0\\.001; 8, 2933\\).*decision: ")

# adjust: every phase of the run on stderr with its time, the cofactors, the
# reliability and the writing after the last iteration included (docs/command-line.md).
add_test(NAME "cli: adjust reports every phase with its time"
         COMMAND $<TARGET_FILE:alidade> adjust "${calibration_example}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration-progress.out" --threads 2)
set_tests_properties("cli: adjust reports every phase with its time" PROPERTIES
  PASS_REGULAR_EXPRESSION
  "reading the project \\.\\.\\. [0-9]+\\.[0-9]+ s\napproximations \\.\\.\\. [0-9]+\\.[0-9]+ s\nproblem set-up \\.\\.\\. [0-9]+\\.[0-9]+ s\ninitial adjustment: solve \\.\\.\\.\n.*initial adjustment: solve: [0-9]+\\.[0-9]+ s\ninitial adjustment: cofactors \\.\\.\\. [0-9]+\\.[0-9]+ s\ninitial adjustment: reliability \\.\\.\\. [0-9]+\\.[0-9]+ s\nresult assembly \\.\\.\\. [0-9]+\\.[0-9]+ s\nwriting the outputs \\.\\.\\. [0-9]+\\.[0-9]+ s")
