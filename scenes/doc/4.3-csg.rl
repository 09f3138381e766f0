# 4.3 Csg: the layout of the documentation with real shapes and every operator
Csg:
    Sphere:                 # First shape in CSG section
        radius 1.5
    :end
    minus
    Box:                    # Second shape in CSG section
        corners -1 -1 -1  1 1 1
    :end
    and
    Plane:                  # N:th shape in CSG section
        normal 0 0 1
        offset 1
    :end
:end
Csg:
    Sphere: centre 3 0 0 :end
    or
    Sphere: centre 4 0 0 :end
    transform: move 0 0 2 :end
:end
Csg:
    Cylinder: start -3 0 0 end -3 0 2 radius 0.5 :end
    plus
    Cone: start -3 0 2 end -3 0 3 radius start 0.8 end 0 :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
