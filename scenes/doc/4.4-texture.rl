# 4.4 Textures
Plane:
  normal 0 0 1
  offset -2
  texture:
      color 0.5 0.4 0.8
      reflect 0.5 0.4 0.5
      phong 0.6
  :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
