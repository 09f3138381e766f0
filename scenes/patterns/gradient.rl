# gradient.rl: 4.4.3.5 gradient: index = frac(z). The floor at z = 0 lies
# exactly on a band edge and must be one uniform colour (index 0); the back
# wall and the sphere show horizontal bands, one per unit of height.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern gradient
        colormap 2
            0 0.8 0.8 0.8
            1 0 0 0
    :end
:end

Plane:
    normal 0 -1 0
    offset -4          # the wall y = 4, facing the camera
    texture:
        pattern gradient
        colormap 3
            0.0 0 0 0.5
            0.5 0 0.7 1
            1.0 1 1 1
    :end
:end

Sphere:
    centre 0 0 1.2
    radius 1.2
    texture:
        pattern gradient
        colormap 2
            0 1 0.9 0
            1 0.8 0 0.2
        transform:
            scale 0.5 0.5 0.5    # two bands per unit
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
