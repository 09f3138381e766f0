# Benchmark: a grid of 7 x 7 reflective spheres over a checkered mirror floor,
# with a glass sphere in front (reflection and refraction at depth).
Globals: picwidth 320 picheight 240 :end
Plane: offset -1 texture: pattern checker colormap 2 0 0.9 0.9 0.9 1 0.2 0.2 0.3 reflect 0.3 0.3 0.3 :end :end
Sphere: centre -6.6 -0.6 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -6.6 1.6 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -6.6 3.8 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -6.6 6.0 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -6.6 8.2 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -6.6 10.4 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -6.6 12.6 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 -0.6 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 1.6 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 3.8 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 6.0 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 8.2 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 10.4 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -4.4 12.6 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 -0.6 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 1.6 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 3.8 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 6.0 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 8.2 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 10.4 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre -2.2 12.6 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 -0.6 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 1.6 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 3.8 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 6.0 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 8.2 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 10.4 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0.0 12.6 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 -0.6 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 1.6 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 3.8 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 6.0 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 8.2 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 10.4 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 2.2 12.6 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 -0.6 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 1.6 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 3.8 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 6.0 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 8.2 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 10.4 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 4.4 12.6 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 -0.6 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 1.6 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 3.8 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 6.0 0 radius 1 texture: color 0.3 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 8.2 0 radius 1 texture: color 0.3 0.4 1 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 10.4 0 radius 1 texture: color 1 1 0.3 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 6.6 12.6 0 radius 1 texture: color 1 0.3 0.2 reflect 0.6 0.6 0.6 phong 0.8 phongsize 40 :end :end
Sphere: centre 0 -3 1 radius 1.5 texture: color 1 1 1 filter 0.9 0.9 0.9 reflect 0.1 0.1 0.1 ior 1.5 phong 0.9 phongsize 80 :end :end
Light: location 10 -20 20 :end
Light: location -15 -10 12 color 0.5 0.5 0.6 :end
Camera: location 0 -14 6 viewpoint 0 4 0 :end
