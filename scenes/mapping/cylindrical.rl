# Cylindrical image mapping (4.4.11.4.3): one turn around z from z = 0 to
# 1, repeating (left) or not (right: the colormap shows above z = 1).
Globals: picwidth 160 picheight 120 :end
Cylinder: start -1.3 0 0 end -1.3 0 2 radius 0.8 texture: image: ppm ../doc/textures/myface.ppm matype cylindrical :end
    transform: move -1.3 0 0 :end :end :end
Cylinder: start 1.3 0 0 end 1.3 0 2 radius 0.8 texture: color 0.2 0.8 0.3 image: ppm ../doc/textures/myface.ppm matype cylindrical notile :end
    transform: move 1.3 0 0 :end :end :end
Light: location 3 -8 5 :end
Camera: location 0 -6 2 viewpoint 0 0 1 :end
