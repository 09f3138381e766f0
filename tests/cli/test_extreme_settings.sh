# docs/limits.md:
# Settings at their extremes work: 1x1 and 10000x1 pictures,
# anti-aliasing level 4 with threshold 0 and a softness-20 light, recdepth
# 100000 between two mirrors, and sizes a format cannot store are refused
# before rendering.
. "$(dirname "$0")/lib.sh"
cd "$work"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -oone.ppm -w1 -h1
[ "$(sed -n 2p one.ppm)" = "1 1" ] || fail "one.ppm is not 1 x 1"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -owide.tga -w10000 -h1
[ "$(bytes wide.tga 12 4)" = "16 39 1 0" ] || fail "wide.tga is not 10000 x 1: $(bytes wide.tga 12 4)"
cat >soft20.rl <<'SCENE'
Plane: :end
Sphere: centre 0 0 1 :end
Light: location 2 -3 6 size 1.5 softness 20 :end
SCENE
expect_status 0 "$RAYLAB" -isoft20.rl -osoft20.ppm -w6 -h4 -ar4 -at0 --stats=s.json
grep -q '"camera_rays": 1617,' s.json || fail "level 4 at threshold 0 should trace (6*8+1) x (4*8+1) = 1617 rays: $(grep camera s.json)"
cat >mirrors.rl <<'SCENE'
Plane: normal 0 0 1 offset 0 texture: reflect 1 1 1 :end :end
Plane: normal 0 0 -1 offset -1 texture: reflect 1 1 1 :end :end
Light: location 0 0 0.5 :end
Camera: location 0 0 0.5 viewpoint 0.001 0 1 :end
SCENE
expect_status 0 "$RAYLAB" -imirrors.rl -omirrors.ppm -w2 -h2 -r100000 --stats=m.json
grep -q '"reflected_rays": 399996,' m.json || fail "recdepth 100000: expected 4 x 99999 reflections: $(grep reflected m.json)"
# sizes the format cannot store: refused before anything is rendered
expect_status 1 "$RAYLAB" -i"$scenes/demo1.rl" -obig.iff -w65536 -h2
expect_stderr "too large for iff, which stores at most 65535 pixels a side"
expect_status 1 "$RAYLAB" -i"$scenes/demo1.rl" -obig.tga -w2 -h65536
expect_stderr "too large for tga"
[ ! -e big.iff ] && [ ! -e big.tga ] || fail "a picture too large for its format was written"
finish
