#!/bin/sh
# docs/display.md:
# Raylab -d1 under Xvfb: the X11 window shows the picture raylab
# writes, pixel for pixel, and waits for a key before raylab exits.
#   test_raylab_x11.sh SEND_EVENT
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
send_event=$1
skip() {
  echo "SKIP: $*"
  exit 77
}
"$RAYLAB" -l | grep -q "^  1 x11" || skip "the x11 display is not built (libx11-dev)"
"$RAYLAB" -l | grep "^  1 x11" | grep -q "not built" && skip "the x11 display is not built (libx11-dev)"
[ -x "$send_event" ] || skip "x11_send_event is not built"
for tool in Xvfb xdotool xwd xwdtopnm; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool is missing (Debian: xvfb, xdotool, x11-apps, netpbm)"
done
cd "$work"
mkfifo displayfd
Xvfb -displayfd 5 -screen 0 320x240x24 -nolisten tcp 5>displayfd >xvfb.log 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
read -r number <displayfd
[ -n "$number" ] || skip "Xvfb did not start: $(cat xvfb.log)"
DISPLAY=:$number
export DISPLAY

# The waits below are hang guards (5 and 2 minutes, times the time scale),
# not timings (docs/testing.md, "Speed: tests never depend on it").
cp "$scenes/demo1.rl" demo.rl
"$RAYLAB" -idemo.rl -oshown.ppm -w64 -h48 -d1 >raylab.out 2>raylab.err &
pid=$!
i=0
while [ ! -f shown.ppm ] && [ $i -lt $((6000 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
[ -f shown.ppm ] || fail "raylab did not write shown.ppm: $(cat raylab.err)"
window=$(xdotool search --name '^RayLab: demo.rl$' 2>/dev/null | head -n 1)
[ -n "$window" ] || fail "no window titled 'RayLab: demo.rl'"
if [ -n "$window" ]; then
  xwd -silent -id "$window" | xwdtopnm >captured.ppm 2>/dev/null
  "$RAYLAB_TOOLS_DIR/rl-imgdiff" shown.ppm captured.ppm --max-level 0 --max-fraction 0 ||
    fail "the window does not show the picture raylab wrote"
  # raylab waits for a key once the picture is done
  kill -0 $pid 2>/dev/null || fail "raylab exited without waiting for a key"
  "$send_event" key "$window" q || fail "cannot send a key"
fi
i=0
while kill -0 $pid 2>/dev/null && [ $i -lt $((2400 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
if kill -0 $pid 2>/dev/null; then
  kill $pid
  fail "raylab did not exit after the key"
fi
wait $pid
status=$?
[ "$status" = 0 ] || fail "raylab exited with $status: $(cat raylab.err)"

# --no-wait: the window closes by itself when the render is done
expect_status 0 "$RAYLAB" -idemo.rl -oagain.ppm -w64 -h48 -d1 --no-wait
cmp -s shown.ppm again.ppm || fail "the display changed the picture"
# -d1 without an X server is an error; `display 1` in a scene only a warning
DISPLAY= expect_status 1 "$RAYLAB" -idemo.rl -onope.ppm -w8 -h6 -d1
expect_stderr "raylab: error: cannot open X display"
[ ! -e nope.ppm ] || fail "nope.ppm was written although the display failed"
printf 'Globals: display 1 :end\n' >withdisplay.rl
cat demo.rl >>withdisplay.rl
DISPLAY= expect_status 0 "$RAYLAB" -iwithdisplay.rl -oyes.ppm -w8 -h6
expect_stderr "warning: cannot open X display"
finish
