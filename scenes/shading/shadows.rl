# Shadows (4.9.1, 4.10): two lights, a noshadow sphere that casts none, a
# Csg whose noshadow overrides its shapes.
Globals: picwidth 160 picheight 120 :end
Plane: texture: color 0.9 0.9 0.9 :end :end
Sphere: centre -2 0 1 radius 1 :end
Sphere: centre 0.5 0 1 radius 0.8 texture: color 0.3 0.6 1 :end noshadow :end
Csg: Box: corners 2 -0.5 0 3 0.5 2 shadow :end or Sphere: centre 2.5 0 2 radius 0.6 :end noshadow :end
Box: corners -1 1.5 0 1 1.7 1.5 texture: color 0.3 1 0.4 :end :end
Light: location 4 -6 8 :end
Light: location -6 -4 5 color 0.5 0.4 0.3 :end
Camera: location 0 -8 5 viewpoint 0 0 0.8 :end
