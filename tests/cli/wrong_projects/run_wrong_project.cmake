# One case of the wrong-projects corpus (README.md), run by ctest:
#   cmake -DALIDADE=... -DPROJECT=NN_name.adj -DOUT=DIR -DSTATUS=0|1|2
#         -DMESSAGE=REGEX [-DREPORT=REGEX] -P run_wrong_project.cmake
# Adjusts PROJECT into OUT and fails unless
#   - the exit status is STATUS (docs/command-line.md: 0 adjusted, 1 bad input
#     before adjusting, 2 not solved);
#   - stdout + stderr match MESSAGE, the fragment that names the cause;
#   - status 0: stderr holds a warning (no wrong project passes silently),
#     and report.txt and result.json hold it too;
#   - status 1: nothing was written (OUT does not exist);
#   - status 2: the outputs are a complete report of the last state: the
#     report's failure banner, iterations, RMS per group, the last-state
#     section with per-photo RMS and the largest residuals; result.json with
#     groups, parameters and observations; residuals.csv with rows; stdout
#     saying "the last state was written to";
#   - REPORT, when given: report.txt matches it.
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${ALIDADE}" adjust "${PROJECT}" --out "${OUT}" --threads 1
                RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
set(all "${stdout}\n${stderr}")
function(fail what)
  message(FATAL_ERROR "${PROJECT}: ${what}\n--- stdout:\n${stdout}\n--- stderr:\n${stderr}")
endfunction()

if(NOT status STREQUAL "${STATUS}")
  fail("exit status ${status}, expected ${STATUS}")
endif()
if(NOT all MATCHES "${MESSAGE}")
  fail("the output does not name the cause: no match for '${MESSAGE}'")
endif()

function(require_file_match file regex)
  if(NOT EXISTS "${OUT}/${file}")
    fail("${file} not written")
  endif()
  file(READ "${OUT}/${file}" text)
  if(NOT text MATCHES "${regex}")
    fail("${file} lacks '${regex}'")
  endif()
endfunction()

if(STATUS EQUAL 0)
  if(NOT stderr MATCHES "alidade adjust: warning: ")
    fail("exit status 0 without a warning on stderr")
  endif()
  require_file_match(report.txt "\nWarnings \\([1-9][0-9]*\\)\n=+\n!!! ")
  require_file_match(result.json "\"warnings\": \\[\n +{\n +\"check\": ")
elseif(STATUS EQUAL 1)
  if(EXISTS "${OUT}")
    fail("bad input, but ${OUT} was created")
  endif()
elseif(STATUS EQUAL 2)
  if(NOT stdout MATCHES "the last state was written to .*; the adjustment did not converge")
    fail("stdout does not say that only the last state was written")
  endif()
  foreach(section "\\*\\*\\* ADJUSTMENT FAILED: " "\nIterations\n=+\n" "\nRMS of residuals\n=+\nimage"
                  "\nLast state: why the adjustment was not solved\n=+\n"
                  "Image residuals per photo" "Largest residuals \\(top [0-9]+ by \\|v / sigma\\|\\)")
    require_file_match(report.txt "${section}")
  endforeach()
  foreach(key groups parameters observations)
    require_file_match(result.json "\"${key}\": \\[\n +{")
  endforeach()
  require_file_match(residuals.csv "\n[^\n]+\n[^\n]+")
  require_file_match(attitude_residuals.svg "<svg")
endif()
if(REPORT)
  require_file_match(report.txt "${REPORT}")
endif()
