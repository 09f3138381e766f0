# Benchmark: an anti-aliased render (antialiasrec 3, threshold 0.3): a
# checker floor to the horizon and thin high-contrast shapes.
Globals: picwidth 320 picheight 240 antialiasrec 3 antialiasthreshold 0.3 :end
Plane: texture: pattern checker colormap 2 0 1 1 1 1 0.1 0.1 0.1 :end :end
Sphere: centre 0 2 1 radius 1 texture: color 1 0.2 0.1 phong 0.8 phongsize 30 :end :end
Cylinder: start -3 1 0 end -2 4 3 radius 0.08 texture: color 0.2 0.3 1 :end :end
Cylinder: start 3 1 0 end 2 5 3.5 radius 0.08 texture: color 0.2 1 0.3 :end :end
Box: corners 1.0 -1.5 0 1.8 -1.4 2.5 texture: color 1 1 0.2 :end :end
Light: location 5 -10 12 :end
Camera: location 0 -8 3 viewpoint 0 3 0.8 :end
