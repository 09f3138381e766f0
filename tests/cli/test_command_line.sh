# 3.2: flags with attached values in any order, overriding Globals; errors
# exit 2 with a message; -l, --help, --version.
. "$(dirname "$0")/lib.sh"
cd "$work"
demo="$scenes/demo1.rl"

expect_status 0 "$RAYLAB" --help
expect_stdout "usage: raylab -i<scene.rl>"
expect_status 0 "$RAYLAB" --version
expect_stdout "raylab "
expect_status 0 "$RAYLAB" -l
[ "$(wc -l <"$work/out")" = 4 ] || fail "-l printed $(wc -l <"$work/out") lines, expected a title and 3 modes"
expect_stdout 'Display modes (-d<mode> on the command line, `display <mode>` in globals):'
expect_stdout "  0 null  no display (the default)"
# the build says which windows it has (RAYLAB_BUILT_DISPLAYS, from CMake)
case " ${RAYLAB_BUILT_DISPLAYS-} " in
*" x11 "*) expect_stdout "  1 x11   a window on the X server named by \$DISPLAY (any key closes it)" ;;
*) expect_stdout "  1 x11   (not built: install libx11-dev and rebuild)" ;;
esac
case " ${RAYLAB_BUILT_DISPLAYS-} " in
*" sdl "*) expect_stdout "  2 sdl   a window through SDL2 (X11, Wayland, KMS ...; any key closes it)" ;;
*) expect_stdout "  2 sdl   (not built: install libsdl2-dev and rebuild)" ;;
esac

# overrides: -w -h change the picture size, -fppm the format
expect_status 0 "$RAYLAB" -w40 -fppm -oa.ppm -h30 -i"$demo"
head -c 15 a.ppm | grep -q "^P6" || fail "a.ppm is not P6"
[ "$(sed -n 2p a.ppm)" = "40 30" ] || fail "a.ppm size line '$(sed -n 2p a.ppm)', expected '40 30'"
# the extension chooses the format when neither -f nor `format` does
expect_status 0 "$RAYLAB" -i"$demo" -w8 -h6 -ob.ppm
[ "$(head -c 2 b.ppm)" = P6 ] || fail "b.ppm not chosen by its extension"
expect_status 0 "$RAYLAB" -i"$demo" -w8 -h6 -oc.img
[ "$(head -c 4 c.img)" = FORM ] || fail "c.img is not IFF, the default format"
# -fnone needs no output
expect_status 0 "$RAYLAB" -i"$demo" -w8 -h6 -fnone
# quickscan, trace, recursion, anti-aliasing flags are accepted
expect_status 0 "$RAYLAB" -i"$demo" -w8 -h6 -q -r1 -ar2 -at0.1 -aj0.5 -fnone
expect_status 0 "$RAYLAB" -i"$demo" -w8 -h6 -t -fnone
# ... and do what they say. stat KEY FLAGS...: KEY of --stats's JSON.
stat() {
  key=$1
  shift
  "$RAYLAB" "$@" --stats=stat.json >/dev/null 2>&1 || { fail "raylab $* failed"; return; }
  sed -n "s/^ *\"$key\": \([0-9][0-9]*\),*\$/\1/p" stat.json
}
expect_stat() { # KEY WANT FLAGS...
  key=$1 want=$2
  shift 2
  got=$(stat "$key" "$@")
  [ "$got" = "$want" ] || fail "$key is '$got' with $*, expected $want"
}
# -ar: 16 x 12 pixels, the grid of pixel corners (17 x 13) at level 1; at
# threshold 3 no corners differ by more (no subdivision), at 0 every square
# is subdivided to level 2's 2 x 2 (33 x 25 points) or level 4's 8 x 8
expect_stat camera_rays 192 -i"$demo" -w16 -h12 -fnone -ar0
expect_stat camera_rays 221 -i"$demo" -w16 -h12 -fnone -ar1
expect_stat camera_rays 221 -i"$demo" -w16 -h12 -fnone -ar2 -at3
expect_stat camera_rays 825 -i"$demo" -w16 -h12 -fnone -ar2 -at0
expect_stat camera_rays 12513 -i"$demo" -w16 -h12 -fnone -ar4 -at0
# -aj moves the samples: other bytes; the same jitter, the same bytes
expect_status 0 "$RAYLAB" -i"$demo" -w16 -h12 -ar2 -at0 -aj0 -oj0.ppm
expect_status 0 "$RAYLAB" -i"$demo" -w16 -h12 -ar2 -at0 -aj1 -oj1.ppm
expect_status 0 "$RAYLAB" -i"$demo" -w16 -h12 -ar2 -at0 -aj0.05 -oj05.ppm
expect_status 0 "$RAYLAB" -i"$demo" -w16 -h12 -ar2 -at0 -odefault.ppm
cmp -s j0.ppm j1.ppm && fail "-aj0 and -aj1 gave the same picture"
cmp -s j05.ppm default.ppm || fail "-aj0.05 is not the default jitter"
cmp -s j0.ppm j05.ppm && fail "-aj0 and -aj0.05 gave the same picture"
# -r, -q and -t on a glass plane before a mirror (cli.stats counts its rays)
cp "$RAYLAB_SOURCE_DIR/tests/cli/glass.rl" glass.rl
expect_stat reflected_rays 24 -iglass.rl -fnone
expect_stat reflected_rays 0 -iglass.rl -fnone -r1
expect_stat refracted_rays 0 -iglass.rl -fnone -r1
expect_stat reflected_rays 12 -iglass.rl -fnone -r2
expect_stat refracted_rays 12 -iglass.rl -fnone -r2
expect_stat shadow_rays 0 -iglass.rl -fnone -q
expect_stat reflected_rays 0 -iglass.rl -fnone -q
sed 's/recdepth 3/recdepth 3 quickscan/' glass.rl >quick.rl
expect_stat shadow_rays 0 -iquick.rl -fnone
expect_stat shadow_rays 24 -iquick.rl -fnone -t

# errors: status 2, a clear message
expect_status 2 "$RAYLAB"
expect_stderr "no scene given"
expect_status 2 "$RAYLAB" -i
expect_stderr "-i needs the scene file attached, e.g. -iscene.rl (or -i- for standard input)"
expect_status 2 "$RAYLAB" -i "$demo"
expect_stderr "needs its value attached with no space"
expect_status 2 "$RAYLAB" -i"$demo" -w320 -w640 -fnone
expect_stderr "-w is given more than once"
expect_status 2 "$RAYLAB" -i"$demo" -wabc -fnone
expect_stderr "-w takes a whole number, not 'abc'"
expect_status 2 "$RAYLAB" -i"$demo" -w0 -fnone
expect_stderr "-w must be between 1 and"
expect_status 2 "$RAYLAB" -i"$demo" -ar5 -fnone
expect_stderr "-ar must be between 0 and 4"
expect_status 2 "$RAYLAB" -i"$demo" -at-1 -fnone
expect_stderr "-at must be between 0 and 3"
expect_status 2 "$RAYLAB" -i"$demo" -fgif
expect_stderr "unknown format 'gif'"
expect_status 2 "$RAYLAB" -i"$demo" -x
expect_stderr "unknown flag '-x'"
expect_status 2 "$RAYLAB" -i"$demo" -q -t -fnone
expect_stderr "-q and -t"
expect_status 2 "$RAYLAB" -i"$demo" -qx -fnone
expect_stderr "-q takes no value"
expect_status 2 "$RAYLAB" -i"$demo" stray
expect_stderr "unexpected argument 'stray'"
expect_status 2 "$RAYLAB" -i"$demo"
expect_stderr "no output file"
expect_status 2 "$RAYLAB" -i"$demo" -d999 -fnone
expect_stderr "there is no display mode 999 (raylab -l lists the modes)"
expect_status 2 "$RAYLAB" -i"$demo" --rows=5:2 -fnone
expect_stderr "--rows=5:2 is empty"
expect_status 2 "$RAYLAB" -i"$demo" --rows=0:241 -fnone
expect_stderr "goes past the picture's 240 rows"
# -h alone and -help are asking for help; each flag without its value
# shows an example of its own
expect_status 2 "$RAYLAB" -h
expect_stderr "raylab: error: -h needs the picture height attached, e.g. -h240; for help, use --help"
expect_status 2 "$RAYLAB" -help
expect_stderr "raylab: error: unknown flag '-help': use --help"
expect_status 2 "$RAYLAB" -h 240 -i"$demo"
expect_stderr "-h needs its value attached with no space, e.g. -h240 (3.2); for help, use --help"
for pair in "-o:the output file attached, e.g. -oout.tga (or -o- for standard output)" "-f:the format attached, e.g. -ftga" \
  "-w:the picture width attached, e.g. -w320" "-d:the display mode attached, e.g. -d1" \
  "-r:the recursion depth attached, e.g. -r5" "-ar:the anti-aliasing level attached, e.g. -ar2" \
  "-at:the anti-aliasing threshold attached, e.g. -at0.1" "-aj:the anti-aliasing jitter attached, e.g. -aj0.5"; do
  expect_status 2 "$RAYLAB" -i"$demo" ${pair%%:*}
  expect_stderr "raylab: error: ${pair%%:*} needs ${pair#*:}"
done
expect_status 2 "$RAYLAB" -i"$demo" --rows
expect_stderr "--rows needs a value after '=', e.g. --rows=0:120"
expect_status 0 "$RAYLAB" --help
expect_stdout "--check      read and prepare the scene"
# every flag at most once (docs/limits.md), the switches too
for pair in "--quiet --quiet:--progress and --quiet may be given once, and not both" \
  "--progress --quiet:--progress and --quiet may be given once, and not both" \
  "--stats --stats:--stats is given more than once" "--no-wait --no-wait:--no-wait is given more than once" \
  "--stats=a.json --stats=b.json:--stats=FILE is given more than once" "-l -l:-l is given more than once" \
  "--weight-cutoff=0.1 --weight-cutoff=0.2:--weight-cutoff is given more than once"; do
  expect_status 2 "$RAYLAB" -i"$demo" -fnone ${pair%%:*}
  expect_stderr "${pair#*:}"
done
# --quiet hides the progress line and the statistics a terminal would get;
# --stats asks for them outright, and wins
expect_status 0 "$RAYLAB" -i"$demo" -w8 -h6 -fnone --stats --quiet
expect_stderr "camera rays                 48  (1.00 per pixel)"
grep -q "row " "$work/err" && fail "--quiet showed the progress line"
# sizes a format cannot store are refused before rendering (TGA, IFF: 65535)
expect_status 1 "$RAYLAB" -i"$demo" -w70000 -h1 -obig.tga
expect_stderr "too large for tga"
[ ! -e big.tga ] || fail "big.tga was written"
finish
