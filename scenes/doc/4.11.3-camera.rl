# 4.11.3 Aspect: a camera with extreme tele-zoom
Sphere: :end
Light:
    location 3 -8 4
:end
Camera:
  location    0 -100 30    # We have to back off a bit due
  viewpoint   0 0 0      # to the zooming
  aspect      4 3 20
:end
