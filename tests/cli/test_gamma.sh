# --gamma=srgb and the Globals keyword gamma (docs/images.md): an image map
# shown at ambient 1 comes back as its own bytes in every format; a flat
# grey comes out as its sRGB byte; the default stays linear, byte for byte;
# PNG output is tagged sRGB only under srgb, and the tag survives -c,
# rl-join and rl-convert; strips and resumed renders match the whole one;
# bad values are refused with their place.
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/texel_map.sh"
cd "$work"
textures="$scenes/doc/textures"
png=yes
printf 'P6 1 1 255\n\0\0\0' >probe.ppm
"$RAYLAB_TOOLS_DIR/rl-convert" probe.ppm probe.png >/dev/null 2>&1 || png=no
# a 64 x 32 plain PGM holding every byte value 8 times, and the P6 it is
awk 'BEGIN { print "P2 64 32 255"; for (i = 0; i < 2048; i++) print i % 256 }' >grey.pgm
LC_ALL=C awk 'BEGIN { printf "P6\n64 32\n255\n"; for (i = 0; i < 2048; i++) printf "%c%c%c", i % 256, i % 256, i % 256 }' \
  >grey.ppm
kinds="ppm:$textures/myface.ppm tga:$textures/myface.tga iff:$textures/myface.iff iff:$textures/myface-cmap.iff"
[ $png = no ] || { "$RAYLAB_TOOLS_DIR/rl-convert" "$textures/myface.ppm" face.png && kinds="$kinds png:face.png"; }

ppm_pixels "$textures/myface.ppm" >want.raw
for pair in $kinds; do
  texel_map_scene "${pair%%:*}" "${pair#*:}"
  for gamma in --gamma=srgb --gamma=linear; do
    expect_status 0 "$RAYLAB" -imap.rl -ogot.ppm -w64 -h32 --quiet $gamma
    ppm_pixels got.ppm >got.raw
    cmp -s got.raw want.raw || fail "${pair#*:} $gamma: the mapped picture does not come back as its own bytes"
  done
done
# every byte value comes back
texel_map_scene ppm grey.pgm
expect_status 0 "$RAYLAB" -imap.rl -ogot.ppm -w64 -h32 --quiet --gamma=srgb
cmp -s got.ppm grey.ppm || fail "grey under sRGB: not every byte value came back"
[ "$(bytes got.ppm 13 12)" = "0 0 0 1 1 1 2 2 2 3 3 3" ] || fail "grey under sRGB: $(bytes got.ppm 13 12)"

# A flat grey of 0.5 fills the picture: 128 linear, 188 as sRGB (0.7354).
flat='Plane: normal 0 -1 0 offset 0 texture: color 0.5 0.5 0.5 ambient 1 diffuse 0 phong 0 :end :end Light: :end Camera: location 0 -5 0 :end'
printf '%s\n' "$flat" >flat.rl
expect_status 0 "$RAYLAB" -iflat.rl -oflat.ppm -w2 -h1 --quiet
[ "$(bytes flat.ppm 11 6)" = "128 128 128 128 128 128" ] || fail "linear 0.5: $(bytes flat.ppm 11 6)"
expect_status 0 "$RAYLAB" -iflat.rl -oflat.ppm -w2 -h1 --quiet --gamma=srgb
[ "$(bytes flat.ppm 11 6)" = "188 188 188 188 188 188" ] || fail "sRGB 0.5: $(bytes flat.ppm 11 6)"
printf 'Globals: gamma SRGB :end\n%s\n' "$flat" >flat-globals.rl
expect_status 0 "$RAYLAB" -iflat-globals.rl -oflat.ppm -w2 -h1 --quiet
[ "$(bytes flat.ppm 11 6)" = "188 188 188 188 188 188" ] || fail "Globals gamma srgb: $(bytes flat.ppm 11 6)"
expect_status 0 "$RAYLAB" -iflat-globals.rl -oflat.ppm -w2 -h1 --quiet --gamma=linear
[ "$(bytes flat.ppm 11 6)" = "128 128 128 128 128 128" ] || fail "--gamma=linear over Globals: $(bytes flat.ppm 11 6)"

# The default is linear, byte for byte.
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -odefault.tga -w48 -h36 -ar2 --quiet
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -olinear.tga -w48 -h36 -ar2 --quiet --gamma=linear
cmp -s default.tga linear.tga || fail "--gamma=linear changed the bytes"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -osrgb.tga -w48 -h36 -ar2 --quiet --gamma=srgb
cmp -s default.tga srgb.tga && fail "--gamma=srgb changed nothing"

# -c after ctrl-c, and four strips joined, give the whole render's bytes.
formats="tga"
[ $png = no ] || formats="tga png"
for f in $formats; do
  expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -owhole.$f -w48 -h36 -ar2 --quiet --gamma=srgb
  expect_status 130 "$RAYLAB" -i"$scenes/demo1.rl" -opart.$f -w48 -h36 -ar2 --quiet --gamma=srgb --interrupt-after=10
  expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -opart.$f -w48 -h36 -ar2 --quiet --gamma=srgb -c
  cmp -s whole.$f part.$f || fail "$f: -c under sRGB differs from the whole render"
  for rows in 0:9 9:20 20:21 21:36; do
    expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -os$rows.$f -w48 -h36 -ar2 --quiet --gamma=srgb --rows=$rows
  done
  expect_status 0 "$RAYLAB_TOOLS_DIR/rl-join" joined.$f s0:9.$f s9:20.$f s20:21.$f s21:36.$f
  cmp -s whole.$f joined.$f || fail "$f: strips under sRGB joined differ from the whole render"
done

# PNG: an sRGB chunk (PNG 1.2, 4.2.2.5) under srgb only; it survives
# rl-convert (and rl-join above, byte for byte).
if [ $png = yes ]; then
  grep -q sRGB whole.png || fail "the sRGB render's PNG has no sRGB chunk"
  [ "$(od -A n -t x1 -j 33 -N 16 whole.png | tr -d ' \n')" = "0000000467414d410000b18f0bfc6105" ] ||
    fail "the PNG's gAMA chunk is not 0.45455 right after IHDR: $(od -A n -t x1 -j 33 -N 16 whole.png)"
  expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -olinear.png -w48 -h36 --quiet
  grep -q -e sRGB -e gAMA linear.png && fail "the linear render's PNG is tagged"
  expect_status 0 "$RAYLAB_TOOLS_DIR/rl-convert" whole.png copy.png
  grep -q sRGB copy.png || fail "rl-convert dropped the sRGB chunk"
  expect_status 0 "$RAYLAB_TOOLS_DIR/rl-convert" linear.png copy.png
  grep -q sRGB copy.png && fail "rl-convert tagged a linear PNG"
  if command -v pngcheck >/dev/null 2>&1; then
    pngcheck -v whole.png | grep -q "rendering intent = perceptual" || fail "pngcheck: $(pngcheck -v whole.png)"
  fi
fi

# Refusals name the value (and, in a scene, its place).
expect_status 2 "$RAYLAB" -iflat.rl -ox.ppm --gamma=2.2
expect_stderr "raylab: error: --gamma takes srgb or linear, not '2.2'"
expect_status 2 "$RAYLAB" -iflat.rl -ox.ppm --gamma=srgb --gamma=linear
expect_stderr "raylab: error: --gamma is given more than once"
printf 'Globals:\n  gamma 2.2\n:end\n%s\n' "$flat" >bad.rl
expect_status 1 "$RAYLAB" -ibad.rl -ox.ppm
expect_stderr "bad.rl:2:9: error: unknown gamma '2.2': expected linear or srgb"
[ ! -e x.ppm ] || fail "a refused render wrote its output"
finish
