# Triangles and a trianglelist (4.2.5, 4.2.6): an octahedron of eight
# triangles sharing edges, and single triangles.
Globals: picwidth 160 picheight 120 backgroundcolor 0.15 0.15 0.25 :end
Light: location 6 -10 12 :end
Light: location -8 -6 6 color 0.4 0.4 0.45 :end
Plane: offset -0.01 texture: pattern checker colormap 2 0 0.85 0.85 0.85 1 0.45 0.45 0.5 :end :end
Trianglelist:
    corners 1 0 1  0 1 1  0 0 2
    corners 0 1 1  -1 0 1  0 0 2
    corners -1 0 1  0 -1 1  0 0 2
    corners 0 -1 1  1 0 1  0 0 2
    corners 0 1 1  1 0 1  0 0 0
    corners -1 0 1  0 1 1  0 0 0
    corners 0 -1 1  -1 0 1  0 0 0
    corners 1 0 1  0 -1 1  0 0 0
    texture: color 0.3 0.6 1 phong 0.7 :end
:end
Triangle: corners -3.5 0 0  -2 0 0  -2.75 0.5 2 texture: color 1 0.5 0.2 :end :end
Triangle: corners 2 -1 0.2  3.5 0 0.2  2.5 0 2.2 texture: color 0.3 1 0.4 :end :end
Camera: location 1 -8 4 viewpoint 0 0 1 :end
