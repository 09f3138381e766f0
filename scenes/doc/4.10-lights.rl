# 4.10 Lights and 4.10.3 soft light-sources
Sphere: :end
Plane: offset -1 :end
Light:
    location 10 -10 10
    color 1 1 1
:end
Light:
    location -5 -5 8
    color 0.5 0.5 0.4
    size 1
    softness 2
    jitter 0.1
:end
