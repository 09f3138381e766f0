# Planar image mapping (4.4.11.4.1): the image's lower-left corner at the
# texture's (0,0), upper-right at (1,1); tiled (left), not tiled (middle,
# the colormap shows outside), interpolated (right).
Globals: picwidth 160 picheight 120 :end
Plane: normal 0 -1 0 offset -1 texture: color 0.4 0.4 0.4 ambient 1 diffuse 0 phong 0
    image: ppm ../doc/textures/myface.ppm :end
    transform: scale 2 1 1 rotate 90 0 0 move -4.4 0 -0.5 :end :end :end
Box: corners -1 -0.5 0 1 0.5 1 texture: color 0.9 0.2 0.2 ambient 1 diffuse 0 phong 0
    image: iff ../doc/textures/myface.iff notile :end
    transform: scale 2 1 1 rotate 90 0 0 move -1 0 0 :end :end :end
Box: corners 1.4 -0.5 0 3.4 0.5 1 texture: ambient 1 diffuse 0 phong 0
    image: tga ../doc/textures/myface.tga interpolate :end
    transform: scale 2 1 1 rotate 90 0 0 move 1.4 0 0 :end :end :end
Light: location 0 -10 5 :end
Camera: location 0.2 -8 0.6 viewpoint 0.2 0 0.5 :end
