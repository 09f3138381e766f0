# Reading the scene (docs/limits.md): a UTF-8 byte-order mark is skipped
# (columns still count from the first character after it); UTF-16 and
# UTF-32 files are refused with what to do; a file over the size limit is
# refused from its size, before a byte is read.
. "$(dirname "$0")/lib.sh"
cd "$work"
body='Sphere: radius 2 :end Light: location 3 -8 4 :end'
printf '%s' "$body" >plain.rl
printf '\357\273\277%s' "$body" >bom.rl
expect_status 0 "$RAYLAB" -iplain.rl -oplain.tga -w16 -h12
expect_status 0 "$RAYLAB" -ibom.rl -obom.tga -w16 -h12
[ ! -s "$work/err" ] || fail "a UTF-8 byte-order mark gave: $(cat "$work/err")"
cmp -s plain.tga bom.tga || fail "a scene with a UTF-8 byte-order mark renders differently"
printf '\357\273\277Sphere: radius -1 :end' >bom-error.rl
expect_status 1 "$RAYLAB" -ibom-error.rl -fnone
expect_stderr "bom-error.rl:1:16: error: the sphere's radius must be greater than 0, not -1"
# UTF-16 and UTF-32, either byte order (what Notepad's "Unicode" saves)
printf '\377\376S\000p\000' >le16.rl
printf '\376\377\000S\000p' >be16.rl
printf '\377\376\000\000S\000\000\000' >le32.rl
printf '\000\000\376\377\000\000\000S' >be32.rl
for pair in le16:UTF-16 be16:UTF-16 le32:UTF-32 be32:UTF-32; do
  file=${pair%:*}.rl
  expect_status 1 "$RAYLAB" -i$file -fnone
  expect_stderr "$file:1:1: error: this file is ${pair#*:}; save it as UTF-8 or ASCII"
done
# 1.1 GiB (sparse: it takes no room) is refused from its size alone, in
# 400 MB of address space: reading it first would run out of memory.
# (Not under AddressSanitizer or an emulator, which need more room.)
case "$RAYLAB" in
*/emulated/*) limited=0 ;;
*) limited=1 ;;
esac
[ -n "${ASAN_OPTIONS:-}" ] && limited=0
if [ $limited = 1 ] && truncate -s 1100M huge.rl 2>/dev/null; then
  expect_status 1 sh -c 'ulimit -v 400000 && exec "$0" -ihuge.rl -fnone' "$RAYLAB"
  expect_stderr "huge.rl: error: the scene file is larger than 1073741824 bytes"
  rm -f huge.rl
else
  echo "SKIP (sanitizer or emulator build, or no truncate): the size limit"
fi
finish
