# checker.rl: 4.4.3.1 checker: unit cubes with corners at integer points, index 0 or 1
# by the parity of floor(x)+floor(y)+floor(z). The floor z = 0 lies exactly on
# cube faces and must be a clean chess-board; the sphere cuts through cubes.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern checker
        colormap 2
            0 0 0 1      # index 0: blue (the example of 4.4.3.1)
            1 0 1 0      # index 1: green
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern checker
        colormap 2
            0 1 1 1
            1 0.8 0 0
        phong 0.6
        transform:
            scale 0.5 0.5 0.5    # cubes of side 0.5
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
