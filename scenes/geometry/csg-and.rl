# Csg 'and' (4.3.1) of a box and a sphere, and of three spheres; the same
# shapes drawn small alongside for reference.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Csg:
    Box: corners -1 -1 0 1 1 2 texture: color 1 0.5 0.2 :end :end
    and
    Sphere: centre 0 -0.4 1.8 radius 1.1 texture: color 0.3 0.6 1 :end :end
    transform: move -1.6 0 0 :end
:end
Csg:
    Sphere: centre 0 0 1 radius 0.8 texture: color 0.3 1 0.4 :end :end
    and
    Sphere: centre 0.6 0 1.2 radius 0.7 texture: color 1 1 0.3 :end :end
    and
    Sphere: centre 0.3 -0.5 0.6 radius 0.6 texture: color 1 0.3 1 :end :end
    transform: move 1.6 0 0 :end
:end
Camera: location 0 -8 4.5 viewpoint 0 0 1 :end
