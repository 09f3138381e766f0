# Included at the end of project() by a cross toolchain file: every
# find_library finds static archives only.
set(CMAKE_FIND_LIBRARY_SUFFIXES .a)
