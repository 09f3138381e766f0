# Nested Csg (4.3): (box minus cylinder) or (sphere and plane), minus a
# Csg of cylinders, and an and/minus mix; a plane in Csg cuts half-spaces.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Csg:
    Csg:
        Csg:
            Box: corners -1 -1 0 1 1 2 :end
            minus
            Cylinder: start 0 -2 1 end 0 2 1 radius 0.6 texture: color 0.3 0.6 1 :end :end
        :end
        or
        Csg:
            Sphere: centre 0 0 2 radius 0.9 texture: color 0.3 1 0.4 :end :end
            and
            Plane: normal 0 0 -1 offset -2.2 texture: color 1 1 0.3 :end :end
        :end
    :end
    minus
    Csg:
        Cylinder: start -2 0 0.4 end 2 0 0.4 radius 0.25 :end
        plus
        Cylinder: start 0 0 -1 end 0 0 3.5 radius 0.25 :end
    :end
    transform: rotate 0 0 25 :end
:end
Csg:
    Sphere: centre 2.8 0 1 radius 1 texture: color 1 0.3 1 :end :end
    minus Box: corners 2.8 -2 1 4 2 3 :end
    and Plane: normal -1 -1 0 offset -2 :end
:end
Camera: location 0 -8 5 viewpoint 0.5 0 1 :end
