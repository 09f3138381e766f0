# One check runner holds every unit suite; CTest runs each suite as its own
# test so that `ctest -j` spreads them over the cores. Shell tests (command
# line, golden images, errors) are registered by the folders beside them.

set(RAYLAB_TEST_ENV
  "RAYLAB=$<TARGET_FILE:raylab>"
  "RAYLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "RAYLAB_BUILD_DIR=${PROJECT_BINARY_DIR}"
  "RAYLAB_TOOLS_DIR=${PROJECT_BINARY_DIR}/tools")

set_property(GLOBAL PROPERTY RAYLAB_TEST_SOURCES "")
set_property(GLOBAL PROPERTY RAYLAB_TEST_SUITES "")

# raylab_add_suite(name file.c [MANUAL]): file.c defines `Suite *suite_<name>(void)`.
# CTest runs it as unit.<name>, unless MANUAL (the folder registers its own test).
function(raylab_add_suite name source)
  set_property(GLOBAL APPEND PROPERTY RAYLAB_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set_property(GLOBAL APPEND PROPERTY RAYLAB_TEST_SUITES ${name})
  if(NOT "${ARGN}" STREQUAL "MANUAL")
    set_property(GLOBAL APPEND PROPERTY RAYLAB_TEST_AUTO_SUITES ${name})
  endif()
endfunction()

# raylab_add_shell_test(name script.sh [args...]): a POSIX shell test; exit 77 skips.
function(raylab_add_shell_test name script)
  add_test(NAME ${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}" SKIP_RETURN_CODE 77)
endfunction()

foreach(dir parse scene geom shade render image display app cli golden corpus)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(NOT CHECK_FOUND)
  message(WARNING "The 'check' library was not found: the unit tests are not built. "
                  "On Debian: apt-get install check pkg-config")
  return()
endif()

get_property(test_sources GLOBAL PROPERTY RAYLAB_TEST_SOURCES)
get_property(test_suites GLOBAL PROPERTY RAYLAB_TEST_SUITES)
get_property(auto_suites GLOBAL PROPERTY RAYLAB_TEST_AUTO_SUITES)
set(suite_list "")
foreach(suite ${test_suites})
  if(suite IN_LIST auto_suites)
    string(APPEND suite_list "RAYLAB_SUITE(${suite}, 1)\n")
  else()
    string(APPEND suite_list "RAYLAB_SUITE(${suite}, 0)\n")
  endif()
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/suites.inc.new "${suite_list}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
  ${CMAKE_CURRENT_BINARY_DIR}/suites.inc.new ${CMAKE_CURRENT_BINARY_DIR}/suites.inc)

add_executable(raylab_tests main.c support.c ${test_sources})
raylab_target_options(raylab_tests)
target_include_directories(raylab_tests PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(raylab_tests PRIVATE
  RAYLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYLAB_BUILD_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(raylab_tests PRIVATE raylab_core PkgConfig::CHECK)

foreach(suite ${auto_suites})
  add_test(NAME unit.${suite} COMMAND raylab_tests ${suite})
  set_tests_properties(unit.${suite} PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}")
endforeach()
