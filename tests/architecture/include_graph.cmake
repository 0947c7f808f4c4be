# The include graph points down the layers (docs/architecture.md):
#   base <- lsq <- models <- io <- cli
# with nist (the NIST StRD check of the engine, for the tests and benchmarks)
# on models, and the benchmarks (bench/) beside cli. Checked for every #include of
# the folders base, lsq, models, io, cli, nist and bench:
#   - a library header is spelled "alidade/<folder>/..." (as installed);
#   - no layer includes a layer above it; io/files includes nothing of
#     alidade but base and io/files;
#   - only lsq/detail/cholmod/ includes CHOLMOD's header;
#   - lsq/detail/ is internal: nothing outside lsq includes it, and no public
#     header of lsq (top level, procedures/) does. A public header that
#     included one would hand it to every file that includes the public
#     header; as public headers include only public headers of lsq and base
#     (which includes nothing of lsq), no file outside lsq reaches a detail
#     header, directly or through others.
# Tests may include everything (they compare internals with references).
# Run as
#   cmake -DSOURCE_DIR=<repository> -P include_graph.cmake
# and fails with one line per offending #include.
set(libraries "base|lsq|models|io|cli|nist")
set(forbidden_base "alidade/(lsq|models|io|cli|nist)/")
set(forbidden_lsq "alidade/(models|io|cli|nist)/")
set(forbidden_models "alidade/(io|cli|nist)/")
set(forbidden_io "alidade/(cli|nist)/")
set(forbidden_nist "alidade/(io|cli)/")
set(forbidden_io_files "alidade/(lsq|models|cli|nist)/|alidade/io/(project|formats|report)/")
set(forbidden_bench "alidade/cli/")
set(violations "")

# The violations of one #include target of the file `relative` in `layer`.
function(check_include layer relative target)
  set(found "")
  if(target MATCHES "^(${libraries})/")
    list(APPEND found "${relative} includes ${target} (spelled alidade/${target})")
  endif()
  if(DEFINED forbidden_${layer} AND target MATCHES "^(${forbidden_${layer}})")
    list(APPEND found "${relative} includes ${target} (${layer} may not)")
  endif()
  if(relative MATCHES "^io/files/" AND target MATCHES "^(${forbidden_io_files})")
    list(APPEND found "${relative} includes ${target} (io/files may include only base)")
  endif()
  if(target MATCHES "cholmod" AND NOT relative MATCHES "^lsq/detail/cholmod/")
    list(APPEND found "${relative} includes ${target} (only lsq/detail/cholmod/ may)")
  endif()
  if(target MATCHES "^alidade/lsq/detail/")
    if(NOT layer STREQUAL "lsq")
      list(APPEND found "${relative} includes ${target} (lsq/detail/ is internal to lsq)")
    elseif(relative MATCHES "\\.hpp$" AND NOT relative MATCHES "^lsq/detail/")
      list(APPEND found "${relative} includes ${target} (a public header of lsq exposes no detail)")
    endif()
  endif()
  set(violations ${violations} ${found} PARENT_SCOPE)
endfunction()

foreach(layer base lsq models io cli nist bench)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${layer}/*.hpp" "${SOURCE_DIR}/${layer}/*.cpp")
  foreach(source ${sources})
    file(STRINGS "${source}" includes REGEX "^#include [\"<]")
    file(RELATIVE_PATH relative "${SOURCE_DIR}" "${source}")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include [\"<]([^\">]+)[\">].*" "\\1" target "${line}")
      check_include(${layer} "${relative}" "${target}")
    endforeach()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n" message)
  message(FATAL_ERROR "include graph violations:\n${message}")
endif()
message(STATUS "include graph points down: base <- lsq <- models <- io <- cli, bench")
