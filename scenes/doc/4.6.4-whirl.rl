# 4.6.4 Whirl and 4.6.5 Twist: texture-only transforms
Plane:
  texture:
    pattern checker
    transform:
      whirl  2.5  0.3    # radius = 2.5, intensity = 0.3
    :end
  :end
:end
Cylinder:
  start 2 0 0 end 2 0 3 radius 0.8
  texture:
    pattern checker
    transform:
      scale 0.3 0.3 0.3
      twist 2
    :end
  :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
