# Spherical image mapping (4.4.11.4.2): one copy wrapped around a sphere
# like a world map, its centre facing -y; nearest and interpolated.
Globals: picwidth 160 picheight 120 :end
Sphere: centre -1.2 0 0 radius 1 texture: image: ppm ../doc/textures/myface.ppm maptype spherical :end
    transform: move -1.2 0 0 :end :end :end
Sphere: centre 1.2 0 0 radius 1 texture: image: ppm ../doc/textures/myface.ppm matype spherical interpolate :end
    transform: rotate 0 0 30 move 1.2 0 0 :end :end :end
Light: location 3 -8 5 :end
Camera: location 0 -6 0 viewpoint 0 0 0 :end
