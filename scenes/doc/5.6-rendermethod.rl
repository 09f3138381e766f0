# 5.6 The undocumented rendermethod keyword
Globals:
    rendermethod quickscan
:end
Globals:
    rendermethod quick
:end
Sphere: :end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
