# The utilities: affine maps.
raylab_add_suite(affine test_affine.c)
# The floating-point helpers of the hot paths (src/util/fp.h).
raylab_add_suite(fp test_fp.c)
