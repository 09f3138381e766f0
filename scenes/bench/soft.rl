# Benchmark: soft shadows. A large soft light (softness 4: 25 shadow rays)
# over a floor with a sphere, a box and a cylinder.
Globals: picwidth 320 picheight 240 :end
Plane: texture: color 0.9 0.9 0.9 :end :end
Sphere: centre -1.5 0 1 radius 1 texture: color 1 0.4 0.3 phong 0.6 :end :end
Box: corners 0.5 -0.5 0 2 1 1.5 texture: color 0.3 0.5 1 :end :end
Cylinder: start 0 2.5 0 end 0 2.5 2.5 radius 0.5 texture: color 0.4 0.9 0.4 :end :end
Light: location 4 -4 8 size 3 softness 4 jitter 0.5 :end
Camera: location 0 -9 5 viewpoint 0 0.5 0.5 :end
