# spots.rl: 4.4.3.4 spots: 3-D spots of radius 0.5 centred on the integer points.
# The floor z = 0 passes through the spot centres, so it shows full-size spots;
# the colormap is the Deftexture example of 4.5 (red spots fading to black).
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern spots
        colormap 4
            0.0 1 0 0
            0.7 1 0 0
            0.8 0.2 0.2 0.2
            1.0 0 0 0
    :end
:end

Sphere:
    centre 0 0 1
    radius 1
    texture:
        pattern spots
        colormap 3
            0.0 1 1 1
            0.6 0.3 0.6 1
            1.0 0 0 0.3
        transform:
            scale 0.4 0.4 0.4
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
