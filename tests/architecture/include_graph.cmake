# The include graph points down the layers (docs/architecture.md):
#   lsq <- models <- io <- cli
# lsq includes nothing of models, io or cli; models nothing of io or cli; io
# nothing of cli. Only lsq/detail/cholmod/ includes CHOLMOD's header, and
# nothing outside lsq includes lsq/detail/. Run as
#   cmake -DSOURCE_DIR=<repository> -P include_graph.cmake
# and fails with one line per offending #include.
set(forbidden_base "alidade/lsq/|alidade/models/|alidade/io/|alidade/cli/")
set(forbidden_lsq "alidade/models/|alidade/io/|alidade/cli/")
set(forbidden_models "alidade/io/|alidade/cli/")
set(forbidden_io "alidade/cli/")
set(violations "")
foreach(layer base lsq models io cli)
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
      if(target MATCHES "^alidade/lsq/detail/" AND NOT layer STREQUAL "lsq")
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
