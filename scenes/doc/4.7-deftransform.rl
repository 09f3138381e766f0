# 4.7 Deftransform
Deftransform:
    rotate 30 -45 17
    move   10 0 -5
:end
Sphere: :end
Box: :end
Deftransform:
    none
:end
Sphere: centre 0 0 2 :end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
