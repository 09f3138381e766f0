# Spheres and ellipsoids (4.2.1, 4.2.2), plain, moved, scaled and rotated.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Sphere: centre -2.5 0 1 radius 1 :end
Ellipsoid: centre 0 0 1.5 radius 0.6 1 1.5 texture: color 0.3 0.6 1 phong 0.6 :end :end
Sphere: texture: color 0.3 1 0.4 :end transform: scale 1 0.4 1 rotate 0 0 30 move 2.5 0 1 :end :end
Ellipsoid: radius 0.3 0.3 0.8 texture: color 1 1 0.3 :end transform: rotate 60 0 0 move 0 -2 0.5 :end :end
Camera: location 0 -9 4 viewpoint 0 0 1 :end
