# Inverted transparent spheres as air bubbles in water (4.3.2): inside the
# water box they bend light the other way.
Globals: picwidth 160 picheight 120 backgroundcolor 0.3 0.4 0.6 :end
Plane: texture: pattern checker colormap 2 0 1 1 0.9 1 0.3 0.3 0.2 :end :end
Box: corners -2 -1 0 2 1 2.5 texture: color 0.6 0.8 1 filter 0.85 0.9 0.95 ior 1.33 :end :end
Sphere: centre -0.7 -0.3 1.2 radius 0.5 invert texture: color 1 1 1 filter 1 1 1 ior 1.33 ambient 0 diffuse 0 :end :end
Sphere: centre 0.8 -0.2 1.6 radius 0.35 invert texture: color 1 1 1 filter 1 1 1 ior 1.33 ambient 0 diffuse 0 :end :end
Light: location 3 -6 8 :end
Camera: location 0 -6 3 viewpoint 0 0 1 :end
