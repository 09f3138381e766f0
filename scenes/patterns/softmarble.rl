# softmarble.rl: 4.4.3.8 softmarble: the lines of marble with a smooth
# raised-cosine profile. Same layout as marble.rl for comparison.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern softmarble
        colormap 3
            0.0  0.95 0.95 0.9
            0.7  0.8 0.8 0.75
            1.0  0.2 0.2 0.25
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern softmarble
        colormap 3
            0.0  0.1 0.3 0.1
            0.5  0.3 0.7 0.4
            1.0  0.9 1 0.9
        turbulence 0.35
        phong 0.8
        phongsize 40
        transform:
            scale 0.6 0.6 0.6
            rotate 0 30 20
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
