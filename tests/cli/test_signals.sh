# Signals (docs/output.md): SIGTERM and SIGHUP stop a render like the first
# ctrl-c (the rows done kept as a valid image; exit 143 and 129), each
# acknowledged at once; a second signal of any kind exits at once with the
# first one's status, leaving an earlier image as it was; after SIGKILL at
# any point and one more run, the output's folder holds only the output.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
slow="$RAYLAB_SOURCE_DIR/tests/cli/slow.rl"
size="-w64 -h48 -ar1"
iso=0
[ "${RAYLAB_PLATFORM:-posix}" = iso ] && iso=1
signals="TERM:143 HUP:129"
if [ $iso = 1 ]; then
  echo "SKIP (ISO C platform layer: C has no SIGHUP or SIGKILL): the HUP and KILL hooks"
  signals="TERM:143"
fi

# only_output DIR NAME...: DIR holds exactly these names.
only_output() {
  dir=$1
  shift
  [ "$(ls -A "$dir" | tr '\n' ' ')" = "$* " ] || fail "$dir holds '$(ls -A "$dir" | tr '\n' ' ')', expected '$* '"
}

for f in tga iff; do
  expect_status 0 "$RAYLAB" -i"$scene" -ofull.$f $size
  to_ppm full.$f full.ppm
  for pair in $signals; do
    name=${pair%:*} status=${pair#*:}
    for n in 1 17 47; do
      expect_status $status "$RAYLAB" -i"$scene" -opart.$f $size --interrupt-after=$n:$name
      [ $iso = 1 ] || expect_stderr "raylab: SIG$name: stopping after this row (a second signal stops at once)"
      expect_stderr "interrupted: kept $n of 48 rows in part.$f (SIG$name; run again with -c to finish it)"
      expect_first_rows part.$f full.ppm 64 $n "$f, SIG$name after $n rows"
    done
    expect_status 0 "$RAYLAB" -i"$scene" -opart.$f $size -c
    cmp -s part.$f full.$f || fail "$f: -c after SIG$name differs from an uninterrupted render"
  done
done

# SIGKILL after rows 1 and 17, with the unnamed temporary file (Linux) and
# with the named one: the earlier image stays; one more run leaves only
# the output (a named temporary file is swept as its process is dead).
# (Whether this folder's file system has O_TMPFILE, asked of Python.)
unnamed=0
command -v python3 >/dev/null 2>&1 && python3 -c 'import os; os.close(os.open(".", os.O_TMPFILE | os.O_WRONLY))' \
  2>/dev/null && unnamed=1
if [ $iso = 0 ]; then
  for named in "" 1; do
    for n in 1 17; do
      rm -rf k && mkdir k
      printf 'earlier\n' >k/out.tga
      expect_status 137 env RAYLAB_NAMED_TEMP=$named "$RAYLAB" -i"$scene" -ok/out.tga $size --interrupt-after=$n:KILL
      [ "$(cat k/out.tga)" = earlier ] || fail "SIGKILL after $n rows (named '$named'): the earlier image changed"
      [ -n "$named" ] && [ "$(ls -A k | grep -c '^\.out\.tga\.raylab-......$')" != 1 ] &&
        fail "SIGKILL with a named temporary file: expected its debris, have $(ls -A k)"
      [ -z "$named" ] && [ $unnamed = 1 ] && only_output k out.tga # O_TMPFILE: nothing to leave
      expect_status 0 env RAYLAB_NAMED_TEMP=$named "$RAYLAB" -i"$scene" -ok/out.tga $size
      only_output k out.tga
      cmp -s k/out.tga full.tga || fail "SIGKILL after $n rows (named '$named'): the next run's picture is wrong"
    done
  done
  # SIGKILL while -c copies and continues: the partial file stays as it was
  rm -rf k && mkdir k
  expect_status 130 "$RAYLAB" -i"$scene" -ok/out.tga $size --interrupt-after=9
  cp k/out.tga nine.tga
  expect_status 137 env RAYLAB_NAMED_TEMP=1 "$RAYLAB" -i"$scene" -ok/out.tga $size -c --interrupt-after=5:KILL
  cmp -s k/out.tga nine.tga || fail "SIGKILL during -c changed the partial file"
  expect_status 0 "$RAYLAB" -i"$scene" -ok/out.tga $size -c
  cmp -s k/out.tga full.tga || fail "-c after a SIGKILL during -c differs from an uninterrupted render"
  only_output k out.tga
fi

# wait_for FILE PATTERN: until FILE has a line matching PATTERN (a hang guard:
# 5 minutes times the time scale).
wait_for() {
  i=0
  while ! grep -q "$2" "$1" 2>/dev/null && [ $i -lt $((6000 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
}

# A real SIGKILL during the first row, then one more run: only the output.
rm -rf k && mkdir k
printf 'earlier\n' >k/out.tga
env RAYLAB_NAMED_TEMP=1 "$RAYLAB" -i"$slow" -ok/out.tga -w400 -h300 -ar4 -at0 --progress 2>kill.err &
pid=$!
wait_for kill.err 'row 0'
kill -KILL $pid
wait $pid
[ "$(cat k/out.tga)" = earlier ] || fail "a real SIGKILL: the earlier image changed"
expect_status 0 "$RAYLAB" -i"$scene" -ok/out.tga $size
only_output k out.tga

# A real SIGTERM mid-render keeps the rows done; the acknowledgement comes
# before the render stops.
"$RAYLAB" -i"$scene" -oterm.tga -w400 -h300 -ar4 -at0 --progress 2>term.err &
pid=$!
wait_for term.err 'row [1-9]'
kill -TERM $pid
wait $pid
status=$?
[ "$status" = 143 ] || fail "SIGTERM: exit status $status, expected 143"
grep -q "interrupted: kept [1-9][0-9]* of 300 rows in term.tga (SIGTERM" term.err ||
  fail "SIGTERM: no 'kept N rows' message: $(tail -c 300 term.err)"
if [ $iso = 0 ]; then
  grep -n . term.err | grep 'SIGTERM: stopping after this row' | head -1 | cut -d: -f1 >ack.line
  grep -n . term.err | grep 'interrupted: kept' | head -1 | cut -d: -f1 >kept.line
  [ -s ack.line ] && [ "$(cat ack.line)" -lt "$(cat kept.line)" ] || fail "SIGTERM was not acknowledged first: $(cat term.err)"
fi
to_ppm term.tga term.ppm || fail "SIGTERM: term.tga is not readable"

# SIGTERM, then SIGHUP (or SIGINT under ISO C): out at once, with the first
# signal's status; the earlier image untouched.
printf 'earlier image\n' >keep.tga
cp keep.tga keep.orig
"$RAYLAB" -i"$slow" -okeep.tga -w400 -h300 -ar4 -at0 --progress 2>keep.err &
pid=$!
wait_for keep.err 'row 0'
kill -TERM $pid
if [ $iso = 0 ]; then
  wait_for keep.err 'stopping after this row'
  kill -HUP $pid 2>/dev/null
else
  sleep 0.1
  kill -INT $pid 2>/dev/null
fi
wait $pid
status=$?
[ "$status" = 143 ] || fail "a second signal: exit status $status, expected 143 (the first signal's)"
grep -q 'interrupted: kept' keep.err && fail "a second signal: the render was not stopped at once"
cmp -s keep.tga keep.orig || fail "a second signal: the earlier image changed"
if [ $iso = 0 ]; then
  [ "$(ls -A | grep -c raylab-)" = 0 ] || fail "temporary files left: $(ls -A | grep raylab-)"
fi
finish
