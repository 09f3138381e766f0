# 4.2.8 Cylinder along the x axis, ends at (-3,0,0) and (3,0,0)
Cylinder:
    radius 1.4
    start -3 0 0
    end 3 0 0
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
