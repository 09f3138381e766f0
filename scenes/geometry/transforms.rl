# Transforms (4.6, 4.7): the order of 4.6's example, a texture declared
# before (moves with the object) and after (stays) a transform, Deftransform.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Box: corners -0.5 -0.5 -0.5 0.5 0.5 0.5 texture: color 1 0.5 0.2 :end
    transform: rotate 30 0 0 scale 1.5 0.6 1 move -2.5 0 1 :end :end
Box: corners -0.5 -0.5 -0.5 0.5 0.5 0.5 texture: color 0.3 0.6 1 :end
    transform: move 0 0 1 rotate 30 0 0 scale 1.5 0.6 1 :end :end
Sphere: radius 0.7 texture: pattern checker colormap 2 0 1 1 1 1 0.8 0.1 0.1 transform: scale 0.3 0.3 0.3 :end :end
    transform: move 2.4 0 0.7 :end :end
Sphere: radius 0.7 transform: move 2.4 -1.6 0.7 :end
    texture: pattern checker colormap 2 0 1 1 1 1 0.1 0.1 0.8 transform: scale 0.3 0.3 0.3 :end :end :end
Deftransform: rotate 0 0 45 move 0 -2.5 0 :end
Box: corners -0.3 -0.3 0 0.3 0.3 0.6 texture: color 0.3 1 0.4 :end :end
Deftransform: none :end
Camera: location 0 -9 5 viewpoint 0 -0.5 0.7 :end
