# 32-bit x86 build with the native gcc or clang (-m32), run directly or
# under qemu-i386
# (tools/portability, docs/portability.md). Debian: lib32gcc-12-dev and
# libc6-dev-i386 (what gcc-multilib installs; gcc-multilib itself conflicts
# with the s390x cross compiler), and Debian's check for i386, which
# tools/portability unpacks into RAYLAB_CROSS_DEPS.
#
# SSE2 arithmetic (-mfpmath=sse): C99 lets a compiler carry doubles in a
# wider format (x87: FLT_EVAL_METHOD 2); with SSE2 it carries none, so the
# renders are the same bytes as on 64-bit machines. RAYLAB_X87=ON builds for
# the x87 unit instead, which RayLab does not support: the golden images stay
# within their tolerance, but unit tests that compare exact values fail
# (docs/portability.md).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_LIBRARY_ARCHITECTURE i386-linux-gnu)
# RAYLAB_CROSS_DEPS/include/asm stands for the /usr/include/asm link that
# gcc-multilib would make (the x86 <asm/*.h> serve both word sizes).
set(CMAKE_C_FLAGS_INIT "-m32 -isystem ${RAYLAB_CROSS_DEPS}/include")
if(NOT RAYLAB_X87)
  string(APPEND CMAKE_C_FLAGS_INIT " -msse2 -mfpmath=sse")
endif()
# Static, like the s390x build: where the kernel cannot run 32-bit programs
# (no IA-32 emulation), tools/portability passes RAYLAB_EMULATOR=qemu-i386.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-m32 -static")
if(RAYLAB_EMULATOR)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${RAYLAB_EMULATOR})
endif()
set(CMAKE_FIND_ROOT_PATH ${RAYLAB_CROSS_DEPS})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_PROJECT_INCLUDE ${CMAKE_CURRENT_LIST_DIR}/static-libraries.cmake)
