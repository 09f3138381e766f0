# OpenSCAD's example Basics/CSG.scad (a cube and a sphere, joined,
# intersected and subtracted), exported to a binary STL and loaded into a
# Trianglelist with `stl` (an extension beyond RayLab 1.1). The mesh is not
# part of the sources: the build writes openscad-csg.stl beside this scene
# when OpenSCAD is installed (tools/models.cmake), or by hand:
#
#   openscad --export-format binstl -o scenes/models/openscad-csg.stl \
#       /usr/share/openscad/examples/Basics/CSG.scad
#
# OpenSCAD's models are z-up like RayLab's scenes, in millimetres: the
# three solids stand at x = -24, 0 and 24, each about 15 across.

Globals:
    picwidth 480
    picheight 240
    antialiasrec 2
    backgroundcolor 0.55 0.65 0.8
:end

Trianglelist:
    stl openscad-csg.stl
    texture:
        color 0.85 0.55 0.25
        phong 0.5
        phongsize 30
    :end
    # flat shading: the model has sharp edges (`smooth` would round them)
:end

Plane:
    normal 0 0 1
    offset -7.5
    texture:
        pattern checker
        colormap 2  0 0.9 0.9 0.9  1 0.35 0.4 0.45
        reflect 0.15 0.15 0.15
        transform: scale 6 6 6 :end
    :end
:end

Light:
    location 40 -70 90
    size 8
    softness 2
:end

Light:
    location -60 -40 40
    color 0.35 0.35 0.4
:end

Camera:
    location 12 -62 32
    viewpoint 0 0 -1
    aspect 8 4 5.4
:end
