# 4.13 Comments
Sphere:           # This is a sphere
  centre 0 0 0    ; and it is placed in (0,0,0)
  radius          ***** ok, here comes the radius:
  2
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
