# The installed package: `cmake --install` into a temporary prefix, and a
# project outside the tree (consumer/) built and run against it.
add_test(NAME "install: a consumer project builds and adjusts against the installed package"
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties("install: a consumer project builds and adjusts against the installed package"
                     PROPERTIES TIMEOUT 300)
