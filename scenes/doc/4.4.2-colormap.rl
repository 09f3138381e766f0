# 4.4.2 Colormap: the colours of the rainbow
Sphere:
  texture:
    pattern gradient
    colormap 7                # This colormap contains seven entries
      0.0  0.4 0.0 0.7        # The first entry (at 0.0) has the color
      0.3   0.0 0.0 0.9        #  0.4 0 0.7
      0.4   0.0 0.4 1.0
      0.6   0.0 1.0 0.0
      0.75  1.0 1.0 0.0
      0.9   1.0 0.0 0.0
      1.0   0.4 0.0 0.0        # The last entry (at 1.0) has the color
                               #  0.4 0 0
  :end
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
