# Issue 6: --stats=FILE writes the statistics as JSON with the agreed keys
# and true counts; --stats prints them; nothing is printed when stderr is not
# a terminal unless asked.
. "$(dirname "$0")/lib.sh"
cd "$work"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -fnone --stats=s.json
[ ! -s "$work/err" ] || fail "stderr is not a terminal, yet raylab printed: $(head -2 "$work/err")"
for key in width height rows_done camera_rays shadow_rays reflected_rays refracted_rays total_rays \
  intersection_tests seconds; do
  grep -q "\"$key\": " s.json || fail "s.json lacks \"$key\""
done
grep -q '"width": 320,' s.json || fail "width is not 320"
grep -q '"rows_done": 240,' s.json || fail "rows_done is not 240"
grep -q '"camera_rays": 76800,' s.json || fail "camera_rays is not 320 x 240"
grep -q '"reflected_rays": 0,' s.json || fail "demo1 has no reflection"
command -v python3 >/dev/null 2>&1 && ! python3 -c "import json,sys; d=json.load(open('s.json')); sys.exit(0 if d['total_rays']==d['camera_rays']+d['shadow_rays'] else 1)" &&
  fail "s.json is not valid JSON, or total_rays is not the sum"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -fnone --stats
expect_stderr "camera rays              76800  (1.00 per pixel)"
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -fnone --progress
expect_stderr "row 240/240  100.0%"
# an unwritable statistics file is an error before the first ray (no
# progress line was ever drawn), and no picture is written
expect_status 1 "$RAYLAB" -i"$scenes/demo1.rl" -opic.tga -w2000 -h1500 -ar4 -at0 --progress --stats=no/such/dir/x.json
expect_stderr "no/such/dir/x.json: error: cannot create the statistics file: No such file or directory"
grep -q "row " "$work/err" && fail "the render started before the statistics file was checked"
[ ! -e pic.tga ] || fail "pic.tga was written though the statistics could not be"
expect_status 1 "$RAYLAB" -i"$scenes/demo1.rl" -fnone --stats=.
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then # (it cannot tell a directory)
  expect_stderr ".: error: cannot create the statistics file"
else
  expect_stderr ".: error: the statistics file is a directory"
fi
# it replaces an earlier file in one step, like the picture
printf 'old' >s.json
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -fnone -w4 -h3 --stats=s.json
grep -q '"rows_done": 3,' s.json || fail "s.json was not replaced"
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "temporary files left: $(ls -A | grep raylab-)"
finish
