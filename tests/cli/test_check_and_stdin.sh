# --check reads and prepares the scene (image maps opened), reports every
# warning and error as a render would, writes nothing, exits 0 or 1; -i-
# reads the scene from standard input, and its relative file names are
# found from the current folder (docs/output.md).
. "$(dirname "$0")/lib.sh"
cd "$work"
mkdir sub
cp "$scenes/doc/textures/myface.ppm" sub/map.ppm
printf 'Sphere: radius 2 :end\nLight: location 3 -8 4 :end\n' >good.rl
printf 'Sphere: radius 2\n  radius 3\n:end\nLight: :end\n' >warn.rl
printf 'Sphere:\n  raduis 2\n:end\nLight: :end\n' >bad.rl
printf 'Plane: texture: image: ppm nosuch.ppm :end :end :end\nLight: :end\n' >nomap.rl
printf 'Plane: texture: image: ppm sub/map.ppm :end :end :end\nLight: :end\n' >map.rl

listing() { ls -A | grep -v '^err$\|^out$' | tr '\n' ' '; }
before=$(listing)
expect_status 0 "$RAYLAB" --check -igood.rl --progress
[ ! -s "$work/err" ] && [ ! -s "$work/out" ] || fail "--check on a good scene said: $(cat "$work/err" "$work/out")"
expect_status 0 "$RAYLAB" --check -imap.rl -oout.tga -w20000 -h20000
[ ! -s "$work/err" ] || fail "--check on a scene with an image map said: $(cat "$work/err")"
expect_status 0 "$RAYLAB" --check -iwarn.rl
expect_stderr "warn.rl:2:3: warning: 'radius' is given more than once in this Sphere; the last one is used"
expect_status 1 "$RAYLAB" --check -ibad.rl
expect_stderr "bad.rl:2:3: error: unknown keyword 'raduis' in Sphere (did you mean 'radius'?)"
expect_status 1 "$RAYLAB" --check -inomap.rl
expect_stderr "nomap.rl:1:28: error: cannot use image 'nosuch.ppm'"
[ "$(listing)" = "$before" ] || fail "--check wrote something: $(listing)"
# the format's limits are checked with or without -o
expect_status 1 "$RAYLAB" --check -igood.rl -ftga -w70000 -h10
expect_stderr "raylab: error: a 70000 x 10 picture is too large for tga, which stores at most 65535 pixels a side"
# the output's checks run too, and -c makes no sense with it
expect_status 2 "$RAYLAB" --check -igood.rl -ogood.rl
expect_stderr "good.rl: error: this is the scene file good.rl"
expect_status 2 "$RAYLAB" --check -igood.rl -oout.tga -c
expect_stderr "--check writes nothing, so it cannot continue a render (-c)"

# -i-: the same picture as from the file; messages name <stdin>
expect_status 0 "$RAYLAB" -igood.rl -ofile.tga -w16 -h12
"$RAYLAB" -i- -ostdin.tga -w16 -h12 <good.rl 2>err || fail "-i- failed: $(cat err)"
cmp -s stdin.tga file.tga || fail "-i- renders differently from the file"
"$RAYLAB" -i- -o- -ftga -w16 -h12 <good.rl 2>err | cmp -s - file.tga || fail "-i- -o- differs from the file render"
"$RAYLAB" -i- --check <bad.rl 2>err
status=$?
[ "$status" = 1 ] || fail "-i- --check on a bad scene: exit status $status"
grep -qF "<stdin>:2:3: error: unknown keyword 'raduis'" err || fail "-i- error: $(cat err)"
# image maps: from the current folder (the scene has no folder of its own)
"$RAYLAB" -i- -ofrom-here.tga -w8 -h6 <map.rl 2>err || fail "-i- with sub/map.ppm from here: $(cat err)"
printf 'Plane: texture: image: ppm map.ppm :end :end :end\nLight: :end\n' >sub/beside.rl
expect_status 0 "$RAYLAB" -isub/beside.rl -obeside.tga -w8 -h6
"$RAYLAB" -i- -ostdin-beside.tga -w8 -h6 <sub/beside.rl 2>err && fail "-i-: map.ppm was found beside a scene that has no folder"
grep -qF "<stdin>:1:28: error: cannot use image 'map.ppm'" err || fail "-i- missing map: $(cat err)"
# standard input redirected from a file is that file: never the output
# (the ISO C platform layer cannot tell)
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  echo "SKIP (ISO C platform layer): standard input as the output"
  finish
fi
cp good.rl again.rl
"$RAYLAB" -i- -oagain.rl -ftga <again.rl 2>err
status=$?
[ "$status" = 2 ] || fail "-i- <again.rl -oagain.rl: exit status $status, expected 2"
grep -qF "again.rl: error: this is the scene file (standard input reads it): writing it would destroy the scene" err || fail "-i- identity: $(cat err)"
cmp -s again.rl good.rl || fail "the scene on standard input was overwritten"
finish
