# 4.8.1 Bounding volumes
Cylinder:
    start -3 2 1
    end   3 2 1
    radius 1
    bounding box:
        corners -3 1 0
                3 3 2
    :end
:end
Csg:
    Sphere: :end and Sphere: centre 0.5 0 0 :end
    bounding sphere:
        centre 0.25 0 0
        radius 1.5
    :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
