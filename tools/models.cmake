# rl-bench-mesh: where the time of loading a mesh file goes
# (docs/performance.md, "Meshes from files"). A tool, not a test.
add_executable(rl-bench-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bench_mesh.c)
raylab_posix_target(rl-bench-mesh)
target_include_directories(rl-bench-mesh PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rl-bench-mesh PRIVATE raylab_core)

# Meshes of the scenes in scenes/models/, made from OpenSCAD's own example
# models when OpenSCAD (Debian `openscad`) is installed: each is written
# beside its scene (git ignores it; a mesh file is not committed), once,
# by the first build, through a temporary name so that builds running at
# the same time never see half a file. Without OpenSCAD the scenes say how
# to make the mesh by hand, and the tests that need it skip.
find_program(RAYLAB_OPENSCAD openscad)
set(raylab_openscad_examples /usr/share/openscad/examples)
if(NOT RAYLAB_OPENSCAD OR NOT EXISTS ${raylab_openscad_examples}/Basics/CSG.scad)
  message(STATUS "OpenSCAD not found: scenes/models/ meshes are not made (apt-get install openscad)")
  return()
endif()

set(raylab_model_mesh ${PROJECT_SOURCE_DIR}/scenes/models/openscad-csg.stl)
string(MD5 raylab_build_id "${PROJECT_BINARY_DIR}")
string(SUBSTRING ${raylab_build_id} 0 8 raylab_build_id)
set(raylab_model_part ${raylab_model_mesh}.${raylab_build_id}.part)
add_custom_command(
  OUTPUT ${raylab_model_mesh}
  COMMAND ${RAYLAB_OPENSCAD} -q --export-format binstl -o ${raylab_model_part}
          ${raylab_openscad_examples}/Basics/CSG.scad
  COMMAND ${CMAKE_COMMAND} -E rename ${raylab_model_part} ${raylab_model_mesh}
  DEPENDS ${raylab_openscad_examples}/Basics/CSG.scad
  COMMENT "Exporting OpenSCAD's Basics/CSG.scad to scenes/models/openscad-csg.stl"
  VERBATIM)
add_custom_target(rl-model-meshes ALL DEPENDS ${raylab_model_mesh})
