# Bounding volumes (4.8): a bounded cylinder (4.8.1's example), a bounded
# Csg, a bound moved by a later transform, and a bound smaller than its
# object, which clips it (4.8.2 warns against this).
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Cylinder: start -3 2 1 end 3 2 1 radius 1 bounding box: corners -3 1 0 3 3 2 :end :end
Csg:
    Sphere: centre -2 -1 1 radius 1 :end and Sphere: centre -1.4 -1 1 radius 1 texture: color 0.3 0.6 1 :end :end
    bounding sphere: centre -1.7 -1 1 radius 1.5 :end
:end
Sphere: radius 0.8 texture: color 0.3 1 0.4 :end bounding box: corners -1 -1 -1 1 1 1 :end
    transform: move 1 -1 0.8 :end :end
Sphere: centre 3 -1 1 radius 1 texture: color 1 1 0.3 :end bounding box: corners 2 -2 0 4 0 1.3 :end :end
Camera: location 0 -9 5 viewpoint 0 0 1 :end
