# Boxes (4.2.4): corners in any order, rotated and scaled.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Box: corners -3 -0.5 0 -2 0.5 1 :end
Box: corners 1 1 2 0 0 0 texture: color 0.3 0.6 1 :end transform: rotate 0 0 45 move -0.2 0 0 :end :end
Box: corners 2 -0.5 0.2 3.2 0.7 1.2 texture: color 0.3 1 0.4 :end transform: rotate 20 30 0 :end :end
Box: texture: color 1 1 0.3 :end transform: scale 2 0.2 0.2 move -1 -2 0 :end :end
Camera: location 0 -9 5 viewpoint 0 0 0.6 :end
