# 4.5 Deftexture
Deftexture:
    reflect 0.6 0.6 0.6
    pattern spots
    colormap 4
            0.0 1 0 0
            0.7 1 0 0
            0.8 0.2 0.2 0.2
            1.0 0 0 0
:end
Sphere: :end
Deftexture:
    default
:end
Sphere: centre 3 0 0 :end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
