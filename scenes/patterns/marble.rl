# marble.rl: 4.4.3.7 marble: distorted lines parallel to the yz plane (the index
# varies with x) with a sharp triangle profile. The floor shows the pattern
# 'as-is'; the sphere adds turbulence, a rotation and a scale, as 4.4.3.7 advises.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern marble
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
        pattern marble
        colormap 4
            0.0  1 1 1
            0.6  0.9 0.85 0.8
            0.85 0.5 0.4 0.4
            1.0  0.1 0.05 0.05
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
