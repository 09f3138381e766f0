cmake_minimum_required(VERSION 3.16)
project(RayLab VERSION 2.0.0 LANGUAGES C
        DESCRIPTION "A Whitted raytracer reimplementing RayLab 1.1")

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(CTest)
include(FeatureSummary)
include(GNUInstallDirs)

option(RAYLAB_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(RAYLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAYLAB_WITH_PNG "Use libpng for PNG output when it is found" ON)
option(RAYLAB_WITH_X11 "Build the X11 display when libX11 is found" ON)
option(RAYLAB_WITH_SDL "Build the SDL2 display when SDL2 is found" ON)
option(RAYLAB_FUZZ "Build the libFuzzer harnesses in tools/fuzz (needs clang)" OFF)
option(RAYLAB_LTO "Link-time optimisation in Release builds, where the compiler supports it" ON)
set(RAYLAB_PLATFORM auto CACHE STRING "The platform layer (docs/portability.md): auto, posix or iso")
set_property(CACHE RAYLAB_PLATFORM PROPERTY STRINGS auto posix iso)
set(RAYLAB_MARCH auto CACHE STRING
    "The instruction set (docs/portability.md): auto, none, or a value for -march such as x86-64-v3")

# Everything under src/ but src/platform/posix.c and the X11 and SDL displays
# is ISO C99 and sees only the standard headers. The platform layer is POSIX
# where the system has what it needs, and plain C99 otherwise (or on request).
if(RAYLAB_PLATFORM STREQUAL "auto")
  include(CheckSymbolExists)
  set(CMAKE_REQUIRED_DEFINITIONS -D_POSIX_C_SOURCE=200809L)
  check_symbol_exists(sigaction signal.h RAYLAB_HAVE_SIGACTION)
  check_symbol_exists(mkstemp stdlib.h RAYLAB_HAVE_MKSTEMP)
  check_symbol_exists(isatty unistd.h RAYLAB_HAVE_ISATTY)
  check_symbol_exists(clock_gettime time.h RAYLAB_HAVE_CLOCK_GETTIME)
  check_symbol_exists(fork unistd.h RAYLAB_HAVE_FORK)
  check_symbol_exists(poll poll.h RAYLAB_HAVE_POLL)
  unset(CMAKE_REQUIRED_DEFINITIONS)
  if(RAYLAB_HAVE_SIGACTION AND RAYLAB_HAVE_MKSTEMP AND RAYLAB_HAVE_ISATTY AND RAYLAB_HAVE_CLOCK_GETTIME
     AND RAYLAB_HAVE_FORK AND RAYLAB_HAVE_POLL)
    set(RAYLAB_PLATFORM_USED posix)
  else()
    set(RAYLAB_PLATFORM_USED iso)
  endif()
elseif(RAYLAB_PLATFORM STREQUAL "posix" OR RAYLAB_PLATFORM STREQUAL "iso")
  set(RAYLAB_PLATFORM_USED ${RAYLAB_PLATFORM})
else()
  message(FATAL_ERROR "RAYLAB_PLATFORM must be auto, posix or iso, not '${RAYLAB_PLATFORM}'")
endif()
message(STATUS "RayLab platform layer: ${RAYLAB_PLATFORM_USED}")

# Doubles evaluated in a wider format (the x87 unit: FLT_EVAL_METHOD 2) are
# rounded twice; renders then differ from every other machine's by a level
# here and there, and exact-value unit tests fail (docs/portability.md).
include(CheckCSourceCompiles)
check_c_source_compiles("#include <float.h>
#if FLT_EVAL_METHOD != 0
#error wider evaluation
#endif
int main(void) { return 0; }" RAYLAB_DOUBLES_AS_DOUBLES)
if(NOT RAYLAB_DOUBLES_AS_DOUBLES)
  message(WARNING "This compiler evaluates doubles in a wider format (FLT_EVAL_METHOD != 0, e.g. the x87): "
                  "renders will not be the same bytes as elsewhere. On 32-bit x86 add -msse2 -mfpmath=sse.")
endif()
# The instruction set (docs/portability.md, "Floating point"). auto:
# on a native x86-64 build whose machine runs x86-64-v3 (AVX2, 2013 on),
# -march=x86-64-v3, whose three-operand forms need fewer register copies
# (10 % fewer instructions on the sphere grid, the same pictures: no
# contraction and no fast-math, so every operation rounds as before); none:
# the compiler's default, a binary for any machine of the architecture.
set(raylab_march "")
if(RAYLAB_MARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_SIZEOF_VOID_P EQUAL 8
     AND NOT CMAKE_CROSSCOMPILING AND NOT CMAKE_C_FLAGS MATCHES "-march=|-m32")
    include(CheckCSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_c_source_runs("int main(void)
{
    __builtin_cpu_init();
    return !(__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") &&
             __builtin_cpu_supports(\"bmi\") && __builtin_cpu_supports(\"bmi2\"));
}" RAYLAB_MACHINE_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    if(RAYLAB_MACHINE_RUNS_X86_64_V3)
      set(raylab_march x86-64-v3)
    endif()
  endif()
elseif(NOT RAYLAB_MARCH STREQUAL "none" AND NOT RAYLAB_MARCH STREQUAL "")
  include(CheckCCompilerFlag)
  # (a result for each value: the check's answer is cached)
  string(MAKE_C_IDENTIFIER "RAYLAB_COMPILER_TAKES_MARCH_${RAYLAB_MARCH}" raylab_march_check)
  check_c_compiler_flag("-march=${RAYLAB_MARCH}" ${raylab_march_check})
  if(NOT ${raylab_march_check})
    message(FATAL_ERROR "RAYLAB_MARCH: the compiler does not accept -march=${RAYLAB_MARCH} "
                        "(use auto, none, or a value the compiler knows, such as x86-64-v3)")
  endif()
  set(raylab_march "${RAYLAB_MARCH}")
endif()
if(raylab_march)
  message(STATUS "RayLab instruction set: -march=${raylab_march}")
else()
  message(STATUS "RayLab instruction set: the compiler's default")
endif()
if(RAYLAB_PLATFORM_USED STREQUAL "iso")
  # The live displays are POSIX programs (poll, dlopen): only the null one.
  set(RAYLAB_WITH_X11 OFF)
  set(RAYLAB_WITH_SDL OFF)
endif()

# The tracer's hot path crosses files (a shape's test calls the shared root
# finder); link-time optimisation inlines across them. It cannot change a
# result: there is no fast-math and no contraction to reorder anything.
if(RAYLAB_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT RAYLAB_SANITIZE AND NOT RAYLAB_FUZZ)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT raylab_ipo_supported OUTPUT raylab_ipo_output LANGUAGES C)
  if(raylab_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()
add_feature_info(link-time-optimisation raylab_ipo_supported "inlining across files in Release builds")

# Optional packages: never REQUIRED; feature_summary lists what was found.
if(RAYLAB_WITH_PNG)
  find_package(PNG)
endif()
set_package_properties(PNG PROPERTIES TYPE OPTIONAL PURPOSE "PNG output (-fpng) and PNG resume")
if(RAYLAB_WITH_X11)
  find_package(X11)
endif()
set_package_properties(X11 PROPERTIES TYPE OPTIONAL PURPOSE "the X11 live display (-d1)")
if(RAYLAB_WITH_SDL)
  find_package(SDL2 CONFIG QUIET)
endif()
set_package_properties(SDL2 PROPERTIES TYPE OPTIONAL PURPOSE "the SDL2 live display")
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CHECK IMPORTED_TARGET check)
endif()
set_package_properties(CHECK PROPERTIES TYPE OPTIONAL
  DESCRIPTION "unit-test framework (Debian package 'check')" PURPOSE "the unit tests")
add_feature_info(png-output PNG_FOUND "PNG output through libpng")
add_feature_info(x11-display X11_FOUND "live display in an X11 window")
add_feature_info(sdl-display SDL2_FOUND "live display in an SDL2 window")
add_feature_info(unit-tests CHECK_FOUND "check-based unit tests")

# Warnings and floating-point rules for every RayLab target.
function(raylab_target_options target)
  # An undeclared function is an error in C99: with the standard headers in
  # their strict mode, a POSIX call outside the platform layer fails here.
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic -ffp-contract=off
                                           -Werror=implicit-function-declaration)
  if(RAYLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(RAYLAB_SANITIZE)
    # (gcc's "undefined" leaves out out-of-range float-to-integer conversions)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined,float-cast-overflow
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined,float-cast-overflow)
  endif()
  # 64-bit file offsets on 32-bit systems (glibc): an image may pass 2 GB.
  target_compile_definitions(${target} PRIVATE _FILE_OFFSET_BITS=64)
  if(raylab_march)
    target_compile_options(${target} PRIVATE -march=${raylab_march})
    target_link_options(${target} PRIVATE -march=${raylab_march})
  endif()
endfunction()

# Tests and tools may use POSIX (pipes, temporary files, fork); the program
# itself does so only through src/platform/posix.c.
function(raylab_posix_target target)
  raylab_target_options(${target})
  target_compile_definitions(${target} PRIVATE _POSIX_C_SOURCE=200809L)
endfunction()

# raylab_program_path(VAR target): how a test runs one of our programs. Built
# for another machine (CMAKE_CROSSCOMPILING_EMULATOR, tools/portability), it
# runs under the emulator through a small script in emulated/; CTest applies
# the emulator itself only to a test's own command, not to the programs a
# shell test starts.
function(raylab_program_path var target)
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(${var} $<TARGET_FILE:${target}> PARENT_SCOPE)
    return()
  endif()
  get_target_property(dir ${target} RUNTIME_OUTPUT_DIRECTORY)
  if(NOT dir)
    get_target_property(dir ${target} BINARY_DIR)
  endif()
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" emulator)
  file(WRITE ${PROJECT_BINARY_DIR}/emulated.in/${target}
       "#!/bin/sh\nexec '${emulator}' '${dir}/${target}${CMAKE_EXECUTABLE_SUFFIX}' \"$@\"\n")
  file(COPY ${PROJECT_BINARY_DIR}/emulated.in/${target} DESTINATION ${PROJECT_BINARY_DIR}/emulated
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(${var} ${PROJECT_BINARY_DIR}/emulated/${target} PARENT_SCOPE)
endfunction()

add_subdirectory(src)
add_subdirectory(tools)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# cmake --install (README.md): the program and the image tools a user needs,
# the manual page, the documentation it points to, the scenes, the editor
# files (docs/editors.md) and bash completion for all four programs.
set(RAYLAB_INSTALL_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/raylab CACHE PATH "Where the documentation goes")
set(RAYLAB_INSTALL_COMPLETIONDIR ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
    CACHE PATH "Where bash completion scripts go")
install(TARGETS raylab rl-join rl-imgdiff rl-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES docs/raylab.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY docs/ DESTINATION ${RAYLAB_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${RAYLAB_INSTALL_DOCDIR})
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/raylab/scenes)
set(raylab_editors ${PROJECT_SOURCE_DIR}/tools/editors)
install(FILES ${raylab_editors}/vim/syntax/raylab.vim DESTINATION ${CMAKE_INSTALL_DATADIR}/vim/vimfiles/syntax)
install(FILES ${raylab_editors}/vim/ftdetect/raylab.vim DESTINATION ${CMAKE_INSTALL_DATADIR}/vim/vimfiles/ftdetect)
install(DIRECTORY ${raylab_editors}/vim DESTINATION ${CMAKE_INSTALL_DATADIR}/raylab/editors)
install(FILES ${raylab_editors}/raylab.tmLanguage.json ${raylab_editors}/raylab.tmLanguage
        DESTINATION ${CMAKE_INSTALL_DATADIR}/raylab/editors)
install(FILES ${raylab_editors}/vscode/package.json ${raylab_editors}/vscode/language-configuration.json
              ${raylab_editors}/raylab.tmLanguage.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/raylab/editors/vscode)
foreach(program raylab rl-join rl-imgdiff rl-convert)
  install(FILES tools/completion/raylab.bash DESTINATION ${RAYLAB_INSTALL_COMPLETIONDIR} RENAME ${program})
endforeach()

feature_summary(WHAT ALL)
