# Interrupting several tracer processes (-j3, docs/output.md): the output
# keeps the rows finished from the top, as a valid file, and -c finishes it
# byte for byte; with SIGINT, SIGTERM and SIGHUP after exactly N rows
# (through the test hook), and real ones: SIGINT, SIGTERM at two points and
# SIGHUP. Before the first row,
# nothing is written; two SIGINTs leave an image (the earlier one or the
# rows kept); a parent killed outright leaves no worker running.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
# In a slow build (RAYLAB_TEST_QUICK: the sanitizers, an emulator) fewer
# formats, points and signals, and cheaper rows.
quick=${RAYLAB_TEST_QUICK:-0}
formats="tga iff" points="1 20 47" busy="-w400 -h300 -ar4 -at0"
[ "$quick" = 0 ] || formats=tga points="1 20" busy="-w160 -h120 -ar4 -at0"
# about a second's work at -j3 on two cores, a few milliseconds a row (in a
# slow build, a quarter of it)
slow="$scene"
width=200 height=150
[ "$quick" = 0 ] || width=100 height=76
big="-w$width -h$height -ar4 -at0"

# After exactly N rows (the hook raises SIGINT in the parent as the N-th row
# is written): N rows kept, whatever the workers had done beyond them.
for f in $formats; do
  expect_status 0 "$RAYLAB" -i"$scene" -ofull.$f -w64 -h48 -ar2 --quiet -j1
  to_ppm full.$f full.ppm || fail "$f: cannot read full.$f back"
  for n in $points; do
    rm -f part.$f
    expect_status 130 "$RAYLAB" -i"$scene" -opart.$f -w64 -h48 -ar2 --quiet -j3 --interrupt-after=$n
    expect_stderr "interrupted: kept $n of 48 rows in part.$f"
    to_ppm part.$f part.ppm || { fail "$f: the -j3 file interrupted after $n rows is not readable"; continue; }
    [ "$(sed -n 2p part.ppm)" = "64 $n" ] || fail "$f: -j3 interrupted file is $(sed -n 2p part.ppm), expected 64 $n"
    ppm_pixels part.ppm >got.raw
    ppm_pixels full.ppm | head -c $((64 * 3 * n)) >want.raw
    cmp -s got.raw want.raw || fail "$f: the $n rows -j3 kept differ from the full render's first rows"
    expect_status 0 "$RAYLAB" -i"$scene" -opart.$f -w64 -h48 -ar2 --quiet -j3 -c
    cmp -s part.$f full.$f || fail "$f: -j3 resumed after $n rows, the file differs from an uninterrupted render"
  done
done
# The same with SIGTERM and SIGHUP at exactly N rows (their own statuses).
for sig in TERM:143 HUP:129; do
  [ "${RAYLAB_PLATFORM:-posix}" != iso ] || break # (no such signals in ISO C)
  for n in $points; do
    rm -f part.tga
    expect_status "${sig#*:}" "$RAYLAB" -i"$scene" -opart.tga -w64 -h48 -ar2 --quiet -j3 --interrupt-after=$n:"${sig%:*}"
    expect_stderr "kept $n of 48 rows in part.tga"
    to_ppm part.tga part.ppm || { fail "SIG${sig%:*}: the -j3 file stopped after $n rows is not readable"; continue; }
    [ "$(sed -n 2p part.ppm)" = "64 $n" ] || fail "SIG${sig%:*}: the -j3 file is $(sed -n 2p part.ppm), expected 64 $n"
    expect_status 0 "$RAYLAB" -i"$scene" -opart.tga -w64 -h48 -ar2 --quiet -j3 -c
    cmp -s part.tga full.tga || fail "SIG${sig%:*}: -j3 resumed after $n rows, the file differs from an uninterrupted render"
  done
done

# rows_done in the last stderr progress line of FILE
rows_shown() {
  tr '\r' '\n' 2>/dev/null <"$1" | sed -n 's/^row \([0-9]*\)\/.*/\1/p' | tail -1
}

# signal_at SIGNAL ROWS TAG: starts a -j3 render of the slow scene, sends
# SIGNAL once the progress line shows at least ROWS rows, and checks the
# outcome: a valid prefix that -c completes to the whole picture (or, if the
# render was done before the signal came, the whole picture).
want="$work/slow-full.tga"
# shellcheck disable=SC2086
"$RAYLAB" -i"$slow" -o"$want" $big --quiet -j1 || fail "cannot render the slow scene"
signal_at() {
  sig=$1 rows=$2 tag=$3
  rm -f sig.tga sig.err
  # shellcheck disable=SC2086
  "$RAYLAB" -i"$slow" -osig.tga $big -j3 --progress 2>sig.err &
  pid=$!
  i=0
  while :; do
    shown=$(rows_shown sig.err)
    [ -z "$shown" ] || [ "$shown" -lt "$rows" ] || break
    kill -0 $pid 2>/dev/null || break
    [ $i -lt 2400 ] || { fail "$tag: no progress to row $rows after two minutes"; break; }
    sleep 0.05
    i=$((i + 1))
  done
  kill -"$sig" $pid 2>/dev/null
  wait $pid
  status=$?
  if [ "$status" = 0 ]; then
    echo "note: $tag: the render was done before the signal came"
    cmp -s sig.tga "$want" || fail "$tag: the render done before the signal differs from -j1's"
    return
  fi
  case "$sig:$status" in
    INT:130 | TERM:130 | TERM:143 | HUP:130 | HUP:129) ;;
    *) fail "$tag: exit status $status" ;;
  esac
  kept=$(sed -n "s/.*interrupted: kept \\([0-9]*\\) of $height rows in sig.tga.*/\\1/p" sig.err)
  [ -n "$kept" ] || { fail "$tag: no 'kept N of $height rows' message: $(tail -c 300 sig.err)"; return; }
  [ "$kept" -ge "$rows" ] || fail "$tag: kept $kept rows, fewer than the $rows shown before the signal"
  to_ppm sig.tga sig.ppm || { fail "$tag: the interrupted file is not readable"; return; }
  [ "$(sed -n 2p sig.ppm)" = "$width $kept" ] || fail "$tag: the interrupted file is $(sed -n 2p sig.ppm)"
  # shellcheck disable=SC2086
  "$RAYLAB" -i"$slow" -osig.tga $big --quiet -j3 -c || fail "$tag: -c failed"
  cmp -s sig.tga "$want" || fail "$tag: -c after $kept rows differs from an uninterrupted render"
}
signal_at TERM 1 "SIGTERM early"
if [ "$quick" = 0 ]; then
  signal_at INT 1 "SIGINT"
  signal_at TERM $((height / 2)) "SIGTERM half-way"
  if [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then
    signal_at HUP 10 "SIGHUP" # not a signal of ISO C
  fi
fi

# started FILE: waits (30 s at most) until the render shows its progress
# line in FILE, which it does once its signal handlers are in place.
started() {
  i=0
  while ! grep -q 'row 0' "$1" 2>/dev/null && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
}

# The processes rendering OUTPUT (workers are copies of the parent: the same
# command line), from /proc.
renderers() {
  # one argument a "line" (-z), the whole of it (-x); the dots escaped, so
  # that grep's own command line does not match
  grep -lzx -e "-o$(printf '%s' "$1" | sed 's/\./\\./g')" /proc/[0-9]*/cmdline 2>/dev/null |
    sed 's|^/proc/\([0-9]*\)/cmdline$|\1|'
}

# wait_gone OUTPUT TAG: every process rendering OUTPUT ends (they notice the
# parent's stream closed at their next report of pixels; a minute is a hang
# guard).
wait_gone() {
  i=0
  while [ -n "$(renderers "$1")" ]; do
    [ $i -lt 1200 ] || { fail "$2: workers still running a minute on: $(renderers "$1")"; return; }
    sleep 0.05
    i=$((i + 1))
  done
}

# Two SIGINTs at once: the first stops the workers and keeps the rows
# finished; if the second comes before that is done, it exits at once and
# the earlier image stays. Either way the file is an image (the earlier or a
# valid prefix), no temporary file stays and no worker goes on.
printf 'earlier image\n' >keep.tga
cp keep.tga keep.orig
rm -f keep.err # (a stale one would say 'row 0' before this render has begun)
# shellcheck disable=SC2086
"$RAYLAB" -i"$slow" -okeep.tga $busy -j3 --progress 2>keep.err &
pid=$!
started keep.err
kill -INT $pid
kill -INT $pid 2>/dev/null
wait $pid
status=$?
[ "$status" = 130 ] || fail "two SIGINTs: exit status $status, expected 130"
if ! cmp -s keep.tga keep.orig; then
  to_ppm keep.tga keep.ppm || fail "two SIGINTs: keep.tga is neither the earlier image nor a readable one"
  grep -q "interrupted: kept [1-9][0-9]* of [0-9]* rows" keep.err || fail "two SIGINTs: a new keep.tga without 'kept N rows'"
fi
[ -d /proc/self ] && wait_gone keep.tga "two SIGINTs"
if [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then
  [ "$(ls -A | grep -c raylab-)" = 0 ] || fail "two SIGINTs left a temporary file: $(ls -A | grep raylab-)"
fi

# A SIGINT before any row is finished (a row of tests/cli/slow.rl at this
# size takes minutes): nothing written, the earlier image kept, the busy
# workers stopped at once.
if [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then # (one process finishes its row first)
  cp keep.orig keep.tga
  rm -f keep.err
  "$RAYLAB" -i"$RAYLAB_SOURCE_DIR/tests/cli/slow.rl" -okeep.tga -w400 -h300 -ar4 -at0 -j3 --progress 2>keep.err &
  pid=$!
  started keep.err
  kill -INT $pid
  wait $pid
  status=$?
  [ "$status" = 130 ] || fail "SIGINT before the first row: exit status $status, expected 130"
  grep -q "interrupted before the first row was finished; keep.tga was not written" keep.err ||
    fail "SIGINT before the first row: $(tail -c 200 keep.err)"
  cmp -s keep.tga keep.orig || fail "SIGINT before the first row: the earlier image changed"
  [ -d /proc/self ] && wait_gone keep.tga "SIGINT before the first row"
fi

# The parent killed outright: its workers notice and exit.
if [ -d /proc/self ] && [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then
  rm -f gone.err
  # shellcheck disable=SC2086
  "$RAYLAB" -i"$slow" -ogone.tga $busy -j3 --progress 2>gone.err &
  pid=$!
  i=0
  while [ "$(renderers gone.tga | wc -l)" -lt 4 ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
  [ "$(renderers gone.tga | wc -l)" = 4 ] || fail "kill -9: expected the parent and 3 workers, have: $(renderers gone.tga)"
  kill -KILL $pid
  wait $pid 2>/dev/null
  wait_gone gone.tga "kill -9 of the parent"
  [ ! -e gone.tga ] || fail "kill -9: gone.tga was written"
  rm -f .gone.tga.raylab-* # a parent killed outright cannot remove its temporary file
fi
finish
