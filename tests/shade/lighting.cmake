raylab_add_suite(lighting test_lighting.c)
