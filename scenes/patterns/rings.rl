# rings.rl: 4.4.3.3 rings: like circles but around the z axis (index = frac(distance
# from the z axis)), so the rings extend along z: the upright cylinder beside
# the axis and the sphere show them as vertical stripes.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern rings
        colormap 2
            0 0.9 0.9 0.9
            1 0.1 0.3 0.6
    :end
:end

Sphere:
    centre 1.5 0.5 1
    radius 1
    texture:
        pattern rings
        colormap 2
            0 1 0.8 0.2
            1 0.6 0 0
        transform:
            scale 0.3 0.3 0.3
        :end
    :end
:end

Cylinder:
    radius 0.6
    start -1.5 1 0
    end -1.5 1 2
    texture:
        pattern rings
        colormap 2
            0 0.2 1 0.2
            1 0 0.2 0
        transform:
            scale 0.2 0.2 0.2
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
