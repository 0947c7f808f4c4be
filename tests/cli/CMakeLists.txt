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
# the nominal, wrong ones, so the heights are metres off where the GPS and
# IMU sigmas predict centimetres).
add_test(NAME "cli: georeference the calibration example"
         COMMAND $<TARGET_FILE:alidade> georeference "${calibration_example}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration.georeference")
set_tests_properties("cli: georeference the calibration example" PROPERTIES
  PASS_REGULAR_EXPRESSION "check-point RMS X Y H [0-9.]+ [0-9.]+ 1\\.[0-9]+ m, predicted 0\\.0[0-9]+ 0\\.0[0-9]+ 0\\.0[0-9]+ m; written to")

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

# adjust with `calibration FILE weighted`: the Guissona block carries the
# calibration example's camera and mount as a correlated prior, which the
# report shows as its own group with the prior's residuals.
set(weighted_dir "${CMAKE_CURRENT_BINARY_DIR}/guissona-weighted")
add_test(NAME "cli: adjust a block carrying a weighted calibration"
         COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && cp \"$2\" \"$1/guissona.adj\" && echo \"calibration $3 weighted\" >> \"$1/guissona.adj\" && \"$0\" adjust \"$1/guissona.adj\" --out \"$1/out\" --threads 2 && grep '^calibration ' \"$1/out/report.txt\""
                 $<TARGET_FILE:alidade> "${weighted_dir}"
                 "${PROJECT_SOURCE_DIR}/examples/guissona/guissona.adj"
                 "${tested_result_dir}/result.json")
set_tests_properties("cli: adjust a block carrying a weighted calibration" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "written to .*calibration +1 obs\\.  camera\\.cam\\.c 0\\.[0-9]+ mm.*calibration +9 +[0-9.]+ +[0-9.]+ +1\\.0000")

# The same carried from the command line (--calibration FILE --weighted, the
# project without the record): the same estimates and sigmas, eo.csv and
# points.csv byte for byte, and the run's command line in result.json.
set(weighted_option_dir "${CMAKE_CURRENT_BINARY_DIR}/guissona-weighted-option")
add_test(NAME "cli: adjust --calibration --weighted equals the calibration record"
         COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && cp \"$2\" \"$1/guissona.adj\" && cp \"$2\" \"$1/recorded.adj\" && echo \"calibration $3 weighted\" >> \"$1/recorded.adj\" && \"$0\" adjust \"$1/recorded.adj\" --out \"$1/record\" --threads 2 > /dev/null && \"$0\" adjust \"$1/guissona.adj\" --out \"$1/option\" --threads 2 --calibration \"$3\" --weighted > /dev/null && cmp \"$1/record/eo.csv\" \"$1/option/eo.csv\" && cmp \"$1/record/points.csv\" \"$1/option/points.csv\" && grep -o 'weighted\",' \"$1/option/result.json\" | head -1 && grep -o '\\-\\-calibration [^ ]* --use camera,mount,sync --weighted' \"$1/option/result.json\""
                 $<TARGET_FILE:alidade> "${weighted_option_dir}"
                 "${PROJECT_SOURCE_DIR}/examples/guissona/guissona.adj"
                 "${tested_result_dir}/result.json")
set_tests_properties("cli: adjust --calibration --weighted equals the calibration record" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "--calibration [^ ]*result\\.json --use camera,mount,sync --weighted")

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

# import colmap: a valid text model becomes a project; malformed models (a
# truncated record, NaN, a camera model not converted, a missing file) exit
# with status 1 naming the file and the line, and write nothing.
set(colmap_fixtures "${CMAKE_CURRENT_SOURCE_DIR}/colmap")
add_test(NAME "cli: import colmap writes a project"
         COMMAND $<TARGET_FILE:alidade> import colmap "${colmap_fixtures}/valid"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/colmap-valid.adj" --pixel-size 1um)
set_tests_properties("cli: import colmap writes a project" PROPERTIES PASS_REGULAR_EXPRESSION
  "SIMPLE_RADIAL 3000 x 2000 px: Brown k1 k2 k3 fitted over the format, RMS [0-9.e+-]+ px.*2 photos, 1 points, 2 image observations; written to")
foreach(case "truncated_record:images.txt:3: truncated image record"
             "nan:points3D.txt:1: X Y Z is not a finite number .got 'nan'."
             "unknown_model:cameras.txt:1: camera 1: camera model FULL_OPENCV is not converted"
             "missing_file:points3D.txt: cannot read this file")
  string(FIND "${case}" ":" colon)
  string(SUBSTRING "${case}" 0 ${colon} name)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${case}" ${colon} -1 message)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/colmap-${name}.adj")
  file(REMOVE "${out}")
  add_test(NAME "cli: import colmap rejects ${name}"
           COMMAND sh -c "\"$0\" import colmap \"$1\" --out \"$2\" 2>&1; s=$?; test -e \"$2\" && echo written; echo \"exit status $s\""
                   $<TARGET_FILE:alidade> "${colmap_fixtures}/${name}" "${out}")
  set_tests_properties("cli: import colmap rejects ${name}" PROPERTIES
    PASS_REGULAR_EXPRESSION "${name}/${message}.*exit status 1"
    FAIL_REGULAR_EXPRESSION "written")
endforeach()

# import colmap, export colmap: a simulated local block adjusted, exported,
# converted to COLMAP's binary form by COLMAP and imported again; a
# truncated images.bin is rejected naming the record. Needs Debian's colmap.
find_program(COLMAP_EXECUTABLE colmap)
if(COLMAP_EXECUTABLE)
  set(colmap_work "${CMAKE_CURRENT_BINARY_DIR}/colmap-roundtrip")
  add_test(NAME "cli: export colmap and import the binary model COLMAP converts it to"
           COMMAND sh -c "set -e; rm -rf \"$2\"; mkdir -p \"$2/bin\"
             \"$0\" simulate \"$1\" --out \"$2/sim\" > /dev/null
             \"$0\" adjust \"$2/sim/project.adj\" --out \"$2/out\" --threads 2 > /dev/null
             \"$0\" export colmap \"$2/out/result.json\" --out \"$2/model\" --pixel-size 5um --image-size 46000,46000
             \"$3\" model_converter --input_path \"$2/model\" --output_path \"$2/bin\" --output_type BIN > /dev/null 2>&1
             \"$0\" import colmap \"$2/bin\" --out \"$2/imported.adj\" --pixel-size 5um"
                   $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}/tools/regression/specs/local.spec"
                   "${colmap_work}" "${COLMAP_EXECUTABLE}")
  set_tests_properties("cli: export colmap and import the binary model COLMAP converts it to"
    PROPERTIES PASS_REGULAR_EXPRESSION
    "camera 1 SIMPLE_PINHOLE 46000 x 46000 px.*25 images, 139 points; written to.*camera 1 SIMPLE_PINHOLE 46000 x 46000 px: no distortion, converted exactly.*25 photos, 139 points, 468 image observations; written to")
  add_test(NAME "cli: import colmap rejects a truncated images.bin"
           COMMAND sh -c "rm -rf \"$2\"; mkdir -p \"$2/whole\" \"$2/cut\"
             \"$3\" model_converter --input_path \"$1\" --output_path \"$2/whole\" --output_type BIN > /dev/null 2>&1
             cp \"$2/whole/cameras.bin\" \"$2/whole/points3D.bin\" \"$2/cut/\"
             head -c 160 \"$2/whole/images.bin\" > \"$2/cut/images.bin\"
             \"$0\" import colmap \"$2/cut\" --out \"$2/cut.adj\" 2>&1; s=$?; test -e \"$2/cut.adj\" && echo written; echo \"exit status $s\""
                   $<TARGET_FILE:alidade> "${colmap_fixtures}/valid" "${CMAKE_CURRENT_BINARY_DIR}/colmap-truncated-bin"
                   "${COLMAP_EXECUTABLE}")
  set_tests_properties("cli: import colmap rejects a truncated images.bin" PROPERTIES
    PASS_REGULAR_EXPRESSION "cut/images.bin: truncated image record 1 \\(id [12]\\).*exit status 1"
    FAIL_REGULAR_EXPRESSION "written")
else()
  message(STATUS "cli tests: colmap not installed (Debian package colmap), the COLMAP round trip is skipped")
endif()

# import colmap: a pixel size that is not a positive image length is bad input.
add_test(NAME "cli: import colmap rejects a bad pixel size"
         COMMAND sh -c "\"$0\" import colmap \"$1\" --out \"$2\" --pixel-size 0um 2>&1; echo \"exit status $?\""
                 $<TARGET_FILE:alidade> "${colmap_fixtures}/valid" "${CMAKE_CURRENT_BINARY_DIR}/colmap-pixel.adj")
set_tests_properties("cli: import colmap rejects a bad pixel size" PROPERTIES
  PASS_REGULAR_EXPRESSION "--pixel-size takes a positive image length.*got '0um'.*exit status 1")

# explain: an observation and a parameter of the calibration example's
# result (the fixture calibration_result above), and an unknown observation
# (bad input, exit status 1).
set(explained_result "${tested_result_dir}/result.json")
add_test(NAME "cli: explain a GPS observation of the calibration example"
         COMMAND $<TARGET_FILE:alidade> explain "${explained_result}" gps f1s1_01)
set_tests_properties("cli: explain a GPS observation of the calibration example" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "design-matrix row.*mount\\.m1\\.lever\\.z.*external reliability")
add_test(NAME "cli: explain a parameter of the calibration example"
         COMMAND $<TARGET_FILE:alidade> explain "${explained_result}" mount.m1.lever.z)
set_tests_properties("cli: explain a parameter of the calibration example" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "estimate 1\\.2[0-9]+.*largest contributions.*gps f[12]")
add_test(NAME "cli: explain rejects an unknown observation"
         COMMAND sh -c "\"$0\" explain \"$1\" gps nosuchphoto 2>&1; test $? -eq 1 && echo rejected"
                 $<TARGET_FILE:alidade> "${explained_result}")
set_tests_properties("cli: explain rejects an unknown observation" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "result.json: no such observation in result.json.*rejected")

# adjust --no-detail image: result.json without the image entries (every
# residuals.csv line kept); explain still explains a GPS observation from it
# and names the group left out when asked about an image observation.
set(no_detail_dir "${CMAKE_CURRENT_BINARY_DIR}/no-detail.out")
add_test(NAME "cli: adjust --no-detail image leaves the image entries out of result.json"
         COMMAND sh -c "\"$0\" adjust \"$1\" --out \"$2\" --threads 2 --no-detail image > /dev/null 2>&1 || exit 9
           grep -c '{\"kind\":\"image\"' \"$2/result.json\"; grep -c '^image,' \"$2/residuals.csv\"
           \"$0\" explain \"$2/result.json\" gps f1s1_01 | grep -c 'design-matrix row'
           \"$0\" explain \"$2/result.json\" image f2s1_01 t27 2>&1; echo \"exit status $?\""
                 $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}/examples/calibration/calibration.adj"
                 "${no_detail_dir}")
# 0 image entries in result.json, 3940 image rows (1970 image observations,
# x and y) in residuals.csv, the GPS observation explained.
set_tests_properties("cli: adjust --no-detail image leaves the image entries out of result.json"
  PROPERTIES PASS_REGULAR_EXPRESSION
  "^0\n3940\n1\n.*leaves out the observations of image\\.cam.*exit status 1")

# The course (docs/course): every command a chapter quotes in a ```console
# block is run, and the lines it quotes must still be printed
# (tests/cli/course_examples.py says how).
find_package(Python3 COMPONENTS Interpreter)
file(GLOB course_chapters CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/course/*.md")
if(Python3_Interpreter_FOUND)
  foreach(chapter ${course_chapters})
    get_filename_component(chapter_name "${chapter}" NAME_WE)
    add_test(NAME "cli: the course's quoted output, ${chapter_name}"
             COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/course_examples.py"
                     $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}" "${chapter}")
  endforeach()
else()
  message(STATUS "cli tests: no Python 3 interpreter, the course's quoted output is not checked")
endif()
# The output directory replaced as one set (docs/command-line.md, "Output
# files"): killed at many points of writing, interrupted, on a full file
# system, unwritable (tests/cli/output_set_test.py says what each checks).
# Status 77: skipped (mount not permitted).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  foreach(mode kill signal full-disk unwritable)
    set(name "cli: output set (${mode})")
    add_test(NAME "${name}"
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/output_set_test.py
                     $<TARGET_FILE:alidade> ${CMAKE_CURRENT_BINARY_DIR}/output-set ${mode})
    set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                         RESOURCE_LOCK output_set)
  endforeach()
else()
  message(STATUS "cli tests: no Python 3, the output-set tests are skipped")
endif()

# A malformed command line exits with status 1 and the sub-command's usage line.
foreach(case "adjust" "adjust --no-such-option x.adj" "adjust a.adj b.adj" "no-such-command"
        "adjust x.adj --threads -1")
  add_test(NAME "cli: usage error '${case}'"
           COMMAND sh -c "\"$0\" $1 2>&1; echo \"status $?\"" $<TARGET_FILE:alidade> "${case}")
  set_tests_properties("cli: usage error '${case}'" PROPERTIES
    PASS_REGULAR_EXPRESSION "\nUsage: alidade[a-z ]* \\[OPTIONS\\].*Run with --help for more information\\.\nstatus 1\n$")
endforeach()

# A result.json has no lines: its errors name the file without ':0:'.
add_test(NAME "cli: errors in a result.json name the file without a line"
         COMMAND sh -c "\"$0\" test \"$1\" mount.m1.nonexistent=0 2>&1"
                 $<TARGET_FILE:alidade> "${tested_result_dir}/result.json")
set_tests_properties("cli: errors in a result.json name the file without a line" PROPERTIES
  FIXTURES_REQUIRED calibration_result
  PASS_REGULAR_EXPRESSION "tested\\.out/result\\.json: no auxiliary parameter"
  FAIL_REGULAR_EXPRESSION ":0:")
# adjust: the corpus of wrong-but-parseable projects, each with the message
# naming its cause and its exit status (wrong_projects/README.md).
include(wrong_projects/wrong_projects.cmake)

# check: the plausibility checks of adjust run before the approximations
# (IMU headings in gon under angle=deg are bad input, exit status 1).
add_test(NAME "cli: check runs the plausibility checks"
         COMMAND sh -c "\"$0\" check \"$1\" 2>&1; test $? -eq 1 && echo bad-input"
                 $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}/tests/cli/wrong_projects/09_heading_gon.adj")
set_tests_properties("cli: check runs the plausibility checks" PROPERTIES
  PASS_REGULAR_EXPRESSION "09_heading_gon\\.imu\\.adj:1: IMU headings do not follow the GPS track.*bad-input")
# simulate, adjust: a block written as an SBET trajectory and an events file
# adjusts from them; malformed flight data files are bad input (exit status 1)
# naming the file and its record or line, with nothing written.
add_test(NAME "cli: flight data files adjust, malformed ones are rejected"
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/trajectory_files.sh" $<TARGET_FILE:alidade>
                 "${CMAKE_CURRENT_SOURCE_DIR}/trajectory.spec"
                 "${CMAKE_CURRENT_BINARY_DIR}/trajectory-files")
set_tests_properties("cli: flight data files adjust, malformed ones are rejected" PROPERTIES
  PASS_REGULAR_EXPRESSION "adjusted from the trajectory.*all malformed flight data rejected")

# The examples (examples/*/README.md): every command an example's README
# quotes in a ```console block is run, and the lines it quotes must still be
# printed (tests/cli/course_examples.py says how); the minimal aerial
# triangulation recovers the simulated heading drifts and the camera of the
# full triangulation (tests/cli/minimal_at_test.py).
if(Python3_Interpreter_FOUND)
  # examples/course holds the blocks of docs/course, whose chapters quote them.
  file(GLOB example_readmes CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*/README.md")
  list(FILTER example_readmes EXCLUDE REGEX "/examples/course/")
  foreach(readme ${example_readmes})
    get_filename_component(example_dir "${readme}" DIRECTORY)
    get_filename_component(example_name "${example_dir}" NAME)
    add_test(NAME "cli: the quoted output of examples/${example_name}"
             COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/course_examples.py"
                     $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}" "${readme}")
  endforeach()
  add_test(NAME "cli: minimal AT recovers the heading drifts and the camera"
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/minimal_at_test.py"
                   $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}")
  # explain of the calibration prior carried by `adjust --calibration`
  # (tests/cli/explain_calibration_test.py).
  set(explain_calibration_dir "${CMAKE_CURRENT_BINARY_DIR}/explain-calibration")
  file(MAKE_DIRECTORY "${explain_calibration_dir}")
  add_test(NAME "cli: explain the calibration prior carried from the command line"
           COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/explain_calibration_test.py"
                   $<TARGET_FILE:alidade> "${PROJECT_SOURCE_DIR}" "${explain_calibration_dir}")
endif()
# adjust: every phase of the run on stderr with its time, the cofactors, the
# reliability and the writing after the last iteration included (docs/command-line.md).
add_test(NAME "cli: adjust reports every phase with its time"
         COMMAND $<TARGET_FILE:alidade> adjust "${calibration_example}"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/calibration-progress.out" --threads 2)
set_tests_properties("cli: adjust reports every phase with its time" PROPERTIES
  PASS_REGULAR_EXPRESSION
  "reading the project \\.\\.\\. [0-9]+\\.[0-9]+ s\napproximations \\.\\.\\. [0-9]+\\.[0-9]+ s\nproblem set-up \\.\\.\\. [0-9]+\\.[0-9]+ s\ninitial adjustment: solve \\.\\.\\.\n.*initial adjustment: solve: [0-9]+\\.[0-9]+ s\ninitial adjustment: cofactors \\.\\.\\. [0-9]+\\.[0-9]+ s\ninitial adjustment: reliability \\.\\.\\. [0-9]+\\.[0-9]+ s\nresult assembly \\.\\.\\. [0-9]+\\.[0-9]+ s\nwriting the outputs \\.\\.\\. [0-9]+\\.[0-9]+ s")
