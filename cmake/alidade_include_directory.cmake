# Each library's headers are included as "alidade/<folder>/<header>", in the
# tree as when installed (include/alidade/<folder>/). A library's include
# directory in the build tree, <build>/include/<folder>, holds one entry,
# alidade/<folder>, a link to the source folder: a target publishes its own
# headers and no other folder's, and a header is found by the one spelling.
#   alidade_include_directory(TARGET FOLDER PUBLIC|PRIVATE)
function(alidade_include_directory target folder scope)
  set(directory ${PROJECT_BINARY_DIR}/include/${folder})
  file(MAKE_DIRECTORY ${directory}/alidade)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${directory}/alidade/${folder} SYMBOLIC)
  if(scope STREQUAL "PUBLIC")
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${directory}>
                                                $<INSTALL_INTERFACE:include>)
  else()
    target_include_directories(${target} PRIVATE ${directory})
  endif()
endfunction()
