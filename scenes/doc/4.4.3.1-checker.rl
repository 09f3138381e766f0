# 4.4.3.1 checker: a blue and green checkered texture
Plane:
texture:
  pattern checker
  colormap 2
    0 0 0 1      # index = 0.0, color = 0.0 0.0 1.0
    1 0 1 0      # index = 1.0, color = 0.0 1.0 0.0
:end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
