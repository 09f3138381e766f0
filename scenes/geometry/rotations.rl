# Rotations by exact multiples of 90 degrees (4.6.3): a marker of three bars
# from a pivot (long and coloured along x, white along z, dark along y)
# turned by 0, 90, 180, 270, -90 and 450 degrees about x (top row), y
# (middle) and z (bottom). Every angle puts the bars somewhere else, so a
# shortcut that gets one angle wrong (180 as the identity, 270 as 90)
# moves a bar.
Globals: picwidth 240 picheight 150 backgroundcolor 0.12 0.12 0.18 :end
Light: location 4 -10 12 :end
Light: location -8 -6 4 color 0.35 0.35 0.4 :end
Plane: offset -0.8 texture: pattern checker colormap 2 0 0.8 0.8 0.8 1 0.55 0.55 0.6 :end :end
# x 0
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 1 0.35 0.3 :end transform: rotate 0 0 0 move -4 0 2.6 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 0 move -4 0 2.6 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 0 move -4 0 2.6 :end :end
# x 90
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 1 0.35 0.3 :end transform: rotate 90 0 0 move -2.4 0 2.6 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 90 0 0 move -2.4 0 2.6 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 90 0 0 move -2.4 0 2.6 :end :end
# x 180
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 1 0.35 0.3 :end transform: rotate 180 0 0 move -0.8 0 2.6 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 180 0 0 move -0.8 0 2.6 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 180 0 0 move -0.8 0 2.6 :end :end
# x 270
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 1 0.35 0.3 :end transform: rotate 270 0 0 move 0.8 0 2.6 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 270 0 0 move 0.8 0 2.6 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 270 0 0 move 0.8 0 2.6 :end :end
# x -90
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 1 0.35 0.3 :end transform: rotate -90 0 0 move 2.4 0 2.6 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate -90 0 0 move 2.4 0 2.6 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate -90 0 0 move 2.4 0 2.6 :end :end
# x 450
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 1 0.35 0.3 :end transform: rotate 450 0 0 move 4 0 2.6 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 450 0 0 move 4 0 2.6 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 450 0 0 move 4 0 2.6 :end :end
# y 0
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.9 0.4 :end transform: rotate 0 0 0 move -4 0 1.3 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 0 move -4 0 1.3 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 0 move -4 0 1.3 :end :end
# y 90
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.9 0.4 :end transform: rotate 0 90 0 move -2.4 0 1.3 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 90 0 move -2.4 0 1.3 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 90 0 move -2.4 0 1.3 :end :end
# y 180
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.9 0.4 :end transform: rotate 0 180 0 move -0.8 0 1.3 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 180 0 move -0.8 0 1.3 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 180 0 move -0.8 0 1.3 :end :end
# y 270
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.9 0.4 :end transform: rotate 0 270 0 move 0.8 0 1.3 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 270 0 move 0.8 0 1.3 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 270 0 move 0.8 0 1.3 :end :end
# y -90
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.9 0.4 :end transform: rotate 0 -90 0 move 2.4 0 1.3 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 -90 0 move 2.4 0 1.3 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 -90 0 move 2.4 0 1.3 :end :end
# y 450
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.9 0.4 :end transform: rotate 0 450 0 move 4 0 1.3 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 450 0 move 4 0 1.3 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 450 0 move 4 0 1.3 :end :end
# z 0
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.5 1 :end transform: rotate 0 0 0 move -4 0 0 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 0 move -4 0 0 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 0 move -4 0 0 :end :end
# z 90
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.5 1 :end transform: rotate 0 0 90 move -2.4 0 0 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 90 move -2.4 0 0 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 90 move -2.4 0 0 :end :end
# z 180
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.5 1 :end transform: rotate 0 0 180 move -0.8 0 0 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 180 move -0.8 0 0 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 180 move -0.8 0 0 :end :end
# z 270
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.5 1 :end transform: rotate 0 0 270 move 0.8 0 0 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 270 move 0.8 0 0 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 270 move 0.8 0 0 :end :end
# z -90
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.5 1 :end transform: rotate 0 0 -90 move 2.4 0 0 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 -90 move 2.4 0 0 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 -90 move 2.4 0 0 :end :end
# z 450
Box: corners 0 -0.09 -0.09 0.65 0.09 0.09 texture: color 0.35 0.5 1 :end transform: rotate 0 0 450 move 4 0 0 :end :end
Box: corners -0.09 -0.09 0 0.09 0.09 0.45 texture: color 0.95 0.95 0.9 :end transform: rotate 0 0 450 move 4 0 0 :end :end
Box: corners -0.07 0 -0.07 0.07 0.4 0.07 texture: color 0.15 0.15 0.15 :end transform: rotate 0 0 450 move 4 0 0 :end :end
Camera: location 0 -11 3.5 viewpoint 0 0 1.3 :end
