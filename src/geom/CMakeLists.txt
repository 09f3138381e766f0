target_sources(raylab_core PRIVATE
  shape.c
  sphere.c
  ellipsoid.c
  plane.c
  box.c
  triangle.c
  trianglelist.c
  mesh_reader.c
  mesh_stl.c
  mesh_obj.c
  mesh_ply.c
  disc.c
  cylinder.c
  cone.c
  csg.c
  bvh.c
  world.c)
