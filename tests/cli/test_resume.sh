# -c reads the whole earlier file before it trusts it (docs/output.md): an
# IFF whose BODY is cut short is "truncated at row R" and continued from its
# last whole row, byte for byte the uninterrupted render; a truncated TGA,
# PPM or PNG is refused and left as it was. The statistics after -c label
# the picture's rows and this run's rows, rays and time.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
size="-w64 -h48"
expect_status 0 "$RAYLAB" -i"$scene" -ofull.iff $size
# a whole picture cut in half: not "already complete"
head -c $(($(wc -c <full.iff) / 2)) full.iff >half.iff
expect_status 0 "$RAYLAB" -i"$scene" -ohalf.iff $size -c
expect_stderr "half.iff: warning: the file is truncated at row "
expect_stderr "-c continues from there"
cmp -s half.iff full.iff || fail "-c on a truncated IFF differs from an uninterrupted render"
# an interrupted 17-row file with its last row cut: 16 whole rows
expect_status 130 "$RAYLAB" -i"$scene" -op17.iff $size --interrupt-after=17
head -c $(($(wc -c <p17.iff) - 3)) p17.iff >cut.iff
expect_status 0 "$RAYLAB" -i"$scene" -ocut.iff $size -c --stats=cut.json
expect_stderr "cut.iff: warning: the file is truncated at row 16: its BODY chunk holds 16 whole rows of the 17 its header says; -c continues from there"
cmp -s cut.iff full.iff || fail "-c on a cut 17-row IFF differs from an uninterrupted render"
for pair in rows_done:48 rows_kept:16 rows_rendered:32 camera_rays:$((32 * 64)); do
  grep -q "\"${pair%:*}\": ${pair#*:}," cut.json || fail "after -c, cut.json lacks \"${pair%:*}\": ${pair#*:}"
done
# a truncated file in the other formats is refused, untouched
for f in tga ppm png; do
  "$RAYLAB" -i"$scene" -ofull.$f $size >/dev/null 2>&1 || continue # (png: not in this build)
  head -c $(($(wc -c <full.$f) - 100)) full.$f >short.$f
  cp short.$f short.orig
  expect_status 1 "$RAYLAB" -i"$scene" -oshort.$f $size -c
  expect_stderr "short.$f: error: "
  expect_stderr "truncated"
  cmp -s short.$f short.orig || fail "$f: a refused -c changed the file"
done
# the statistics after -c, printed
expect_status 130 "$RAYLAB" -i"$scene" -opart.tga $size --interrupt-after=20
expect_status 0 "$RAYLAB" -i"$scene" -opart.tga $size -c --stats
expect_stderr "Statistics: 64 x 48 pixels, 48 of 48 rows in the picture: 20 kept from the earlier run (-c), 28 rendered by this run"
expect_stderr "(the rays and the time below are this run's)"
expect_stderr "camera rays               1792  (1.00 per pixel)"
# on a complete file: said, nothing changed, the statistics still written
expect_status 0 "$RAYLAB" -i"$scene" -opart.tga $size -c --stats=done.json
expect_stderr "part.tga is already complete"
grep -q '"rows_kept": 48,' done.json || fail "-c on a complete file: done.json lacks rows_kept 48"
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "temporary files left: $(ls -A | grep raylab-)"
finish
