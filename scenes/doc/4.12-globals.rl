# 4.12 Globals: every example of 4.12.x
Globals:
    picwidth 640
    picheight 480
    format ppm          # Use PPM image output
    recdepth 1
    display 1
    antialiasrec 3
    antialiasthreshold 0.4
    antialiasjitter 0.05
    backgroundcolor 0.3 0.0 0.0    # Dark red sky
    fogdistance 20
    fogcolor 0.9 0.8 1.0    # Bright, slightly blue/purple fog
    quickscan
    trace
:end
Sphere: :end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
