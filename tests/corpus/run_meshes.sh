# The bad-mesh corpus: a Trianglelist loading each file of meshes/ (with
# the keyword meshes.txt gives) fails at the file name's position with the
# message meshes.txt states (which names the place in the mesh file),
# status 1, no crash or sanitizer report, no output touched.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
corpus="$RAYLAB_SOURCE_DIR/tests/corpus"
cd "$work"
printf 'an earlier picture\n' >out.tga
cp out.tga out.orig
mkdir folder.obj
count=0
tab=$(printf '\t')
while IFS="$tab" read -r file keyword message; do
  case "$file" in '#'* | '') continue ;; esac
  count=$((count + 1))
  [ -f "$corpus/meshes/$file" ] && cp "$corpus/meshes/$file" "$file"
  printf 'Trianglelist: %s %s :end Light: :end\n' "$keyword" "$file" >scene.rl
  "$RAYLAB" -iscene.rl -oout.tga >out 2>err
  got=$?
  [ "$got" = 1 ] || fail "$file ($keyword): exit status $got, expected 1: $(head -c 300 err)"
  grep -qF -- "scene.rl:1:19: error: $message" err ||
    fail "$file ($keyword): expected \"scene.rl:1:19: error: $message\", got: $(head -c 300 err)"
  if grep -qE 'AddressSanitizer|LeakSanitizer|runtime error:' err; then
    fail "$file: sanitizer report: $(grep -m1 -E 'Sanitizer|runtime error' err)"
  fi
  cmp -s out.tga out.orig || fail "$file: the existing output was touched"
  [ -f "$file" ] && rm -f "$file"
done <"$corpus/meshes.txt"
[ "$count" -ge 45 ] || fail "only $count corpus meshes"
# Every file of meshes/ is in the list.
for f in "$corpus"/meshes/*; do
  grep -q "^$(basename "$f")$tab" "$corpus/meshes.txt" || fail "$(basename "$f") is not in meshes.txt"
done
finish
