# The bad-image corpus: a scene using each file of images/ fails at
# the file name's position with "cannot use image 'NAME': WHAT" as
# images.txt states, status 1, no crash or sanitizer report, no output
# touched; rl-convert reading the file directly names the file.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
corpus="$RAYLAB_SOURCE_DIR/tests/corpus"
cd "$work"
printf 'an earlier picture\n' >out.tga
cp out.tga out.orig
# PNG entries need a RayLab built with libpng
printf 'P6 1 1 255\n\0\0\0' >probe.ppm
have_png=yes
"$RAYLAB_TOOLS_DIR/rl-convert" probe.ppm probe.png >/dev/null 2>&1 || have_png=no
count=0
tab=$(printf '\t')
while IFS="$tab" read -r file message; do
  case "$file" in '#'* | '') continue ;; esac
  case "$have_png:$file" in no:*.png)
    echo "note: $file skipped: this RayLab was built without libpng"
    continue ;;
  esac
  count=$((count + 1))
  cp "$corpus/images/$file" "$file"
  printf 'Sphere: texture: image: %s %s :end :end :end Light: :end\n' "${file##*.}" "$file" >scene.rl
  "$RAYLAB" -iscene.rl -oout.tga >out 2>err
  got=$?
  [ "$got" = 1 ] || fail "$file: exit status $got, expected 1: $(head -c 300 err)"
  grep -qF -- "scene.rl:1:29: error: cannot use image '$file': $message" err ||
    fail "$file: expected \"cannot use image '$file': $message\", got: $(head -c 300 err)"
  if grep -qE 'AddressSanitizer|LeakSanitizer|runtime error:' err; then
    fail "$file: sanitizer report: $(grep -m1 -E 'Sanitizer|runtime error' err)"
  fi
  cmp -s out.tga out.orig || fail "$file: the existing output was touched"
  "$RAYLAB_TOOLS_DIR/rl-convert" "$file" conv.ppm >out 2>err
  got=$?
  [ "$got" != 0 ] && grep -qF -- "$file" err || fail "$file: rl-convert did not refuse it naming the file: $(head -c 200 err)"
  if grep -qE 'AddressSanitizer|LeakSanitizer|runtime error:' err; then
    fail "$file: sanitizer report from rl-convert"
  fi
  rm -f "$file" conv.ppm
done <"$corpus/images.txt"
[ "$count" -ge 30 ] || fail "only $count corpus images"
finish
