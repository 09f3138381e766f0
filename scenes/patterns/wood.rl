# wood.rl: 4.4.3.11 wood: rings around the z axis whose radius wavers with the angle
# and with z. As 4.4.3.11 suggests, the sphere's wood is tilted a little and has
# a small turbulence; the floor shows the plain pattern.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern wood
        colormap 3
            0.0 0.85 0.6 0.3
            0.8 0.7 0.45 0.2
            1.0 0.35 0.2 0.05
        transform:
            scale 0.5 0.5 0.5
        :end
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern wood
        colormap 4
            0.0 0.9 0.7 0.4
            0.6 0.8 0.55 0.3
            0.8 0.5 0.3 0.1
            1.0 0.3 0.15 0.05
        turbulence 0.05
        phong 0.5
        transform:
            scale 0.2 0.2 0.2
            rotate 10 5 0
            move 0.3 0 0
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
