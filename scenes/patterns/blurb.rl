# blurb.rl: 4.4.3.9 blurb: solid noise mapped to 0..1. The floor shows the plain
# noise ('a bit stiff'); the sphere has turbulence to give it life.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern blurb
        colormap 3
            0.0 0.2 0.15 0.1
            0.5 0.6 0.55 0.5
            1.0 1 1 0.95
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern blurb
        colormap 4
            0.0  0 0 0.3
            0.35 0 0.3 0.8
            0.6  0.9 0.9 1
            1.0  1 1 1
        turbulence 0.3
        transform:
            scale 0.5 0.5 0.5
        :end
    :end
:end

Light:
    location 4 -8 9
    color 1 1 1
:end

Camera:
    location 1.5 -7 4
    viewpoint 0 0 0.8
:end
