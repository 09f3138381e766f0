# Shared by the image shell tests (POSIX sh; sourced). Provides:
#   $TOOLS, $PATTERN (rl-testpattern), $WORK (a scratch directory, removed
#   on exit), need TOOL... (exit 77 when one is missing), fail MESSAGE,
#   same_bytes A B WHAT, same_pixels A B WHAT (through rl-imgdiff, exact).
TOOLS=${RAYLAB_TOOLS_DIR:?RAYLAB_TOOLS_DIR is not set}
PATTERN=${RAYLAB_TEST_PATTERN:?RAYLAB_TEST_PATTERN must name rl-testpattern}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/raylab-image.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

need() {
    for tool in "$@"; do
        if ! command -v "$tool" >/dev/null 2>&1; then
            echo "SKIP: '$tool' is not installed" >&2
            exit 77
        fi
    done
}

same_bytes() {
    cmp "$1" "$2" >/dev/null || fail "$3: $1 and $2 differ"
}

same_pixels() {
    "$TOOLS/rl-imgdiff" "$1" "$2" --max-level 0 --max-fraction 0 >/dev/null || fail "$3: $1 and $2 differ in pixels"
}

for tool in rl-convert rl-imgdiff rl-join; do
    [ -x "$TOOLS/$tool" ] || fail "$TOOLS/$tool was not built"
done
[ -x "$PATTERN" ] || fail "$PATTERN was not built"

# The sizes every codec test goes through (odd widths cross the 16-pixel
# words of ILBM and the 128-byte runs of ByteRun1).
SIZES="1x1 2x3 15x2 16x5 17x4 127x3 128x2 129x3 300x7"
