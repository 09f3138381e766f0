# Never the input (docs/output.md): an output, or --stats=FILE, that is the
# scene file, an image map or a mesh file the scene reads (the same file, however it is
# spelt: ./, an absolute path, a hard link, a symbolic link; a map found
# beside the scene) is refused before rendering, exit 2, nothing touched.
. "$(dirname "$0")/lib.sh"
cd "$work"
mkdir sub
cp "$scenes/doc/textures/myface.ppm" sub/map.ppm
cat >sub/scene.rl <<'SCENE'
Plane: normal 0 -1 0 offset 0
  texture: ambient 1 diffuse 0 image: ppm map.ppm :end :end
:end
Light: :end
SCENE
cp sub/scene.rl scene.orig
cp sub/map.ppm map.orig
ln sub/scene.rl hard.rl
ln -s sub/scene.rl soft.rl
ln sub/map.ppm hardmap.ppm

unchanged() {
  cmp -s sub/scene.rl scene.orig || fail "$1: the scene changed"
  cmp -s sub/map.ppm map.orig || fail "$1: the image map changed"
  [ "$(ls -A sub | tr '\n' ' ')" = "map.ppm scene.rl " ] || fail "$1: the scene's folder holds $(ls -A sub)"
}

# (The ISO C platform layer can compare only the spellings.)
spellings='./sub/scene.rl sub/../sub/scene.rl hard.rl soft.rl'
maps=hardmap.ppm
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  echo "SKIP (ISO C platform layer): other spellings of the same file"
  spellings= maps=
fi
for out in sub/scene.rl $spellings "$work/sub/scene.rl"; do
  [ "$out" = "$work/sub/scene.rl" ] && [ -z "$spellings" ] && continue
  expect_status 2 "$RAYLAB" -isub/scene.rl -o"$out" -w8 -h6 -ftga --progress
  expect_stderr "$out: error: this is the scene file sub/scene.rl: writing it would destroy the scene"
  grep -q "row " "$work/err" && fail "-o$out: the render started before the refusal"
  unchanged "-o$out"
done
# the image map, found beside the scene (the scene is read from elsewhere)
for out in sub/map.ppm $maps; do
  expect_status 2 "$RAYLAB" -isub/scene.rl -o"$out" -w8 -h6 -fppm
  expect_stderr "$out: error: this is the image file sub/map.ppm, which the scene reads: writing it would destroy it"
  unchanged "-o$out"
done
# -c and --stats are refused the same way
expect_status 2 "$RAYLAB" -isub/scene.rl -osub/map.ppm -w8 -h6 -c
expect_stderr "this is the image file sub/map.ppm"
unchanged "-c"
expect_status 2 "$RAYLAB" -isub/scene.rl -oout.tga --stats=sub/scene.rl -w8 -h6
expect_stderr "sub/scene.rl: error: this is the scene file sub/scene.rl"
unchanged "--stats"
[ ! -e out.tga ] || fail "--stats naming the scene: the picture was rendered anyway"
expect_status 2 "$RAYLAB" -isub/scene.rl -oout.tga --stats=out.tga -w8 -h6
expect_stderr "out.tga: error: --stats and -o name the same file"
# a mesh file a Trianglelist loads (found beside the scene), as -o and as --stats
printf 'solid t\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop endfacet\nendsolid t\n' >sub/part.stl
cp sub/part.stl part.orig
printf 'Trianglelist: stl part.stl :end Light: :end\n' >mesh.rl
mv mesh.rl sub/mesh.rl
for out in "-osub/part.stl" "--stats=sub/part.stl -omesh.tga"; do
  expect_status 2 "$RAYLAB" -isub/mesh.rl $out -w8 -h6 -ftga
  expect_stderr "sub/part.stl: error: this is the mesh file sub/part.stl, which the scene reads: writing it would destroy it"
  cmp -s sub/part.stl part.orig || fail "$out: the mesh file changed"
done
[ ! -e mesh.tga ] || fail "--stats naming the mesh: the picture was rendered anyway"
rm sub/part.stl sub/mesh.rl
# a different file of the same name elsewhere is fine
cp sub/scene.rl other.rl
expect_status 0 "$RAYLAB" -isub/scene.rl -oscene.rl -w8 -h6 -ftga
[ "$(head -c 3 scene.rl | od -An -tu1 | tr -s ' ')" = " 0 0 2" ] || fail "scene.rl elsewhere was not written as TGA"
unchanged "a file of the same name elsewhere"
finish
