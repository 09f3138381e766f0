#!/bin/sh
# Every pattern of 4.4.3 has a scene in scenes/patterns/, and each of them and
# scenes/mandel.rl parses and renders (tiny, no output file).
[ -x "$RAYLAB" ] || exit 77
status=0
for name in checker circles rings spots gradient squares marble softmarble blurb mandel wood angular none; do
    scene="$RAYLAB_SOURCE_DIR/scenes/patterns/$name.rl"
    if [ ! -f "$scene" ]; then
        echo "missing $scene"
        status=1
        continue
    fi
    grep -qiE "pattern[[:space:]]+$name([[:space:]]|\$)" "$scene" || { echo "$scene does not use pattern $name"; status=1; }
done
for scene in "$RAYLAB_SOURCE_DIR"/scenes/patterns/*.rl "$RAYLAB_SOURCE_DIR/scenes/mandel.rl"; do
    if ! "$RAYLAB" "-i$scene" -fnone -w16 -h12 >/dev/null 2>"${TMPDIR:-/tmp}/raylab_pattern_scene.$$"; then
        echo "$scene failed:"
        cat "${TMPDIR:-/tmp}/raylab_pattern_scene.$$"
        status=1
    fi
done
rm -f "${TMPDIR:-/tmp}/raylab_pattern_scene.$$"
exit $status
