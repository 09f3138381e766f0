# Real models: two of OpenSCAD's example models exported to STL (ASCII, as
# `openscad -o` writes it), converted by assimp to OBJ, ASCII PLY, binary
# PLY and binary STL; every one renders like the STL (silhouettes and
# shading, within a level at a few edge pixels: the text formats round
# to other doubles than the float32 ones); `smooth` with the file's
# normals (assimp writes each facet's) looks flat. Skips without the tools.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
examples=/usr/share/openscad/examples
if ! command -v openscad >/dev/null 2>&1 || [ ! -d "$examples" ]; then
  echo "skipped: openscad and its examples are not installed (apt-get install openscad)"
  exit 77
fi
if ! command -v assimp >/dev/null 2>&1; then
  echo "skipped: assimp is not installed (apt-get install assimp-utils)"
  exit 77
fi
cd "$work"

# render NAME KEYWORD FILE EXTRA TEXTURE: a 96 x 72 picture of the mesh
render() {
  printf 'Globals: picwidth 96 picheight 72 :end\nTrianglelist: %s %s %s texture: %s :end :end\n%s\n' \
    "$2" "$3" "$4" "$5" "Light: location 30 -60 80 :end Camera: location 25 -50 35 viewpoint 0 0 0 :end" >"$1.rl"
  "$RAYLAB" -i"$1.rl" -o"$1.ppm" -fppm --quiet 2>"$1.err" || fail "$1: $(head -c 300 "$1.err")"
}

same() { # A B MAX_LEVEL MAX_FRACTION
  "$RAYLAB_TOOLS_DIR/rl-imgdiff" "$1" "$2" --max-level "$3" --max-fraction "$4" >diff.out 2>&1 ||
    fail "$1 and $2 differ: $(cat diff.out)"
}

shaded="color 0.9 0.6 0.3 phong 0.4"
white="color 1 1 1 ambient 1 diffuse 0 phong 0"
for model in Old/example002 Basics/CSG; do
  name=$(basename "$model")
  openscad -q -o "$name.stl" "$examples/$model.scad" >openscad.out 2>&1 ||
    { fail "openscad could not export $model: $(tail -3 openscad.out)"; continue; }
  head -c 5 "$name.stl" | grep -q solid || fail "$name.stl is not ASCII STL"
  for conversion in obj:$name.obj ply:$name.ply plyb:$name-b.ply stlb:$name-b.stl; do
    assimp export "$name.stl" "${conversion#*:}" "-f${conversion%%:*}" >assimp.out 2>&1 ||
      fail "assimp could not write ${conversion#*:}: $(tail -3 assimp.out)"
  done
  head -c 5 "$name-b.stl" | grep -q solid && fail "$name-b.stl is not binary STL"
  grep -aq "format binary_little_endian" "$name-b.ply" || fail "$name-b.ply is not binary PLY"
  render "$name-stl" stl "$name.stl" "" "$shaded"
  render "$name-stl-mask" stl "$name.stl" "" "$white"
  for file in "$name.obj" "$name.ply" "$name-b.ply" "$name-b.stl"; do
    keyword=${file##*.}
    render "$file" "$keyword" "$file" "" "$shaded"
    render "$file-mask" "$keyword" "$file" "" "$white"
    same "$name-stl-mask.ppm" "$file-mask.ppm" 0 0.003
    same "$name-stl.ppm" "$file.ppm" 1 0.003
  done
  render "$name-obj-smooth" obj "$name.obj" smooth "$shaded"
  render "$name-ply-smooth" ply "$name-b.ply" smooth "$shaded"
  same "$name-obj-smooth.ppm" "$name.obj.ppm" 1 0.003
  same "$name-obj-smooth.ppm" "$name-ply-smooth.ppm" 1 0.003
  # not all black: the model is in the picture
  [ "$(od -An -tu1 -v "$name-stl-mask.ppm" | tr -s ' ' '\n' | grep -c '^255$')" -gt 1500 ] ||
    fail "$name: the model covers too little of the picture"
done
finish
