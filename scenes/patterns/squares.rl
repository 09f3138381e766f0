# squares.rl: 4.4.3.6 squares: unit cells centred on the integer points, index 0 at
# the centre rising with the largest of |dx|, |dy|, |dz| to 1 at the cell faces.
# The floor z = 0 passes through the centres; the sphere shows the 3-D cells.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern squares
        colormap 3
            0.0 1 1 1
            0.8 0.9 0.6 0.1
            1.0 0.2 0.1 0
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern squares
        colormap 2
            0 0 1 0.5
            1 0 0.1 0.1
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
