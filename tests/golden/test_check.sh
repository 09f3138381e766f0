# The golden-image harness itself, on a scratch copy of its tree: check.sh
# passes the same bytes and fails one level of one channel; a tolerance in
# the list lets that level through but never an extra object (a cluster);
# tools/update-golden leaves a line's tolerance out of raylab's flags.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
tree="$work/tree"
mkdir -p "$tree/tests/cli" "$tree/tests/golden" "$tree/scenes" "$tree/tools" "$work/build/src"
cp "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh" "$tree/tests/cli/"
cp "$RAYLAB_SOURCE_DIR/tests/golden/check.sh" "$tree/tests/golden/"
cp "$RAYLAB_SOURCE_DIR/tools/update-golden" "$tree/tools/"
ln -s "$RAYLAB" "$work/build/src/raylab"
cat >"$tree/scenes/ball.rl" <<'EOF'
Globals: picwidth 40 picheight 30 :end
Plane: texture: color 0.8 0.8 0.8 :end :end
Sphere: centre 0 0 1 radius 1 texture: color 1 0.3 0.2 phong 0.5 :end :end
Light: location 3 -6 8 :end
Camera: location 0 -8 3 viewpoint 0 0 1 :end
EOF
# the same scene with a small white ball (and its shadow) added
sed 's/^Light/Sphere: centre 1.6 -1 2.2 radius 0.3 texture: color 1 1 1 ambient 1 :end :end\nLight/' \
  "$tree/scenes/ball.rl" >"$tree/scenes/two-balls.rl"

# golden NAME SCENE [ARGS...]: check.sh as CTest runs it, on the scratch tree.
golden() {
  RAYLAB_SOURCE_DIR="$tree" RAYLAB_BUILD_DIR="$work/build" sh "$tree/tests/golden/check.sh" "$@" >"$work/out" 2>&1
}
expect_golden() { # WANT NAME SCENE [ARGS...]
  want=$1
  shift
  golden "$@"
  got=$?
  [ "$got" = "$want" ] || { fail "check.sh $* exited $got, expected $want"; sed 's/^/  /' "$work/out" | head -5; }
}
(cd "$tree/scenes" && "$RAYLAB" -iball.rl -o"$tree/tests/golden/ball.ppm" -fppm --quiet) || fail "cannot render ball.rl"
(cd "$tree/scenes" && "$RAYLAB" -iball.rl -o"$tree/tests/golden/small.ppm" -fppm -w20 -h15 --quiet) ||
  fail "cannot render ball.rl at 20 x 15"

expect_golden 0 ball ball.rl
grep -qx "ball: the same bytes as the reference" "$work/out" || fail "exact pass: $(cat "$work/out")"
expect_golden 0 small ball.rl -w20 -h15
expect_golden 1 small ball.rl -w20 -h16
expect_golden 1 missing ball.rl
grep -q "no reference" "$work/out" || fail "a missing reference: $(cat "$work/out")"

# One level of one channel (pixel (7, 3), red) is a failure without a tolerance.
cp "$tree/tests/golden/ball.ppm" "$work/ball.orig"
offset=$(($(head -c 20 "$work/ball.orig" | head -n 3 | wc -c) + (3 * 40 + 7) * 3))
old=$(bytes "$work/ball.orig" "$offset" 1)
new=$((old > 127 ? old - 1 : old + 1))
printf "\\$(printf '%03o' "$new")" | dd of="$tree/tests/golden/ball.ppm" bs=1 seek="$offset" conv=notrunc 2>/dev/null
[ "$(bytes "$tree/tests/golden/ball.ppm" "$offset" 1)" = "$new" ] || fail "could not change one sample"
expect_golden 1 ball ball.rl
grep -q "largest difference 1, 1 pixels" "$work/out" || fail "the one-level failure does not say so: $(cat "$work/out")"
[ -f "$work/build/tests/golden-out/ball-got.ppm" ] && [ -f "$work/build/tests/golden-out/ball-diff.ppm" ] ||
  fail "a failure keeps no render and difference picture"
expect_golden 0 ball ball.rl "|" --max-level 1
grep -q "within its tolerance" "$work/out" || fail "a tolerated pass: $(cat "$work/out")"
expect_golden 1 ball ball.rl "|"
grep -q "no tolerance after it" "$work/out" || fail "an empty tolerance: $(cat "$work/out")"

# An extra small object: 23 pixels, the largest cluster 17. A loose level and
# fraction let it through; the cluster bound does not.
(cd "$tree/scenes" && "$RAYLAB" -itwo-balls.rl -o"$tree/tests/golden/ball.ppm" -fppm --quiet) ||
  fail "cannot render two-balls.rl"
expect_golden 1 ball ball.rl
expect_golden 1 ball ball.rl "|" --max-level 1 --max-fraction 0.05 --max-cluster 4
grep -q "largest cluster 17" "$work/out" || fail "the extra object's cluster: $(cat "$work/out")"
expect_golden 0 ball ball.rl "|" --max-level 1 --max-fraction 0.05 --max-cluster 17

# update-golden: a tolerance is not a flag; only the names given are remade.
cat >"$tree/tests/golden/list.txt" <<'EOF'
# name scene flags | tolerance
ball   ball.rl            | --max-level 1
small  ball.rl -w20 -h15  | --max-level 1 --max-fraction 0.01 --max-cluster 2
EOF
cp "$tree/tests/golden/small.ppm" "$work/small.orig"
printf 'not a picture\n' >"$tree/tests/golden/small.ppm"
(sh "$tree/tools/update-golden" "$work/build" small >"$work/out" 2>&1) || fail "update-golden small: $(cat "$work/out")"
cmp -s "$tree/tests/golden/small.ppm" "$work/small.orig" || fail "update-golden did not remake small.ppm with -w20 -h15"
cmp -s "$tree/tests/golden/ball.ppm" "$work/ball.orig" && fail "update-golden small remade ball.ppm too"
(sh "$tree/tools/update-golden" "$work/build" >"$work/out" 2>&1) || fail "update-golden: $(cat "$work/out")"
cmp -s "$tree/tests/golden/ball.ppm" "$work/ball.orig" || fail "update-golden did not remake ball.ppm"
expect_golden 0 ball ball.rl "|" --max-level 1
finish
