# Golden images: one test per line of list.txt ("name scene flags... [| tolerance]";
# scenes are relative to scenes/). tools/update-golden remakes the references.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/list.txt golden_lines REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/list.txt)
foreach(line ${golden_lines})
  separate_arguments(words UNIX_COMMAND "${line}")
  list(GET words 0 name)
  list(REMOVE_AT words 0)
  add_test(NAME golden.${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check.sh ${name} ${words})
  set_tests_properties(golden.${name} PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}" TIMEOUT ${RAYLAB_TEST_TIMEOUT})
endforeach()
# The harness itself: exact by default, tolerances from the list, clusters.
raylab_add_shell_test(golden.harness test_check.sh)
