# invert (4.3.2): a box 'and' an inverted sphere (the same as minus), an
# inverted plane in a Csg, and an inverted sphere alone (seen from outside,
# its surface faces inwards).
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Csg:
    Box: corners -3 -1 0 -1 1 2 :end
    and
    Sphere: centre -2 -1 2 radius 1.2 invert texture: color 0.3 0.6 1 :end :end
:end
Csg:
    Sphere: centre 0.5 0 1 radius 1 texture: color 0.3 1 0.4 :end :end
    and
    Plane: normal 1 0 0 offset 0.5 invert :end
:end
Csg:
    Csg:
        Sphere: centre 2.8 0 1 radius 1 texture: color 1 1 0.3 :end :end
        and Box: corners 2 -2 0 4 -0.3 3 :end
        invert
    :end
    and Box: corners 1.5 -1.5 0 4.5 1.5 2.5 :end
:end
Camera: location 0 -8 5 viewpoint 0 0 1 :end
