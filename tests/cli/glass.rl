# A glass plane before a mirror, 4 x 3 pixels, every ray counted by hand in
# tests/cli/test_stats.sh (cli.stats) and used by cli.command_line for -r,
# -q and -t.
Globals: picwidth 4 picheight 3 recdepth 3 :end
Plane: normal 0 -1 0 offset -5 texture: color 1 1 1 reflect 0.5 0.5 0.5 filter 0.5 0.5 0.5 ior 1 :end :end
Plane: normal 0 -1 0 offset -8 texture: color 1 1 1 reflect 0.5 0.5 0.5 :end :end
Light: location 0 -2 0 :end
Camera: location 0 -10 0 viewpoint 0 0 0 :end
