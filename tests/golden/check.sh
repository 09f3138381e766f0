# One golden-image test: renders SCENE with FLAGS and compares the picture
# with tests/golden/NAME.ppm under rl-imgdiff's stated tolerance (every
# channel within 1 level, except at most 0.1 % of the pixels; docs/testing.md).
# On a mismatch the render and a difference image are kept in
# $RAYLAB_BUILD_DIR/tests/golden-out/.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
name=$1
scene=$2
shift 2
reference="$RAYLAB_SOURCE_DIR/tests/golden/$name.ppm"
out="$RAYLAB_BUILD_DIR/tests/golden-out"
if [ ! -f "$reference" ]; then
  echo "FAIL: no reference $reference (make it with: tools/update-golden $RAYLAB_BUILD_DIR $name)"
  exit 1
fi
cd "$RAYLAB_SOURCE_DIR/scenes"
"$RAYLAB" -i"$scene" -o"$work/$name.ppm" -fppm --quiet "$@" >"$work/log" 2>&1
status=$?
if [ "$status" != 0 ]; then
  cat "$work/log"
  echo "FAIL: raylab exited with $status"
  exit 1
fi
if "$RAYLAB_TOOLS_DIR/rl-imgdiff" "$reference" "$work/$name.ppm" --diff "$work/$name-diff.ppm"; then
  exit 0
fi
mkdir -p "$out"
cp "$work/$name.ppm" "$out/$name-got.ppm"
cp "$work/$name-diff.ppm" "$out/$name-diff.ppm"
echo "FAIL: $name differs from its reference; see $out/$name-got.ppm and $out/$name-diff.ppm"
exit 1
