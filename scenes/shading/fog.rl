# Fog (4.12.12, 4.12.13): a row of spheres fading into blue-grey fog.
Globals: picwidth 160 picheight 120 fogdistance 12 fogcolor 0.7 0.75 0.85 :end
Plane: texture: pattern checker colormap 2 0 1 1 1 1 0.3 0.3 0.3 :end :end
Sphere: centre -1 0 1 radius 1 :end
Sphere: centre 1 6 1 radius 1 :end
Sphere: centre -1 12 1 radius 1 :end
Sphere: centre 1 18 1 radius 1 :end
Sphere: centre -1 24 1 radius 1 :end
Light: location 5 -5 10 :end
Camera: location 0 -6 2 viewpoint 0 6 1 :end
