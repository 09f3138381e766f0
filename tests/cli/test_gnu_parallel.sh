# docs/output.md's GNU parallel example, run as written there: 8 strips in
# 4 jobs, joined with rl-join, byte-identical to a single render. The
# picture is made smaller (1600 x 1200 becomes 64 x 48, the row ranges
# scaled with it); everything else is the documented command.
. "$(dirname "$0")/lib.sh"
if ! command -v parallel >/dev/null 2>&1; then
  echo "GNU parallel is not installed (Debian package 'parallel'): skipped"
  exit 77
fi
doc="$RAYLAB_SOURCE_DIR/docs/output.md"
render=$(grep '^    parallel -j4 raylab ' "$doc")
join=$(grep '^    rl-join picture.iff strip1.iff ' "$doc")
[ "$(printf '%s\n' "$render" | wc -l)" = 1 ] && [ -n "$render" ] || fail "docs/output.md has no single 'parallel -j4 raylab' line"
[ -n "$join" ] || fail "docs/output.md has no 'rl-join picture.iff strip1.iff ...' line"
cd "$work"
cp "$scenes/doc/4.10-lights.rl" scene.rl

# The ranges A:B become A/25:B/25; the programs are the ones under test.
small=$(printf '%s\n' "$render" | sed 's/^ *//; s/ -w1600 -h1200 / -w64 -h48 /' |
  awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^[0-9]+:[0-9]+$/) { split($i, r, ":"); $i = r[1] / 25 ":" r[2] / 25 } print }')
case $small in
  "parallel -j4 raylab -iscene.rl -ostrip{#}.iff -w64 -h48 -ar3 -j1 --rows={} ::: 0:6 6:12 "*" 42:48") ;;
  *) fail "the documented command is not the one this test knows how to shrink: $small" ;;
esac
small=$(printf '%s\n' "$small" | sed "s|^parallel -j4 raylab |parallel -j4 $RAYLAB |")
printf '%s\n' "$small" >run.sh
printf '%s\n' "$join" | sed "s|^ *rl-join |$RAYLAB_TOOLS_DIR/rl-join |" >>run.sh
expect_status 0 sh run.sh
[ "$(ls strip*.iff | wc -l)" = 8 ] || fail "expected 8 strips, have: $(ls strip*.iff)"
expect_status 0 "$RAYLAB" -iscene.rl -owhole.iff -w64 -h48 -ar3 --quiet
cmp -s picture.iff whole.iff || fail "the joined strips differ from a single render"
finish
