# showcase.rl: the picture at the top of README.md (tools/gallery renders it).
# Seven kinds of shape (plane, sphere, box, cylinder, disc, cone, Csg), five patterns
# (checker, marble, wood, spots, rings), a golden mirror, a glass sphere, a
# floor that reflects a little, fog at the horizon and a soft light-source
# (softness 4: 25 shadow rays a point).
#   raylab -iscenes/showcase.rl -oshowcase.png -ar3
Globals:
    picwidth 640
    picheight 360
    backgroundcolor 0.55 0.65 0.85
    fogdistance 90            # the far floor fades into the sky
    fogcolor 0.55 0.65 0.85
:end

# The floor: a checker that reflects a little.
Plane:
    texture:
        pattern checker
        colormap 2
            0 0.95 0.93 0.88
            1 0.5 0.55 0.66
        reflect 0.2 0.2 0.2
        phong 0.2
        transform: scale 1.5 1.5 1.5 :end
    :end
:end

# A golden mirror sphere in the middle.
Sphere:
    centre 0 1.5 1.3
    radius 1.3
    texture:
        color 0.1 0.08 0.02
        reflect 0.9 0.75 0.4
        phong 0.9
        phongsize 80
    :end
:end

# A marble sphere, turned and turbulent.
Sphere:
    centre -2.9 0.6 1
    radius 1
    texture:
        pattern marble
        colormap 4
            0.0  1 1 1
            0.6  0.9 0.85 0.8
            0.85 0.5 0.4 0.45
            1.0  0.1 0.05 0.1
        turbulence 0.35
        phong 0.8
        phongsize 40
        transform: scale 0.5 0.5 0.5 rotate 0 30 20 :end
    :end
:end

# A glass sphere in front.
Sphere:
    centre 1.1 -1.6 0.7
    radius 0.7
    texture:
        color 1 1 1
        filter 0.9 0.9 0.9
        ior 1.5
        phong 0.9
        phongsize 80
    :end
:end

# A wooden column on a disc.
Cylinder:
    start 3.4 2.6 0
    end 3.4 2.6 2.6
    radius 0.55
    texture:
        pattern wood
        colormap 3
            0.0 0.85 0.6 0.3
            0.8 0.7 0.45 0.2
            1.0 0.35 0.2 0.05
        turbulence 0.05
        phong 0.4
        transform: scale 0.15 0.15 0.15 rotate 80 0 10 :end
    :end
:end
Disc:
    centre 3.4 2.6 0.01
    radius 1
    texture: color 0.2 0.2 0.25 phong 0.6 :end
:end

# A box with a spherical bite taken out of it (Csg minus), with spots.
Csg:
    Box:
        corners -0.8 -0.8 0 0.8 0.8 1.6
        texture:
            pattern spots
            colormap 2
                0 0.95 0.75 0.2
                1 0.8 0.25 0.1
            transform: scale 0.4 0.4 0.4 :end
        :end
    :end
    minus
    Sphere:
        centre 0.8 -0.8 1.6
        radius 0.9
        texture: color 0.95 0.9 0.7 :end
    :end
    transform: rotate 0 0 25 move -1.1 -1.3 0 :end
:end

# A cone with rings.
Cone:
    start 0 0 0
    end 0 0 1.8
    radius start 0.6 end 0
    texture:
        pattern rings
        colormap 3
            0.0 0.2 0.5 0.9
            0.5 0.95 0.95 1
            1.0 0.2 0.5 0.9
        phong 0.5
        transform: scale 0.15 0.15 0.15 :end
    :end
    transform: move 2.6 -0.2 0 :end
:end

Light:
    location 7 4 8
    size 3
    softness 4
    jitter 0.3
:end
Light:
    location -4 -9 5
    color 0.25 0.25 0.3
:end

Camera:
    location 0.6 -8.5 3.2
    viewpoint 0.2 0.4 0.8
    aspect 6.4 3.6 5
:end
