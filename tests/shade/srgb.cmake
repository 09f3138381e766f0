raylab_add_suite(srgb test_srgb.c)
