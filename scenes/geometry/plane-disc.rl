# Planes and discs (4.2.3, 4.2.7): two-sided, tilted, offset.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: normal 0 0 1 offset 0 texture: color 0.8 0.8 0.8 :end :end
Plane: normal 0 -1 0 offset -6 texture: color 0.5 0.6 0.9 :end :end
Disc: centre -2 0 1.2 normal 0 -1 0.3 radius 1 texture: color 1 0.5 0.2 :end :end
Disc: centre 1.5 1 1 normal 1 -1 1 radius 1.2 texture: color 0.3 1 0.4 :end :end
Disc: radius 0.8 texture: color 1 1 0.3 :end transform: rotate 90 0 0 move 0 -1.5 0.8 :end :end
Camera: location 0 -9 3 viewpoint 0 0 1 :end
