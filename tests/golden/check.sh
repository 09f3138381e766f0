# One golden-image test: renders SCENE with FLAGS and compares the picture
# with tests/golden/NAME.ppm (docs/testing.md):
#
#   check.sh NAME SCENE [FLAGS...] [| TOLERANCE...]
#
# Without a TOLERANCE the render must be the reference's bytes exactly.
# With one (rl-imgdiff options, written and justified in list.txt), the
# pixels are compared under it, every measure it does not name being exact.
# On a mismatch the render and a difference image are kept in
# $RAYLAB_BUILD_DIR/tests/golden-out/.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
name=$1
scene=$2
shift 2
# The flags end at a lone "|": the words after it are the tolerance. The
# loop turns the positional parameters round once, keeping only the flags.
exact="--max-level 0 --max-fraction 0 --max-cluster 0"
tolerance=
in_tolerance=0
words=$#
while [ "$words" -gt 0 ]; do
  word=$1
  shift
  words=$((words - 1))
  if [ "$in_tolerance" = 1 ]; then
    tolerance="$tolerance $word"
  elif [ "$word" = "|" ]; then
    in_tolerance=1
  else
    set -- "$@" "$word"
  fi
done
if [ "$in_tolerance" = 1 ] && [ -z "$tolerance" ]; then
  echo "FAIL: tests/golden/list.txt: $name has a '|' but no tolerance after it"
  exit 1
fi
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
if [ -z "$tolerance" ] && cmp -s "$reference" "$work/$name.ppm"; then
  echo "$name: the same bytes as the reference"
  exit 0
fi
# Not the same bytes (or a tolerance): compare the pixels, which also
# prints the measures and makes the difference picture.
# shellcheck disable=SC2086 # the options are words
if "$RAYLAB_TOOLS_DIR/rl-imgdiff" "$reference" "$work/$name.ppm" --diff "$work/$name-diff.ppm" \
  $exact $tolerance; then
  if [ -n "$tolerance" ]; then
    echo "$name: within its tolerance ($tolerance )"
    exit 0
  fi
  echo "FAIL: $name: the same pixels as the reference, but not the same bytes"
else
  echo "FAIL: $name differs from its reference${tolerance:+ beyond its tolerance ($tolerance )}"
fi
mkdir -p "$out"
cp "$work/$name.ppm" "$out/$name-got.ppm"
[ -f "$work/$name-diff.ppm" ] && cp "$work/$name-diff.ppm" "$out/$name-diff.ppm"
echo "see $out/$name-got.ppm and $out/$name-diff.ppm; if the change is meant, run tools/update-golden $RAYLAB_BUILD_DIR $name"
exit 1
