# The installed package (cmake/alidade_install.cmake), as a user of it sees
# it: installs the build tree BUILD_DIR into WORK_DIR/prefix, checks the
# program, man page, bash completion, headers and CMake package there (the
# public headers under include/alidade/<folder>/, no detail/ header), then
# configures, builds and runs the consumer project CONSUMER_DIR (a
# straight-line fit through alidade::lsq, including <alidade/lsq/...>,
# checked against its closed form) against that prefix alone. Run as
#   cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... -P install_and_consume.cmake

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

function(expect text pattern what)
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: '${pattern}' not found in\n${text}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
# What the installation takes from the build tree (up to date after a full build).
run(${CMAKE_COMMAND} --build ${BUILD_DIR} --target alidade alidade_man_page)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(file bin/alidade share/man/man1/alidade.1 share/bash-completion/completions/alidade
        include/alidade/base/huge_pages.hpp include/alidade/lsq/adjustment.hpp
        include/alidade/lsq/normal_terms.hpp
        include/alidade/models/block.hpp include/alidade/io/project/project_parser.hpp
        lib/cmake/alidade/alidade-config.cmake lib/cmake/alidade/alidade-config-version.cmake
        lib/cmake/alidade/alidade-targets.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()
# The internals stay in the tree: no detail/ folder is installed, and every
# header an installed header includes from alidade is installed too.
file(GLOB_RECURSE installed_headers RELATIVE ${prefix}/include ${prefix}/include/*)
foreach(header ${installed_headers})
  if(header MATCHES "/detail/")
    message(FATAL_ERROR "an internal header is installed: include/${header}")
  endif()
  file(STRINGS ${prefix}/include/${header} includes REGEX "^#include [\"<]alidade/")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include [\"<]([^\">]+)[\">].*" "\\1" included "${line}")
    if(NOT EXISTS ${prefix}/include/${included})
      message(FATAL_ERROR "include/${header} includes ${included}, which is not installed")
    endif()
  endforeach()
endforeach()

run(${prefix}/bin/alidade --version)
expect("${output}" "^alidade [0-9]+\\.[0-9]+\\.[0-9]+" "alidade --version")

file(READ ${prefix}/share/man/man1/alidade.1 man_page)
expect("${man_page}" "^\\.TH ALIDADE 1" "the man page header")
foreach(command adjust check georeference simulate test compare bal)
  expect("${man_page}" "\\.SS \"alidade ${command}\"" "the man page section of ${command}")
endforeach()
expect("${man_page}" "Exit status: 0 success" "the man page's exit status")

set(completion ${prefix}/share/bash-completion/completions/alidade)
# (&& rather than ; between the commands: run() passes its arguments as a CMake list.)
run(bash -c "source '${completion}' && COMP_WORDS=(alidade sim) && COMP_CWORD=1 && _alidade && echo \"\${COMPREPLY[*]}\"")
expect("${output}" "^simulate\n$" "completion of a sub-command")
run(bash -c "source '${completion}' && COMP_WORDS=(alidade adjust --factorization '') && COMP_CWORD=3 && _alidade && echo \"\${COMPREPLY[*]}\"")
expect("${output}" "^tree cholmod\n$" "completion of --factorization")
run(bash -c "source '${completion}' && COMP_WORDS=(alidade adjust --cal) && COMP_CWORD=2 && _alidade && echo \"\${COMPREPLY[*]}\"")
expect("${output}" "^--calibration\n$" "completion of adjust's --calibration")

run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/consumer -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/line_fit)
message("${output}")
expect("${output}" "line fit agrees with the closed form" "the consumer's line fit")
