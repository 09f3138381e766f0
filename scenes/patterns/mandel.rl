# mandel.rl: 4.4.3.10 mandel: the Mandelbrot set on the xy plane (x real, y imaginary),
# the same at every z. The floor shows the set twice its natural size; the sphere
# shows it again, turbulent (4.4.12: 'ever seen a turbulent mandelbrot set?').
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0.1 0.1 0.2
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern mandel
        colormap 5
            0.0  0 0 0.4
            0.05 0 0.6 1
            0.15 1 1 1
            0.99 1 0.5 0
            1.0  0 0 0      # inside the set
        transform:
            scale 2 2 2
        :end
    :end
:end

Sphere:
    centre 1.2 2 1
    radius 1
    texture:
        pattern mandel
        colormap 4
            0.0  0.3 0 0
            0.1  1 0.3 0
            0.99 1 1 0.5
            1.0  0 0 0
        turbulence 0.1
        transform:
            scale 0.8 0.8 0.8
            rotate 90 0 0    # the set stands upright, facing -y
            move 1.76 0 1    # and its middle (-0.7, 0) meets the sphere's
        :end
    :end
:end

Light:
    location 4 -8 9
    color 1 1 1
:end

Camera:
    location 0 -7 4.5
    viewpoint -0.6 0.5 0.3
:end
