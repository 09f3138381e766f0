#!/bin/sh
# Live display test under Xvfb (docs/display.md, "How the Xvfb tests work").
#   test_x11_display.sh MODE DRIVER SEND_EVENT IO_EXIT_HANDLER
# MODE 1 is the X11 display, 2 the SDL one (through SDL's x11 driver).
# DRIVER is display_driver; SEND_EVENT is x11_send_event (sends a key or the
# window manager's close button and returns once the server has processed
# it); IO_EXIT_HANDLER is 1 when libX11 lets the x11 display survive a
# killed connection.
#
# display_driver reports each step on a line ("open", "paused N", "shown",
# "finished") only once the step is complete and synced with the server, and
# waits for a line from us at the pause: the captures below need no sleeps.
# The one poll is for the repaint after the window is re-mapped, which the
# driver answers asynchronously (it is waiting for a key then).

mode=$1
driver=$2
send_event=$3
io_exit_handler=$4

skip() {
    echo "SKIP: $*"
    exit 77
}

[ -x "$driver" ] || skip "no display_driver at '$driver'"
[ -x "$send_event" ] || skip "x11_send_event is not built (it needs libX11: libx11-dev)"
"$driver" --list | grep "^  $mode " | grep -qv "(not built" || skip "display mode $mode is not built"
for tool in Xvfb xdotool xwininfo; do
    command -v "$tool" >/dev/null 2>&1 || skip "$tool is missing (Debian: xvfb, xdotool, x11-utils)"
done
if [ "$mode" = 1 ]; then
    for tool in xwd xwdtopnm; do
        command -v "$tool" >/dev/null 2>&1 || skip "$tool is missing (Debian: x11-apps, netpbm)"
    done
else
    # SDL picks a DirectColor visual when there is one, which xwdtopnm
    # decodes wrongly; ImageMagick's import reads it right.
    command -v import >/dev/null 2>&1 || skip "import is missing (Debian: imagemagick)"
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/raylab-display.XXXXXX") || exit 1
xvfb_pid=
driver_pid=
failures=0
# timeout ends a step that hangs, so that a failing test ends with a message.
# They are hang guards, far above what a step takes on a loaded or emulated
# machine (docs/testing.md, "Speed: tests never depend on it").
scale=${RAYLAB_TEST_TIME_SCALE:-1}
timeout=
step=
if command -v timeout >/dev/null 2>&1; then
    timeout="timeout $((600 * scale))"
    step="timeout $((120 * scale))"
fi

stop_driver() {
    exec 3>&- 4<&-
    [ -n "$driver_pid" ] && kill "$driver_pid" 2>/dev/null
    [ -n "$driver_pid" ] && wait "$driver_pid" 2>/dev/null
    driver_pid=
}

stop_xvfb() {
    [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
    xvfb_pid=
}

cleanup() {
    stop_driver
    stop_xvfb
    if [ "$failures" = 0 ]; then rm -rf "$work"; else echo "pictures and logs kept in $work"; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}

# start_xvfb DEPTH: a server on a free display number; Xvfb picks the number
# and writes it to -displayfd once it accepts connections. -bs: no backing
# store, so a re-mapped window is blank until the display repaints it.
start_xvfb() {
    stop_xvfb
    rm -f "$work/displayfd"
    mkfifo "$work/displayfd" || exit 1
    Xvfb -displayfd 5 -screen 0 "320x240x$1" -nolisten tcp -bs 5>"$work/displayfd" \
        >"$work/xvfb.log" 2>&1 &
    xvfb_pid=$!
    number=
    read -r number <"$work/displayfd"
    if [ -z "$number" ]; then
        cat "$work/xvfb.log"
        skip "Xvfb did not start at depth $1"
    fi
    DISPLAY=:$number
    export DISPLAY
}

# start_driver ARGS...: runs the driver with fd 3 writing to its stdin and
# fd 4 reading its stdout. timeout ends a driver that hangs, so that a
# failing test ends too.
start_driver() {
    rm -f "$work/to" "$work/from"
    mkfifo "$work/to" "$work/from" || exit 1
    SDL_VIDEODRIVER=x11 LSAN_OPTIONS="suppressions=$RAYLAB_SOURCE_DIR/tests/display/lsan.supp:print_suppressions=0" \
        $timeout "$driver" "$@" <"$work/to" >"$work/from" 2>"$work/driver.err" &
    driver_pid=$!
    exec 3>"$work/to" 4<"$work/from"
}

# expect LINE: the driver's next line must be LINE.
expect() {
    line=
    if ! read -r line <&4; then
        fail "$case: the driver stopped before saying '$1'; its stderr:"
        cat "$work/driver.err"
        return 1
    fi
    [ "$line" = "$1" ] || { fail "$case: the driver said '$line', expected '$1'"; return 1; }
}

# driver_exit_status: waits for the driver (it must end on its own).
driver_exit_status() {
    exec 3>&- 4<&-
    wait "$driver_pid"
    status=$?
    driver_pid=
    return "$status"
}

find_window() {
    window=$($step xdotool search --name "^RayLab: $1\$" 2>/dev/null | head -n 1)
    [ -n "$window" ] || fail "$case: no window titled 'RayLab: $1'"
}

capture() {
    if [ "$mode" = 1 ]; then
        $step xwd -silent -id "$window" | xwdtopnm >"$1" 2>/dev/null
    else
        $step import -window "$window" -depth 8 "ppm:$1" 2>/dev/null
    fi
}

# compare_window EXPECTED NAME: the window shows exactly EXPECTED.
compare_window() {
    capture "$work/$case-$2"
    cmp -s "$work/$case-$2" "$work/$1" || fail "$case: the window ($case-$2) differs from $1"
}

# For a failure report: every window on the server and the state of ours.
show_windows() {
    $step xwininfo -root -tree 2>&1 | grep -v '^ *$'
    $step xwininfo -id "$window" 2>&1 | grep -E 'Map State|Visual Class|Depth'
}

press_key() {
    $step "$send_event" key "$window" "$1" || fail "$case: cannot send key '$1'"
}

# ---- render, pause half-way, finish, wait for a key ----
run_render_case() {
    case=render-$1
    title="display test $mode $case"
    start_driver --title "$title" --expect-dir "$work" --pause-after 24 $2 "$mode" 64 48
    expect open || return
    find_window "$title"
    expect "paused 24" || return
    compare_window partial.ppm half.ppm
    # A key pressed while rendering is not the answer to finish's wait.
    press_key x
    echo go >&3
    expect shown || return
    compare_window full.ppm full.ppm
    # Covered and uncovered: without backing store the window is blank
    # until the display repaints it from its copy of the rows.
    $step xdotool windowunmap --sync "$window" >/dev/null 2>&1 || {
        fail "$case: xdotool windowunmap $window failed"
        show_windows
    }
    $step xdotool windowmap --sync "$window" >/dev/null 2>&1 || {
        fail "$case: xdotool windowmap $window failed"
        show_windows
        return
    }
    # Polled (a hang guard of a minute or more): nothing tells us when the
    # driver has seen the Expose.
    tries=0
    until capture "$work/$case-remapped.ppm" && cmp -s "$work/$case-remapped.ppm" "$work/full.ppm"; do
        tries=$((tries + 1))
        if [ "$tries" -gt $((600 * scale)) ] || ! xwininfo -id "$window" >/dev/null 2>&1; then
            fail "$case: the window did not repaint after being re-mapped"
            break
        fi
        sleep 0.1
    done
    # Still waiting for a key after the one pressed mid-render?
    xwininfo -id "$window" >/dev/null 2>&1 || fail "$case: the window closed before any key was pressed"
    press_key q
    expect finished || return
    driver_exit_status || fail "$case: the driver exited with status $status"
    xwininfo -id "$window" >/dev/null 2>&1 && fail "$case: the window is still there after close"
    [ -s "$work/driver.err" ] && { fail "$case: the driver wrote to stderr:"; cat "$work/driver.err"; }
}

# ---- the window goes away: mid-render the rest is ignored and finish does
# not wait; while finish waits, it ends the wait like a key ----
# run_close_case NAME ACTION WHEN: ACTION closes the window during the pause
# (WHEN=render) or once everything is shown (WHEN=wait).
run_close_case() {
    case=close-$1-$3
    title="display test $mode $case"
    start_driver --title "$title" --pause-after 24 "$mode" 64 48
    expect open || return
    find_window "$title"
    expect "paused 24" || return
    [ "$3" = render ] && { $step $2 "$window" >/dev/null 2>&1 || fail "$case: '$2' failed"; }
    echo go >&3
    expect shown || return
    [ "$3" = wait ] && { $step $2 "$window" >/dev/null 2>&1 || fail "$case: '$2' failed"; }
    expect finished || return
    driver_exit_status || fail "$case: the driver exited with status $status"
}

# run_close_cases NAME ACTION: both moments.
run_close_cases() {
    run_close_case "$1" "$2" render
    run_close_case "$1" "$2" wait
}

start_xvfb 24
run_render_case depth24 ""
run_close_cases wm-delete "$send_event delete"
if [ "$mode" = 1 ]; then
    # Destroyed by another client: quietly ignored.
    for when in render wait; do
        run_close_case destroyed "xdotool windowclose" "$when"
        [ -s "$work/driver.err" ] && { fail "$case: the driver wrote to stderr:"; cat "$work/driver.err"; }
    done
    # The connection killed (xkill): a warning, then the render goes on.
    if [ "$io_exit_handler" = 1 ]; then
        for when in render wait; do
            run_close_case killed "xdotool windowkill" "$when"
            grep -q "^raylab: warning: lost the connection to X display ':$number'" "$work/driver.err" ||
                fail "$case: no warning about the lost connection"
        done
    fi
fi

if [ "$mode" = 1 ]; then
    # A 16-bit TrueColor screen (5-6-5), and an 8-bit one where Xvfb's
    # TrueColor visual (not the default) is 3-3-2: the display converts.
    # (SDL picks a DirectColor visual there and its colours depend on the
    # colormap SDL fills; that is SDL's business, not tested.)
    start_xvfb 16
    run_render_case depth16 "--levels 5 6 5"
    start_xvfb 8
    run_render_case depth8 "--levels 3 3 2"
fi

[ "$failures" = 0 ] || exit 1
echo "display mode $mode: all cases passed"
