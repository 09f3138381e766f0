# Done-when of the foundation: `raylab -iscenes/demo1.rl -odemo1.tga -ftga`
# writes the 320x240 picture of 3.1, a lit red-orange sphere on black, and
# the same build gives the same bytes every run.
. "$(dirname "$0")/lib.sh"
cd "$work"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -odemo1.tga -ftga
[ -f demo1.tga ] || fail "no demo1.tga"
# TGA header: type 2, 24 bits, 320 x 240 (little-endian), top-left origin.
[ "$(bytes demo1.tga 2 1)" = 2 ] || fail "TGA type $(bytes demo1.tga 2 1), expected 2"
[ "$(bytes demo1.tga 12 4)" = "64 1 240 0" ] || fail "TGA size bytes $(bytes demo1.tga 12 4), expected 320 x 240"
[ "$(bytes demo1.tga 16 1)" = 24 ] || fail "TGA depth $(bytes demo1.tga 16 1)"
[ "$(wc -c <demo1.tga)" -eq $((18 + 320 * 240 * 3)) ] || fail "TGA size $(wc -c <demo1.tga)"
# Pixel (0, 0) is background black; the centre (160, 120) is lit
# red-orange: TGA stores blue, green, red.
[ "$(bytes demo1.tga 18 3)" = "0 0 0" ] || fail "corner pixel $(bytes demo1.tga 18 3), expected black"
centre=$(bytes demo1.tga $((18 + (120 * 320 + 160) * 3)) 3)
set -- $centre
[ "$3" -gt 200 ] && [ "$2" -gt 40 ] && [ "$2" -lt 140 ] && [ "$1" -lt 60 ] ||
  fail "centre pixel (b g r) = $centre, expected a lit red-orange"
# Deterministic: a second render is byte-identical.
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -oagain.tga -ftga
cmp -s demo1.tga again.tga || fail "two renders of demo1 differ"
finish
