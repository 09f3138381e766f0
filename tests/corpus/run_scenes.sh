# docs/testing.md:
# The bad-scene corpus: every file in scenes/ gets the message
# scenes.txt states, at its line and column, status 1, no crash, no
# sanitizer report, and an existing output file is left untouched.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
corpus="$RAYLAB_SOURCE_DIR/tests/corpus"
cd "$work"
printf 'an earlier picture\n' >out.tga
cp out.tga out.orig
count=0
tab=$(printf '\t')
while IFS="$tab" read -r file status where message; do
  case "$file" in '#'* | '') continue ;; esac
  count=$((count + 1))
  cp "$corpus/scenes/$file" "$file"
  "$RAYLAB" -i"$file" -oout.tga >out 2>err
  got=$?
  [ "$got" = "$status" ] || fail "$file: exit status $got, expected $status: $(head -c 300 err)"
  grep -qF -- "$file:$where: error: " err && grep -qF -- "$message" err ||
    fail "$file: expected '$file:$where: error: ...$message...', got: $(head -c 300 err)"
  if grep -qE 'AddressSanitizer|LeakSanitizer|runtime error:' err; then
    fail "$file: sanitizer report: $(grep -m1 -E 'Sanitizer|runtime error' err)"
  fi
  cmp -s out.tga out.orig || fail "$file: the existing output was touched"
  rm -f "$file"
done <"$corpus/scenes.txt"
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "temporary files left: $(ls -A | grep raylab-)"
[ "$count" -ge 60 ] || fail "only $count corpus scenes"
finish
