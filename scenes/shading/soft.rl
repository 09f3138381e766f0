# Soft light-sources (4.10.3): softness 3 (16 shadow rays), size 2.
Globals: picwidth 160 picheight 120 :end
Plane: texture: color 0.9 0.9 0.9 :end :end
Sphere: centre -1 0 1 radius 1 :end
Box: corners 0.8 -0.5 0 2 0.7 1.6 texture: color 0.3 0.6 1 :end :end
Light: location 3 -4 7 size 2 softness 3 jitter 0.3 :end
Camera: location 0 -7 4 viewpoint 0.3 0 0.6 :end
