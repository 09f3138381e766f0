# Several tracer processes (-j, docs/output.md): for 1, 2, 3 and 7
# processes, every golden scene at its golden settings renders the same
# bytes; an anti-aliased level-3 render with soft light is the same file in
# every format, with the same counts in its statistics, and so are a strip
# (--rows) and a -c that finishes one. In a slow build (RAYLAB_TEST_QUICK:
# the sanitizers, an emulator) a few of the golden scenes stand for all, at
# 1 and 3 processes.
. "$(dirname "$0")/lib.sh"
list="$RAYLAB_SOURCE_DIR/tests/golden/list.txt"
quick=${RAYLAB_TEST_QUICK:-0}

# The statistics without what may differ: times, processes, the rays the
# workers traced twice.
counts() {
  grep -v '"seconds"\|"cpu_seconds"\|"processes"\|"rays_traced_again"' "$1"
}

others="2 3 7"
[ "$quick" = 0 ] || others=3
cd "$RAYLAB_SOURCE_DIR/scenes"
i=0
grep -v '^#' "$list" | while read -r name scene flags; do
  [ -n "$name" ] || continue
  i=$((i + 1))
  [ "$quick" = 0 ] || [ "$i" -le 3 ] || [ "$name" = aa-level3 ] || [ "$name" = shade-soft ] || continue
  # shellcheck disable=SC2086
  "$RAYLAB" -i"$scene" -o"$work/$name-1.ppm" -fppm --quiet -j1 $flags || { echo "FAIL: $name -j1 failed"; continue; }
  for n in $others; do
    # shellcheck disable=SC2086
    "$RAYLAB" -i"$scene" -o"$work/$name-$n.ppm" -fppm --quiet -j$n $flags || echo "FAIL: $name -j$n failed"
    cmp -s "$work/$name-1.ppm" "$work/$name-$n.ppm" || echo "FAIL: $name: -j$n differs from -j1"
  done
  rm -f "$work/$name"-*.ppm
done >"$work/golden.log"
if grep -q FAIL "$work/golden.log"; then
  cat "$work/golden.log"
  failures=$((failures + $(grep -c FAIL "$work/golden.log")))
fi
[ "$(grep -vc '^#' "$list")" -gt 40 ] || fail "the golden list is unexpectedly short"

cd "$work"
scene="$scenes/doc/4.10-lights.rl"
flags="-w64 -h48 -ar3 -aj0.3 --quiet"
formats="iff tga ppm"
"$RAYLAB" -i"$scene" -opng-probe.png -fpng -w2 -h2 --quiet -j1 >/dev/null 2>&1 && formats="$formats png"
processes="1 2 3 7"
[ "$quick" = 0 ] || processes="1 3"
for f in $formats; do
  for n in $processes; do
    # shellcheck disable=SC2086
    expect_status 0 "$RAYLAB" -i"$scene" -oaa-$n.$f $flags -j$n --stats=aa-$n.json
    used=$n
    [ "${RAYLAB_PLATFORM:-posix}" != iso ] || used=1 # ISO C starts no process
    grep -q "\"processes\": $used," aa-$n.json || fail "$f -j$n: the statistics say $(grep processes aa-$n.json)"
    cmp -s aa-1.$f aa-$n.$f || fail "$f: -j$n differs from -j1"
    counts aa-1.json >want.txt
    counts aa-$n.json >got.txt
    cmp -s want.txt got.txt || fail "$f: -j$n counts differ from -j1's: $(diff want.txt got.txt | head -4)"
  done
done
# The workers traced some rays twice where their blocks meet; one process
# traced none twice, and the ray counts above did not include them.
grep -q '"rays_traced_again": 0$' aa-1.json || fail "-j1 traced rays twice: $(grep again aa-1.json)"
if [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then
  grep -q '"rays_traced_again": [1-9]' aa-3.json || fail "-j3 traced no ray twice: $(grep again aa-3.json)"
fi

# A strip, and -c finishing a strip interrupted after 9 rows.
for n in $processes; do
  # shellcheck disable=SC2086
  expect_status 0 "$RAYLAB" -i"$scene" -ostrip-$n.tga $flags -j$n --rows=5:41 --stats=strip-$n.json
  cmp -s strip-1.tga strip-$n.tga || fail "--rows=5:41: -j$n differs from -j1"
  counts strip-1.json >want.txt
  counts strip-$n.json >got.txt
  cmp -s want.txt got.txt || fail "--rows=5:41: -j$n counts differ from -j1's"
  # shellcheck disable=SC2086
  expect_status 130 "$RAYLAB" -i"$scene" -ocont-$n.tga $flags -j$n --rows=5:41 --interrupt-after=9
  # shellcheck disable=SC2086
  expect_status 0 "$RAYLAB" -i"$scene" -ocont-$n.tga $flags -j$n --rows=5:41 -c --stats=cont-$n.json
  cmp -s strip-1.tga cont-$n.tga || fail "--rows=5:41 -c after 9 rows: -j$n differs from an uninterrupted strip"
  counts cont-1.json >want.txt
  counts cont-$n.json >got.txt
  cmp -s want.txt got.txt || fail "-c: -j$n counts differ from -j1's"
done
finish
