# none.rl: 4.4.3.13 none: a single colour, index 0 of the colormap. The floor's
# colormap is white to black, so it shows white; the sphere uses the default
# texture (color 1 0.3 0) as it would with no texture section.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern none
        colormap 2
            0 0.9 0.9 0.9
            1 0 0 0
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern none
    :end
:end

Sphere:
    centre 1.6 -0.6 0.5
    radius 0.5
    texture:
        color 0.2 0.5 1
        pattern none
        phong 0.9
        phongsize 50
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
