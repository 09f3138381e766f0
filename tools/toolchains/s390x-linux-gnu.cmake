# Cross build for big-endian 64-bit IBM Z (s390x), run under qemu-user
# (tools/portability, docs/portability.md). Debian: gcc-s390x-linux-gnu,
# libc6-dev-s390x-cross, qemu-user. Programs are linked statically, so
# qemu-s390x needs no s390x dynamic loader or libraries to run them.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR s390x)
set(CMAKE_C_COMPILER s390x-linux-gnu-gcc)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-s390x)
set(CMAKE_EXE_LINKER_FLAGS_INIT -static)

# The s390x libraries: the cross C library, and Debian's check unpacked by
# tools/portability into RAYLAB_CROSS_DEPS (passed on the command line).
set(CMAKE_FIND_ROOT_PATH /usr/s390x-linux-gnu ${RAYLAB_CROSS_DEPS})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Static libraries only: libm.a, not libm.so (the platform files reset the
# suffixes after a toolchain file, so this runs at the end of project()).
set(CMAKE_PROJECT_INCLUDE ${CMAKE_CURRENT_LIST_DIR}/static-libraries.cmake)
