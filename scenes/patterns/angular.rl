# angular.rl: 4.4.3.12 angular: the angle from +x, counter-clockwise around z, as
# the index (0 to 1 in one turn). The floor shows the rainbow of 4.4.2 swept round
# the origin (the seam, where red meets purple, lies along +x); the sphere,
# twisted (4.6.5), turns the sweep into a spiral.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern angular
        colormap 7
            0.0  0.4 0.0 0.7
            0.3  0.0 0.0 0.9
            0.4  0.0 0.4 1.0
            0.6  0.0 1.0 0.0
            0.75 1.0 1.0 0.0
            0.9  1.0 0.0 0.0
            1.0  0.4 0.0 0.0
    :end
:end

Sphere:
    centre -1.3 1.3 1
    radius 1
    texture:
        pattern angular
        colormap 3
            0.0 1 1 1
            0.5 0 0.5 1
            1.0 1 1 1
        transform:
            twist 2
            move -1.3 1.3 0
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
