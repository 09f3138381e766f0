# 4.2.9 Cone
Cone:
    start 0 0 0
    end 3 -2 1
    radius start 1.5 end 0.5
:end

Light:
    location 3 -8 4
:end
Camera:
    location 0 -15 6
    viewpoint 0 0 1
:end
