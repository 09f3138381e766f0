# 4.2.4 Box: a cube with corners (0,0,0) and (2,2,2)
Box:
  corners 0 0 0
          2 2 2
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
