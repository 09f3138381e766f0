# docs/output.md, "Strips":
# --rows=A:B renders a strip; four strips rendered by four parallel
# processes and joined with rl-join are byte-identical to one render.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
flags="-w96 -h64 -ar3 -aj0.5 --quiet"
for f in iff tga ppm; do
  expect_status 0 "$RAYLAB" -i"$scene" -owhole.$f $flags
  "$RAYLAB" -i"$scene" -os1.$f $flags --rows=0:16 &
  p1=$!
  "$RAYLAB" -i"$scene" -os2.$f $flags --rows=16:37 &
  p2=$!
  "$RAYLAB" -i"$scene" -os3.$f $flags --rows=37:38 &
  p3=$!
  "$RAYLAB" -i"$scene" -os4.$f $flags --rows=38:64 &
  p4=$!
  for p in $p1 $p2 $p3 $p4; do wait $p || fail "$f: a strip render failed"; done
  to_ppm s2.$f s2.ppm && [ "$(sed -n 2p s2.ppm)" = "96 21" ] || fail "$f: strip 16:37 is not 96 x 21"
  expect_status 0 "$RAYLAB_TOOLS_DIR/rl-join" joined.$f s1.$f s2.$f s3.$f s4.$f
  cmp -s joined.$f whole.$f || fail "$f: the joined strips differ from the whole render"
done
# rl-join refuses strips of different widths
expect_status 0 "$RAYLAB" -i"$scene" -onarrow.ppm -w50 -h8 --quiet
expect_status 2 "$RAYLAB_TOOLS_DIR/rl-join" bad.ppm s1.ppm narrow.ppm
expect_stderr "strips must all have the same width"
[ ! -e bad.ppm ] || fail "rl-join wrote bad.ppm from mismatched strips"
finish
