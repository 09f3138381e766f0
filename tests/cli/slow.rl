# A deliberately slow scene for the interrupt tests: every pixel of every
# row sees the lit floor under a very soft light.
Plane: offset -1 :end
Sphere: :end
Light: location 3 -8 4 size 2 softness 60 jitter 0.5 :end
Camera: location 0 -3 6 viewpoint 0 0 -1 :end
