# Bad scenes: file:line:column, status 1, and an existing output file is left
# exactly as it was (and no temporary file is left beside it).
. "$(dirname "$0")/lib.sh"
cd "$work"
printf 'precious bytes\n' >keep.tga
cp keep.tga expected.tga
printf 'Sphere:\n  raduis 2\n:end\nLight: :end\n' >bad.rl
expect_status 1 "$RAYLAB" -ibad.rl -okeep.tga
expect_stderr "bad.rl:2:3: error: unknown keyword 'raduis' in Sphere (did you mean 'radius'?)"
cmp -s keep.tga expected.tga || fail "keep.tga changed"
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "a temporary file was left: $(ls -A)"
expect_status 1 "$RAYLAB" -inosuch.rl -okeep.tga
expect_stderr "nosuch.rl: error: cannot open the scene file"
cmp -s keep.tga expected.tga || fail "keep.tga changed"
printf 'Sphere: radius -1 :end Light: :end' >neg.rl
expect_status 1 "$RAYLAB" -ineg.rl -okeep.tga
expect_stderr "neg.rl:1:16: error: the sphere's radius must be greater than 0, not -1"
# an output directory that does not exist is an error before rendering
expect_status 1 "$RAYLAB" -i"$scenes/demo1.rl" -onodir/x.tga
expect_stderr "cannot create the output file"
# the output is a directory: said before rendering (the ISO C platform
# layer cannot tell a directory, but cannot open it for update either)
mkdir adir
expect_status 1 "$RAYLAB" -i"$scenes/demo1.rl" -oadir
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  expect_stderr "adir: error: cannot create the output file"
  [ "$(ls -A | grep -c raylab-)" = 0 ] || fail "a temporary file was left: $(ls -A | grep raylab-)"
else
  expect_stderr "adir: error: the output is a directory"
fi
[ -d adir ] && [ -z "$(ls -A adir)" ] || fail "the directory adir changed"
# a display the scene's Globals ask for but this build lacks: a warning,
# and the picture is rendered (-d999 on the command line is an error)
printf 'Globals: display 999 :end\nSphere: radius 1 :end\nLight: :end\n' >nodisplay.rl
rm -f keep.tga
expect_status 0 "$RAYLAB" -inodisplay.rl -okeep.tga -w8 -h6
expect_stderr "nodisplay.rl:1:18: warning: there is no display mode 999 (raylab -l lists the modes); rendering without the display"
[ -s keep.tga ] || fail "display 999 in Globals: no picture was written"
finish
