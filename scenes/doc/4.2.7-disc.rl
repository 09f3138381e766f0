# 4.2.7 Disc
Disc:
    centre 2 -3 2
    normal 1 -2 1
    radius 1.5
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
