# 3.2: ctrl-c keeps exactly the rows finished, as a valid image in every
# format; -c finishes it byte for byte as an uninterrupted render; a second
# ctrl-c leaves an earlier image untouched.
#   test_interrupt.sh          IFF, TGA and PPM, and real ctrl-c (cli.interrupt)
#   test_interrupt.sh png      PNG (cli.interrupt_png; skipped when not built)
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
formats=${1:-iff tga ppm}
if [ "$formats" = png ]; then
  if [ "${RAYLAB_BUILT_PNG:-0}" != 1 ]; then
    echo "SKIP: this build has no PNG output (libpng-dev was not found)"
    exit 77
  fi
  expect_status 0 "$RAYLAB" -i"$scene" -opng-probe.png -fpng -w2 -h2 --quiet
fi
for f in $formats; do
  expect_status 0 "$RAYLAB" -i"$scene" -ofull.$f -w64 -h48 -ar2 --quiet
  to_ppm full.$f full.ppm || fail "$f: cannot read full.$f back"
  for n in 1 17 47; do
    rm -f part.$f
    expect_status 130 "$RAYLAB" -i"$scene" -opart.$f -w64 -h48 -ar2 --quiet --interrupt-after=$n
    expect_stderr "interrupted: kept $n of 48 rows in part.$f"
    expect_first_rows part.$f full.ppm 64 $n "$f, interrupted after $n rows"
    # -c continues it into the same file, byte-identical to the full render
    expect_status 0 "$RAYLAB" -i"$scene" -opart.$f -w64 -h48 -ar2 --quiet -c
    cmp -s part.$f full.$f || fail "$f: resumed after $n rows, the file differs from an uninterrupted render"
  done
  # -c on a complete file changes nothing
  cp full.$f copy.$f
  expect_status 0 "$RAYLAB" -i"$scene" -ocopy.$f -w64 -h48 -ar2 --quiet -c
  expect_stderr "already complete"
  cmp -s copy.$f full.$f || fail "$f: -c rewrote a complete file"
  # -c refuses a file of another width
  expect_status 1 "$RAYLAB" -i"$scene" -ocopy.$f -w32 -h48 -ar2 --quiet -c
  expect_stderr "cannot continue"
  cmp -s copy.$f full.$f || fail "$f: a refused -c touched the file"
done
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "temporary files left: $(ls -A | grep raylab-)"
[ $# -gt 0 ] && finish

# A real ctrl-c during a slow render: the rows finished so far are kept,
# the same as those rows rendered alone (--rows).
slow="$scenes/doc/4.10-lights.rl"
"$RAYLAB" -i"$slow" -oslow.tga -w400 -h300 -ar4 -at0 --progress 2>slow.err &
pid=$!
i=0
while ! grep -q 'row [1-9]' slow.err 2>/dev/null && [ $i -lt $((6000 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
kill -INT $pid
wait $pid
status=$?
[ "$status" = 130 ] || fail "ctrl-c: exit status $status, expected 130"
kept=$(sed -n 's/.*interrupted: kept \([1-9][0-9]*\) of 300 rows.*/\1/p' slow.err | tail -1)
if [ -z "$kept" ]; then
  fail "ctrl-c: no 'kept N rows' message: $(tail -c 300 slow.err)"
elif ! to_ppm slow.tga slow.ppm; then
  fail "ctrl-c: slow.tga is not readable"
else
  [ "$(sed -n 2p slow.ppm)" = "400 $kept" ] || fail "ctrl-c: slow.tga is $(sed -n 2p slow.ppm), expected 400 $kept"
  expect_status 0 "$RAYLAB" -i"$slow" -orows.tga -w400 -h300 -ar4 -at0 --rows=0:"$kept" --quiet
  to_ppm rows.tga rows.ppm || fail "ctrl-c: the first $kept rows alone are not readable"
  ppm_pixels slow.ppm >slow.raw
  ppm_pixels rows.ppm >rows.raw
  [ -s slow.raw ] && cmp -s slow.raw rows.raw || fail "ctrl-c: the $kept kept rows differ from those rows rendered alone"
fi

# A second ctrl-c exits at once and leaves the earlier image as it was.
printf 'earlier image\n' >keep.tga
cp keep.tga keep.orig
"$RAYLAB" -i"$RAYLAB_SOURCE_DIR/tests/cli/slow.rl" -okeep.tga -w400 -h300 -ar4 -at0 --progress 2>keep.err &
pid=$!
i=0
while ! grep -q 'row 0' keep.err 2>/dev/null && [ $i -lt $((6000 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
kill -INT $pid
# Two SIGINTs sent before the process runs would arrive as one: send the
# second once the first is acknowledged (POSIX prints the notice; the ISO C
# handler cannot, so there a pause has to do).
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  sleep 0.1
else
  i=0
  while ! grep -q 'stopping after this row' keep.err 2>/dev/null && [ $i -lt $((6000 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
fi
kill -INT $pid 2>/dev/null
wait $pid
status=$?
[ "$status" = 130 ] || fail "second ctrl-c: exit status $status, expected 130"
cmp -s keep.tga keep.orig || fail "second ctrl-c: the earlier image changed"
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  # An ISO C signal handler may not remove files: the temporary one stays.
  [ "$(ls -A | grep -c 'keep.tga.raylab-')" = 1 ] || fail "second ctrl-c (ISO C): expected one temporary file, have: $(ls -A)"
else
  [ "$(ls -A | grep -c raylab-)" = 0 ] || fail "second ctrl-c left a temporary file: $(ls -A | grep raylab-)"
fi
finish
