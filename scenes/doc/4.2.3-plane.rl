# 4.2.3 Plane: all points with x = -1
Plane:
  normal 1 0 0
  offset -1
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
