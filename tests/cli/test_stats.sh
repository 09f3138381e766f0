# --stats=FILE writes the statistics as JSON with the agreed keys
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
# json_number KEY FILE: the number after "KEY": in FILE.
json_number() {
  sed -n "s/^ *\"$1\": \([0-9][0-9]*\),*\$/\1/p" "$2"
}
# expect_counters FILE camera shadow reflected refracted total cut_off tests:
# every counter exact, total the sum of the four kinds of ray, the
# intersection tests the sum of those by kind.
expect_counters() {
  file=$1
  shift
  for key in camera_rays shadow_rays reflected_rays refracted_rays total_rays rays_cut_off intersection_tests; do
    got=$(json_number $key "$file")
    [ "$got" = "$1" ] || fail "$file: $key is '$got', expected $1"
    shift
  done
  sum=$(($(json_number camera_rays "$file") + $(json_number shadow_rays "$file") +
    $(json_number reflected_rays "$file") + $(json_number refracted_rays "$file")))
  [ "$sum" = "$(json_number total_rays "$file")" ] || fail "$file: total_rays is not the sum of the four kinds ($sum)"
  by_kind=$(sed -n 's/.*"intersection_tests_by_kind": {\(.*\)},*$/\1/p' "$file" | tr ',' '\n' |
    sed 's/.*: *//' | awk '{ s += $1 } END { print s + 0 }')
  [ "$by_kind" = "$(json_number intersection_tests "$file")" ] ||
    fail "$file: the intersection tests by kind add up to $by_kind"
}
# demo1: one sphere, one light, no secondary rays
expect_counters s.json 76800 "$(json_number shadow_rays s.json)" 0 0 \
  $((76800 + $(json_number shadow_rays s.json))) 0 "$(json_number intersection_tests s.json)"
[ "$(json_number shadow_rays s.json)" -gt 0 ] || fail "demo1 casts no shadow rays"

# Mirrors and glass, every ray counted by hand. Each of the 4 x 3 camera
# rays meets a plane that both mirrors and lets half through (ior 1, so it
# goes straight on): 1 shadow ray there, 1 reflected ray (to the sky) and 1
# refracted ray, which meets a mirror behind: 1 shadow ray (through the
# glass) and 1 reflected ray, which meets the glass from behind, at depth 3
# (recdepth): no children, and the light is behind that side (no shadow
# ray). A pixel: 1 camera, 2 shadow, 2 reflected, 1 refracted ray; every
# ray tests both planes, and the shadow ray through the glass tests it once
# more: 13 tests.
cp "$RAYLAB_SOURCE_DIR/tests/cli/glass.rl" glass.rl
expect_status 0 "$RAYLAB" -iglass.rl -fnone -ar0 --stats=glass.json
expect_counters glass.json 12 24 24 12 72 0 156
expect_status 0 "$RAYLAB" -iglass.rl -fnone -ar0 --stats
expect_stderr "$(printf '  refracted rays  %14d' 12)"
expect_stderr "$(printf '  total rays      %14d  (6.00 per pixel)' 72)"
# The mirror behind gives its reflection a weight of 0.25 (0.5 through the
# glass, 0.5 mirrored): under a cutoff of 0.3 those 12 rays are cut off.
expect_status 0 "$RAYLAB" -iglass.rl -fnone -ar0 --stats=cut.json --weight-cutoff=0.3
expect_counters cut.json 12 24 12 12 60 12 132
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
# The JSON as a whole, by a real parser.
if ! command -v python3 >/dev/null 2>&1; then
  [ "$failures" -gt 0 ] && finish
  echo "SKIP: every other check passed, but there is no python3 to parse the JSON files (apt-get install python3)"
  exit 77
fi
for file in s.json glass.json cut.json; do
  python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$file" || fail "$file is not valid JSON"
done
finish
