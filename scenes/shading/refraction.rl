# Refraction (4.4.9, 4.4.10): a glass sphere, a glass slab and a coloured
# filter over a checker floor and a striped wall.
Globals: picwidth 160 picheight 120 :end
Plane: texture: pattern checker colormap 2 0 1 1 1 1 0.1 0.1 0.1 :end :end
Plane: normal 0 -1 0 offset -4 texture: pattern gradient colormap 2 0 1 0.2 0.2 1 0.2 0.2 1 transform: rotate 0 90 0 :end :end :end
Sphere: centre -1.4 0 1 radius 1 texture: color 1 1 1 filter 0.95 0.95 0.95 ior 1.5 phong 0.9 phongsize 80 :end :end
Box: corners 0.4 -1 0 2.6 -0.6 2 texture: color 1 1 1 filter 0.9 0.9 0.9 ior 1.5 :end :end
Sphere: centre 1.5 1.5 0.5 radius 0.5 texture: color 0.2 0.6 1 filter 0.3 0.6 0.9 :end :end
Light: location 3 -6 8 :end
Camera: location 0 -7 3 viewpoint 0 0 0.8 :end
