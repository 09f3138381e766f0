# 4.2.6 Trianglelist (the documentation elides further corners with "...")
Trianglelist:
  corners 0 0 0      1 0 0      1 0 1
  corners 0 0 0      0 1 1      1 0 1
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
