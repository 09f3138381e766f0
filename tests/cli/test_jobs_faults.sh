# Several tracer processes when things go wrong (docs/output.md): a worker
# killed mid-block has its rows dealt to another and the file is still the
# same bytes; when every worker dies the render stops with an error naming
# the rows lost and the earlier file is kept; -j values out of range are
# refused; a platform that cannot start processes renders in one. Workers
# crash, or are killed by the parent, on request (RAYLAB_TEST_CRASH_WORKER,
# RAYLAB_TEST_KILL_WORKER: test builds only), so that where they die does
# not depend on timing.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
flags="-w64 -h48 -ar2 --quiet"

# shellcheck disable=SC2086
expect_status 0 "$RAYLAB" -i"$scene" -owant.tga $flags -j1 --stats=want.json
counts() {
  grep -v '"seconds"\|"cpu_seconds"\|"processes"\|"rays_traced_again"' "$1"
}

for f in iff tga ppm; do
  expect_status 2 "$RAYLAB" -i"$scene" -obad.$f -j0
  expect_stderr "-j must be between 1 and 256, not 0"
done
expect_status 2 "$RAYLAB" -i"$scene" -obad.tga -j257
expect_stderr "-j must be between 1 and 256, not 257"
expect_status 2 "$RAYLAB" -i"$scene" -obad.tga --jobs=many
expect_stderr "--jobs takes a whole number, not 'many'"
expect_status 2 "$RAYLAB" -i"$scene" -obad.tga -j2 --jobs=2
expect_stderr "-j and --jobs may be given once, and not both"
expect_status 2 "$RAYLAB" -i"$scene" -obad.tga -j2 -j3
expect_stderr "-j is given more than once"
[ ! -e bad.tga ] || fail "a refused command line wrote bad.tga"

if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  # ISO C cannot start a process: one process renders, and says so.
  # shellcheck disable=SC2086
  expect_status 0 "$RAYLAB" -i"$scene" -oiso.tga $flags -j3 --stats=iso.json
  expect_stderr "warning: cannot start worker processes (this build's platform layer cannot start processes); rendering with this process alone"
  cmp -s iso.tga want.tga || fail "ISO -j3 differs from -j1"
  grep -q '"processes": 1,' iso.json || fail "ISO -j3: $(grep processes iso.json)"
  finish
fi

# A picture of one block needs one process, whatever -j says.
expect_status 0 "$RAYLAB" -i"$scene" -osmall.tga -w8 -h4 -j4 --quiet --stats=small.json
grep -q '"processes": 1,' small.json || fail "-j4 on 4 rows: $(grep processes small.json)"

ulimit -c 0 2>/dev/null # the crash hook aborts: no core files

# Worker 1 crashes after sending 3 rows (3 of the 4 of its first block,
# rows 4 to 7), worker 0 before sending any: their blocks go to the others;
# the same bytes and counts.
for hook in 1:3 0:0; do
  rm -f got.tga
  # shellcheck disable=SC2086
  expect_status 0 env RAYLAB_TEST_CRASH_WORKER=$hook "$RAYLAB" -i"$scene" -ogot.tga $flags -j3 --stats=got.json
  expect_stderr "test hook RAYLAB_TEST_CRASH_WORKER: worker ${hook%%:*}, after ${hook#*:} rows"
  case $hook in
    1:3) expect_stderr "warning: worker process 1 was killed by signal 6 rendering rows 4 to 7; dealing them again" ;;
    0:0) expect_stderr "warning: worker process 0 was killed by signal 6 rendering rows 0 to 3; dealing them again" ;;
  esac
  cmp -s got.tga want.tga || fail "worker crashed ($hook): the file differs from -j1's"
  counts want.json >want.txt
  counts got.json >got.txt
  cmp -s want.txt got.txt || fail "worker crashed ($hook): the counts differ from -j1's: $(diff want.txt got.txt | head -4)"
  grep -q '"processes": 3,' got.json || fail "worker crashed ($hook): $(grep processes got.json)"
done

# Worker 2 killed by the parent (SIGKILL, as an out-of-memory killer would)
# after 2 rows from it: it may have finished its block by then or not;
# either way the same bytes. Whether its end is told depends on timing:
# when the parent reads it, the other workers may have been dealt every
# row left, and then nothing is lost and nothing is said; when it is told,
# it is the kill.
rm -f got.tga
# shellcheck disable=SC2086
expect_status 0 env RAYLAB_TEST_KILL_WORKER=2:2 "$RAYLAB" -i"$scene" -ogot.tga $flags -j3 --stats=got.json
expect_stderr "test hook RAYLAB_TEST_KILL_WORKER: worker 2, after 2 rows"
if grep -q "worker process 2" "$work/err"; then
  expect_stderr "warning: worker process 2 was killed by signal 9"
fi
[ "$(grep -c "worker process" "$work/err")" -le 1 ] || fail "worker killed: more than one worker's end told: $(cat "$work/err")"
cmp -s got.tga want.tga || fail "worker killed: the file differs from -j1's"
counts got.json >got.txt
cmp -s want.txt got.txt || fail "worker killed: the counts differ from -j1's"

# Both workers crash after 2 rows: rows 0 and 1 were finished, the rest are
# lost; the render stops with an error that says so, the earlier file is
# kept, no temporary file is left, and no worker runs on.
printf 'earlier image\n' >keep.tga
cp keep.tga keep.orig
# shellcheck disable=SC2086
expect_status 1 env RAYLAB_TEST_CRASH_WORKER=all:2 "$RAYLAB" -i"$scene" -okeep.tga $flags -j2
expect_stderr "raylab: error: rows 2 to 47 are lost: every worker process has ended (the last was killed by signal 6)"
cmp -s keep.tga keep.orig || fail "all workers crashed: the earlier file changed"
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "all workers crashed: a temporary file is left: $(ls -A | grep raylab-)"
if [ -d /proc/self ]; then
  # (only this test's own: another run of the suite may be rendering a
  # keep.tga of its own in its own directory)
  left=
  for cmdline in $(grep -lzx -e '-okeep\.tga' /proc/[0-9]*/cmdline 2>/dev/null); do
    [ "$(readlink "${cmdline%/cmdline}/cwd" 2>/dev/null)" = "$(pwd -P)" ] && left="$left ${cmdline%/cmdline}"
  done
  [ -z "$left" ] || fail "all workers crashed: processes still run:$left"
fi
finish
