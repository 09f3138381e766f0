# 4.4.11 Image: an image section in a texture
Sphere:
  texture:
    image:
      iff textures/myface.iff
      matype planar
      tile
      nointerpolate
    :end
  :end
:end
Box:
  corners 2 0 0 3 1 1
  texture:
    image:
      ppm textures/myface.ppm
      maptype spherical
      interpolate
      notile
      transform: scale 2 1 1 :end
    :end
  :end
:end
Cylinder:
  start -3 0 0 end -3 0 2
  texture:
    image:
      tga textures/myface.tga
      matype cylindrical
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
