# circles.rl: 4.4.3.2 circles: onion rings around the origin, index = frac(distance).
# The floor shows circles around (0,0,0); the sphere, centred on the origin's
# vertical, shows the shells as bands.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern circles
        colormap 3
            0.0  1 1 0.6
            0.5  1 0.5 0
            1.0  0.4 0 0
    :end
:end

Sphere:
    centre -1.2 1 1
    radius 1
    texture:
        pattern circles
        colormap 2
            0 0.2 0.6 1
            1 0 0 0.2
        transform:
            scale 0.25 0.25 0.25    # four shells per unit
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
