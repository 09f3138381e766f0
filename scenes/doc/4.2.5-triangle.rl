# 4.2.5 Triangle
Triangle:
  corners 0 0 -1
          3 -2 4
          -5 -1 3
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
