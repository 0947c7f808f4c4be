# The include graph points down the layers (docs/architecture.md):
#   lsq <- models <- io <- cli, and nist (the StRD check) on models
# lsq includes nothing of models, io, cli or nist; models nothing of io, cli or
# nist; io nothing of cli or nist; nist nothing of io or cli. Only
# lsq/detail/cholmod/ includes CHOLMOD's header, and
# nothing outside lsq includes lsq/detail/. Run as
#   cmake -DSOURCE_DIR=<repository> -P include_graph.cmake
# and fails with one line per offending #include.
set(forbidden_lsq "models/|io/|cli/|nist/")
set(forbidden_models "io/|cli/|nist/")
set(forbidden_io "cli/|nist/")
set(forbidden_nist "io/|cli/")
set(violations "")
foreach(layer lsq models io cli nist)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${layer}/*.hpp" "${SOURCE_DIR}/${layer}/*.cpp")
  foreach(source ${sources})
    file(STRINGS "${source}" includes REGEX "^#include [\"<]")
    file(RELATIVE_PATH relative "${SOURCE_DIR}" "${source}")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include [\"<]([^\">]+)[\">].*" "\\1" target "${line}")
      if(DEFINED forbidden_${layer} AND target MATCHES "^(${forbidden_${layer}})")
        list(APPEND violations "${relative} includes ${target} (${layer} may not)")
      endif()
      if(target MATCHES "cholmod" AND NOT relative MATCHES "^lsq/detail/cholmod/")
        list(APPEND violations "${relative} includes ${target} (only lsq/detail/cholmod/ may)")
      endif()
      if(target MATCHES "^lsq/detail/" AND NOT layer STREQUAL "lsq")
        list(APPEND violations "${relative} includes ${target} (lsq/detail/ is internal to lsq)")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n" message)
  message(FATAL_ERROR "include graph violations:\n${message}")
endif()
message(STATUS "include graph points down: lsq <- models <- io <- cli")
