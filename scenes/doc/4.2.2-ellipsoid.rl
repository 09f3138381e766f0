# 4.2.2 Ellipsoid
Ellipsoid:
  centre 0 0 3
  radius 2 1.5 4
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
