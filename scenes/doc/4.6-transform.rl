# 4.6 Transform: the two orders of the documentation, and a texture scaled by 2
Box:
  transform:
      rotate 30 0 0      # rotate 30 degrees around the x-axis
      scale 3 0.6 1     # scale 3*x, 0.6*y and 1*z
      move -3 0 4       # move the object -3*x +4*z from its current
  :end                 # location
:end
Box:
  transform:
      move -3 0 4
      rotate 30 0 0
      scale 3 0.6 1
  :end
:end
Sphere:
  texture:
    pattern checker
    transform:
      scale 2 2 2
    :end
  :end
  transform: none :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
