# libFuzzer targets (docs/fuzzing.md), built when ALIDADE_FUZZ is ON with clang.
# The parser's sources are compiled into each target with coverage and
# sanitizer instrumentation, so the targets need neither lsq nor models'
# sources (the parser uses only the header-only models/block.hpp and
# models/input_error.hpp, and base/huge_pages.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "ALIDADE_FUZZ is ON but ${CMAKE_CXX_COMPILER_ID} is not clang: no fuzz targets")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)

get_filename_component(alidade_root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
file(GLOB project_parser_sources ${alidade_root}/io/project/*.cpp)
list(FILTER project_parser_sources EXCLUDE REGEX "project_writer")
list(APPEND project_parser_sources ${alidade_root}/io/files/text_file.cpp
     ${alidade_root}/io/files/utf8.cpp)
list(APPEND project_parser_sources ${alidade_root}/base/huge_pages.cpp)

add_executable(project_parser_fuzz project_parser_fuzz.cpp ${project_parser_sources})
foreach(folder base lsq models io)
  alidade_include_directory(project_parser_fuzz ${folder} PRIVATE)
endforeach()
target_link_libraries(project_parser_fuzz PRIVATE Eigen3::Eigen)
target_compile_options(project_parser_fuzz PRIVATE ${fuzz_flags})
target_link_options(project_parser_fuzz PRIVATE ${fuzz_flags})
