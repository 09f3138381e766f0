# Triangles, trianglelists, the bounding volume hierarchy and the world.
raylab_add_suite(triangle test_triangle.c)
raylab_add_suite(trianglelist test_trianglelist.c)
raylab_add_suite(bvh test_bvh.c)
raylab_add_suite(world test_world.c)
