# The utilities: affine maps.
raylab_add_suite(affine test_affine.c)
