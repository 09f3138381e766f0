# Triangles, trianglelists, the bounding volume hierarchy and the world.
raylab_add_suite(triangle test_triangle.c)
raylab_add_suite(trianglelist test_trianglelist.c)
raylab_add_suite(bvh test_bvh.c)
raylab_add_suite(world test_world.c)
raylab_add_suite(light_buffer test_light_buffer.c)
# The mesh readers (STL, OBJ, PLY) and smooth shading.
raylab_add_suite(mesh_stl test_mesh_stl.c)
raylab_add_suite(mesh_obj test_mesh_obj.c)
raylab_add_suite(mesh_ply test_mesh_ply.c)
raylab_add_suite(mesh_smooth test_mesh_smooth.c)
raylab_add_shell_test(mesh.models test_mesh_models.sh)
