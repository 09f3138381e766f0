# 4.9.1 Noshadow and shadow
Sphere:
    centre -3 4 7
    radius 0.5
    texture:
        color 1 1 1
    :end
    noshadow          # This sphere will not cast any shadows
:end
Csg:
    Sphere: noshadow :end or Sphere: centre 1 0 0 :end
    shadow
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
