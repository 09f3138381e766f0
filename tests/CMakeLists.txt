# One check runner holds every unit suite; CTest runs each suite as its own
# test so that `ctest -j` spreads them over the cores. Shell tests (command
# line, golden images, errors) are registered by the folders beside them.

if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.20)
  set(raylab_byte_order ${CMAKE_C_BYTE_ORDER})
else()
  include(TestBigEndian)
  test_big_endian(raylab_big_endian)
  set(raylab_byte_order LITTLE_ENDIAN)
  if(raylab_big_endian)
    set(raylab_byte_order BIG_ENDIAN)
  endif()
endif()
raylab_program_path(raylab_path raylab)
set(raylab_tools_dir ${PROJECT_BINARY_DIR}/tools)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  foreach(tool rl-imgdiff rl-join rl-convert)
    raylab_program_path(unused ${tool})
  endforeach()
  set(raylab_tools_dir ${PROJECT_BINARY_DIR}/emulated)
endif()
# What this build has, for tests whose expectations depend on it.
set(raylab_test_emulated 0)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(raylab_test_emulated 1)
endif()
set(raylab_built_displays "")
if(X11_FOUND)
  list(APPEND raylab_built_displays x11)
endif()
if(SDL2_FOUND AND TARGET SDL2::SDL2)
  list(APPEND raylab_built_displays sdl)
endif()
string(REPLACE ";" " " raylab_built_displays "${raylab_built_displays}")
get_property(raylab_image_have_png GLOBAL PROPERTY RAYLAB_IMAGE_HAVE_PNG)
set(raylab_built_png 0)
if(raylab_image_have_png)
  set(raylab_built_png 1)
endif()
set(RAYLAB_TEST_ENV
  "RAYLAB=${raylab_path}"
  "RAYLAB_BUILT_DISPLAYS=${raylab_built_displays}"
  "RAYLAB_BUILT_PNG=${raylab_built_png}"
  "RAYLAB_TEST_EMULATED=${raylab_test_emulated}"
  "RAYLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "RAYLAB_BUILD_DIR=${PROJECT_BINARY_DIR}"
  "RAYLAB_TOOLS_DIR=${raylab_tools_dir}"
  "RAYLAB_PLATFORM=${RAYLAB_PLATFORM_USED}"
  "RAYLAB_TARGET_BYTE_ORDER=${raylab_byte_order}")

# Tests never depend on the machine's speed (docs/testing.md, "Speed").
# Under an emulator (tools/portability's qemu builds) an instruction costs
# ten or more times as much: the random-trial counts of the heavy suites are
# divided (tests/support.h, test_trials) and the hang guards multiplied.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(raylab_default_time_scale 10)
  set(raylab_default_trial_divisor 10)
else()
  set(raylab_default_time_scale 1)
  set(raylab_default_trial_divisor 1)
endif()
set(RAYLAB_TEST_TIME_SCALE ${raylab_default_time_scale} CACHE STRING
    "Multiplier of the tests' hang guards (10 under an emulator)")
set(RAYLAB_TEST_TRIAL_DIVISOR ${raylab_default_trial_divisor} CACHE STRING
    "Divisor of the heavy suites' random-trial counts (10 under an emulator)")
# CTest's guard for one test (a whole suite or script): far above the time
# any test takes on a loaded machine; check's guard for one case is in
# tests/main.c.
math(EXPR RAYLAB_TEST_TIMEOUT "1500 * ${RAYLAB_TEST_TIME_SCALE}")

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
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}" SKIP_RETURN_CODE 77
                                           TIMEOUT ${RAYLAB_TEST_TIMEOUT})
endfunction()

raylab_add_shell_test(tests.speed_rules test_speed_rules.sh)
raylab_add_shell_test(tests.tidy test_tidy.sh)

foreach(dir util parse scene geom shade render image display app platform cli golden oracle corpus portability docs
            editors install)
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
raylab_posix_target(raylab_tests)
target_include_directories(raylab_tests PRIVATE
  ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(raylab_tests PRIVATE
  RAYLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYLAB_BUILD_DIR="${PROJECT_BINARY_DIR}"
  RAYLAB_TEST_TIME_SCALE=${RAYLAB_TEST_TIME_SCALE}
  RAYLAB_TEST_TRIAL_DIVISOR=${RAYLAB_TEST_TRIAL_DIVISOR})
target_link_libraries(raylab_tests PRIVATE raylab_core PkgConfig::CHECK)

foreach(suite ${auto_suites})
  add_test(NAME unit.${suite} COMMAND raylab_tests ${suite})
  set_tests_properties(unit.${suite} PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}" TIMEOUT ${RAYLAB_TEST_TIMEOUT})
endforeach()

raylab_program_path(raylab_tests_path raylab_tests)
add_test(NAME unit.locale COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/parse/with_comma_locale.sh
         ${raylab_tests_path} locale)
set_tests_properties(unit.locale PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}" SKIP_RETURN_CODE 77
                                             TIMEOUT ${RAYLAB_TEST_TIMEOUT})
