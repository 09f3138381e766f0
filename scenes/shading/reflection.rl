# Reflection (4.4.4): coloured mirrors reflecting each other and a floor.
Globals: picwidth 160 picheight 120 backgroundcolor 0.2 0.3 0.5 :end
Plane: texture: pattern checker colormap 2 0 1 1 1 1 0.2 0.2 0.2 reflect 0.2 0.2 0.2 :end :end
Sphere: centre -1.2 0 1 radius 1 texture: color 0.1 0.1 0.1 reflect 0.9 0.9 0.9 phong 0.9 phongsize 60 :end :end
Sphere: centre 1.2 0.4 0.8 radius 0.8 texture: color 0.8 0.2 0.1 reflect 0.5 0.3 0.1 :end :end
Box: corners -3 2 0 3 2.2 2.5 texture: color 0.1 0.1 0.1 reflect 0.6 0.8 0.6 :end :end
Light: location 4 -6 8 :end
Camera: location 0 -7 3 viewpoint 0 0.5 0.8 :end
