# mandel.rl: the example scene of 4.4.3.10: the Mandelbrot set as a texture
# pattern (x is the real axis, y the imaginary axis, at most 100 iterations)
# on the plane z = 0, seen from above. A point that escapes at iteration n has
# index (n - 1) / 100, a point inside the set index 1 (docs/textures.md), so
# the colormap spends most of its range near 0, where nearly all the plane
# lies, and ends in a hard step to black for the set itself.
Globals:
    picwidth 160
    picheight 120
    backgroundcolor 0 0 0
:end

Plane:
    normal 0 0 1
    offset 0
    texture:
        pattern mandel
        colormap 8
            0.0   0.0 0.0 0.2
            0.02  0.0 0.1 0.6
            0.04  0.0 0.5 1.0
            0.07  0.6 0.9 1.0
            0.12  1.0 1.0 0.6
            0.3   1.0 0.6 0.0
            0.99  0.6 0.0 0.0
            1.0   0.0 0.0 0.0   # inside the set
        ambient 0.4
        diffuse 0.7
        phong 0
        transform:
            scale 2 2 2        # the set spans x -4 .. 1, y -2.5 .. 2.5
        :end
    :end
:end

Light:
    location -1.5 -2 12
    color 1 1 1
:end

Camera:
    location -1.5 -2.5 7.5     # high above, tilted a little towards +y
    viewpoint -1.5 0 0
:end
