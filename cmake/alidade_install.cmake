# Installing alidade (README.md, "Installing"): the `alidade` program, its
# man page (generated from --help at build time) and bash completion, the
# libraries alidade::base, alidade::lsq, alidade::models and alidade::io
# with their public headers under include/alidade/<folder> (a folder's
# detail/ is internal and not installed), and the CMake package, so that
# another project can
#   find_package(alidade 0.1 REQUIRED)
#   target_link_libraries(consumer PRIVATE alidade::lsq)
# and include the headers as the tree does: #include <alidade/lsq/problem.hpp>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ALIDADE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/alidade)

foreach(library base lsq models io)
  set_target_properties(alidade_${library} PROPERTIES EXPORT_NAME ${library})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${library}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/alidade/${library}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE)
endforeach()

install(TARGETS alidade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS alidade_base alidade_lsq alidade_models alidade_io EXPORT alidade-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT alidade-targets NAMESPACE alidade:: DESTINATION ${ALIDADE_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/alidade-config.cmake.in
                              ${PROJECT_BINARY_DIR}/alidade-config.cmake
                              INSTALL_DESTINATION ${ALIDADE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/alidade-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/alidade-config.cmake
              ${PROJECT_BINARY_DIR}/alidade-config-version.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake
        DESTINATION ${ALIDADE_INSTALL_CMAKEDIR})

# The man page: `alidade --help` and every sub-command's --help as roff.
set(ALIDADE_MAN_PAGE ${PROJECT_BINARY_DIR}/alidade.1)
add_custom_command(OUTPUT ${ALIDADE_MAN_PAGE}
                   COMMAND ${CMAKE_COMMAND} -DALIDADE=$<TARGET_FILE:alidade>
                           -DOUTPUT=${ALIDADE_MAN_PAGE} -DVERSION=${PROJECT_VERSION}
                           -P ${PROJECT_SOURCE_DIR}/cmake/alidade_man_page.cmake
                   DEPENDS alidade ${PROJECT_SOURCE_DIR}/cmake/alidade_man_page.cmake
                   COMMENT "Generating the man page alidade.1 from --help")
add_custom_target(alidade_man_page ALL DEPENDS ${ALIDADE_MAN_PAGE})
install(FILES ${ALIDADE_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES ${PROJECT_SOURCE_DIR}/cli/completion/alidade.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME alidade)
