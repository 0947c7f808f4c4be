# The wrong-projects corpus (README.md): one ctest per row of expected.tsv
# (file, exit status, message fragment as a regular expression, optionally a
# fragment of report.txt), each run by
# run_wrong_project.cmake.
set(wrong_projects_dir "${CMAKE_CURRENT_LIST_DIR}")
file(STRINGS "${wrong_projects_dir}/expected.tsv" wrong_project_rows REGEX "^[0-9]")
foreach(row IN LISTS wrong_project_rows)
  string(REPLACE "\t" ";" fields "${row}")
  list(GET fields 0 project)
  list(GET fields 1 status)
  list(GET fields 2 message)
  set(report "")
  list(LENGTH fields field_count)
  if(field_count GREATER 3)
    list(GET fields 3 report)
  endif()
  string(REGEX REPLACE "\\.adj$" "" name "${project}")
  add_test(NAME "cli: wrong project ${name}"
           COMMAND ${CMAKE_COMMAND} -DALIDADE=$<TARGET_FILE:alidade>
                   "-DPROJECT=${wrong_projects_dir}/${project}"
                   "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/wrong_projects/${name}.out"
                   -DSTATUS=${status} "-DMESSAGE=${message}" "-DREPORT=${report}"
                   -P "${wrong_projects_dir}/run_wrong_project.cmake")
endforeach()

# The runner fails what it should: the base block adjusts without a warning,
# so "exit status 0 and a warning" does not hold for it.
add_test(NAME "cli: wrong-project runner fails a project without a warning"
         COMMAND ${CMAKE_COMMAND} -DALIDADE=$<TARGET_FILE:alidade>
                 "-DPROJECT=${wrong_projects_dir}/base/base.adj"
                 "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/wrong_projects/base.out"
                 -DSTATUS=0 "-DMESSAGE=written to" -DREPORT=
                 -P "${wrong_projects_dir}/run_wrong_project.cmake")
set_tests_properties("cli: wrong-project runner fails a project without a warning" PROPERTIES
                     WILL_FAIL TRUE)
