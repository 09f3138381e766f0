# docs/images.md, "Formats read":
# The same picture loaded from PPM, TGA, 24-bit IFF and
# colour-mapped IFF maps identically, upright and unmirrored. A plane seen
# head-on carries the 64 x 32 picture planar-mapped so that each pixel of a
# 64 x 32 render is one texel: the render must be the picture, byte for byte.
. "$(dirname "$0")/lib.sh"
cd "$work"
textures="$scenes/doc/textures"
for pair in ppm:myface.ppm tga:myface.tga iff:myface.iff iff:myface-cmap.iff; do
  kind=${pair%%:*}
  file=${pair#*:}
  cat >map.rl <<SCENE
Plane: normal 0 -1 0 offset 0
  texture: ambient 1 diffuse 0 phong 0
    image: $kind $textures/$file :end
    transform: scale 2 1 1 rotate 90 0 0 :end
  :end
:end
Light: :end
Camera: location 1 -2.5 0.5 viewpoint 1 0 0.5 aspect 4 2 5 :end
SCENE
  expect_status 0 "$RAYLAB" -imap.rl -ogot.ppm -w64 -h32 --quiet
  ppm_pixels got.ppm >got.raw
  ppm_pixels "$textures/myface.ppm" >want.raw
  cmp -s got.raw want.raw || fail "$file: the mapped picture is not the picture (flipped, mirrored or shifted?)"
done
# the top rows are the red bar, the left columns white: upright, unmirrored
[ "$(bytes got.ppm $(($(wc -c <got.ppm) - 64 * 32 * 3 + 10 * 3)) 3)" = "220 30 30" ] ||
  fail "the top row is not red: $(bytes got.ppm $(($(wc -c <got.ppm) - 64 * 32 * 3 + 10 * 3)) 3)"
finish
