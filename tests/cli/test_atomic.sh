# docs/output.md, "Nothing lost: the temporary file":
# A render that fails while writing (here: the file
# size limit is hit, as on a full disk) reports it, exits 1, removes its
# temporary file and leaves the earlier image exactly as it was.
. "$(dirname "$0")/lib.sh"
cd "$work"
printf 'an earlier picture\n' >pic.ppm
cp pic.ppm pic.orig
(
  trap '' XFSZ
  ulimit -f 64 # 64 blocks of 512 bytes: the picture needs far more
  exec "$RAYLAB" -i"$scenes/demo1.rl" -opic.ppm -w400 -h300 --quiet
) >out 2>err
status=$?
[ "$status" = 1 ] || fail "exit status $status, expected 1 (stderr: $(cat err))"
grep -q "pic.ppm: error:" err || fail "the error does not name the output: $(cat err)"
cmp -s pic.ppm pic.orig || fail "the earlier picture was changed"
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "a temporary file was left: $(ls -A)"
# and a successful render replaces it in one step
expect_status 0 "$RAYLAB" -i"$scenes/demo1.rl" -opic.ppm -w40 -h30 --quiet
[ "$(head -c 2 pic.ppm)" = P6 ] || fail "the new picture did not replace the old"
finish
