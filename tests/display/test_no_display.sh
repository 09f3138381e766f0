#!/bin/sh
# Without a screen every window mode fails to open with one clear error
# line and exit status 2 from the driver (the renderer reports it the same
# way), and the null mode still works. No X server is needed.
#   test_no_display.sh DRIVER
driver=$1
failures=0
[ -x "$driver" ] || { echo "SKIP: no display_driver at '$driver'"; exit 77; }

# Sanitizer builds: SDL's known leak (lsan.supp).
LSAN_OPTIONS="suppressions=$RAYLAB_SOURCE_DIR/tests/display/lsan.supp:print_suppressions=0"
export LSAN_OPTIONS

without_display() {
    (
        unset DISPLAY WAYLAND_DISPLAY
        exec "$@"
    )
}

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# built MODE: raylab -l lists MODE, and not as "(not built: ...)".
built() {
    "$driver" --list | grep "^  $1 " | grep -qv "(not built"
}

# expect_failure NAME EXPECTED_STDERR COMMAND...: exit status 2, no stdout,
# exactly EXPECTED_STDERR on stderr.
expect_failure() {
    name=$1
    expected=$2
    shift 2
    out=$("$@" 2>/tmp/raylab-nodisplay.$$)
    status=$?
    err=$(cat /tmp/raylab-nodisplay.$$)
    rm -f /tmp/raylab-nodisplay.$$
    [ "$status" = 2 ] || fail "$name: exit status $status, expected 2"
    [ -z "$out" ] || fail "$name: printed '$out' on stdout"
    [ "$err" = "$expected" ] || fail "$name: stderr is '$err', expected '$expected'"
}

# The null display: opens, shows every row, never waits for a key.
out=$(without_display "$driver" 0 64 48 </dev/null)
[ "$out" = "open
shown
finished" ] || fail "null display said '$out'"

if built 1; then
    expect_failure "x11, DISPLAY unset" "raylab: error: cannot open X display: DISPLAY is not set" \
        without_display "$driver" --no-wait 1 64 48
    expect_failure "x11, no server" \
        "raylab: error: cannot open X display ':59999': is DISPLAY set and the X server running?" \
        env DISPLAY=:59999 "$driver" --no-wait 1 64 48
    expect_failure "x11, too wide" \
        "raylab: error: the x11 display cannot open a 40000x48 window (each side must be 1 to 32767)" \
        without_display "$driver" --no-wait 1 40000 48
else
    echo "note: mode 1 (x11) is not built; its cases are skipped"
fi

if built 2; then
    # SDL's own reason varies with its version; ours frames it.
    err=$(without_display env SDL_VIDEODRIVER=x11 "$driver" --no-wait 2 64 48 2>&1 >/dev/null)
    status=$?
    [ "$status" = 2 ] || fail "sdl, DISPLAY unset: exit status $status, expected 2"
    case $err in
    "raylab: error: cannot start SDL video: "*" (is DISPLAY or WAYLAND_DISPLAY set?)") ;;
    *) fail "sdl, DISPLAY unset: stderr is '$err'" ;;
    esac
    [ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || fail "sdl, DISPLAY unset: more than one line on stderr"
else
    echo "note: mode 2 (sdl) is not built; its cases are skipped"
fi

expect_failure "no such mode" "raylab: error: there is no display mode 7 (raylab -l lists the modes)" \
    "$driver" --no-wait 7 64 48

[ "$failures" = 0 ] || exit 1
echo "no-display cases passed"
