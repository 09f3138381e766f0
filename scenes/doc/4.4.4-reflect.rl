# 4.4.4 Reflect: 70% of all light
Sphere:
  texture:
    reflect 0.7 0.7 0.7          # red=70%, green=70%, blue=70%
  :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
