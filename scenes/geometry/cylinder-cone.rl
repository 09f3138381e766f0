# Cylinders and cones closed by discs (4.2.8, 4.2.9): upright, lying,
# a cone to a point, a frustum, RayLab 1.0's height form.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Cylinder: start -3 0 0 end -3 0 2 radius 0.6 :end
Cylinder: start -1.5 -1 0.4 end 0.5 0.5 0.4 radius 0.4 texture: color 0.3 0.6 1 :end :end
Cone: start 1.5 0 0 end 1.5 0 2.2 radius start 0.8 end 0 texture: color 0.3 1 0.4 :end :end
Cone: start 3 0.5 0.5 end 3.5 -0.5 1.8 radius start 0.3 end 0.7 texture: color 1 1 0.3 :end :end
Cylinder: radius 0.3 height 1.5 texture: color 1 0.3 1 :end transform: move 0 -2 0 :end :end
Camera: location 0 -9 5 viewpoint 0 0 0.8 :end
