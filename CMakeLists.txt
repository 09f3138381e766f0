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
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic -ffp-contract=off)
  if(RAYLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(RAYLAB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  target_compile_definitions(${target} PRIVATE _POSIX_C_SOURCE=200809L)
endfunction()

add_subdirectory(src)
add_subdirectory(tools)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

install(TARGETS raylab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES docs/raylab.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/raylab/scenes)

feature_summary(WHAT ALL)
