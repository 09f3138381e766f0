# A soft light (4.10.3) seen in a mirror (4.4.4): the soft shadows of the
# reflected points are jittered by the reflected rays' own ids.
Globals: picwidth 160 picheight 120 :end
Plane: texture: color 0.6 0.6 0.6 reflect 0.5 0.5 0.5 :end :end
Sphere: centre -1 0 1 radius 1 texture: color 1 0.4 0.2 reflect 0.3 0.3 0.3 :end :end
Box: corners 0.8 -0.5 0 2 0.7 1.6 texture: color 0.3 0.6 1 :end :end
Light: location 3 -4 7 size 2 softness 3 jitter 0.3 :end
Camera: location 0 -7 4 viewpoint 0.3 0 0.6 :end
