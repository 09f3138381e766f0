# Our PNG (when built with libpng) against netpbm's and pngcheck: our files
# through pngcheck and pngtopnm; interlaced, palette, grey, 16-bit and alpha
# files made by pnmtopng and convert read by us.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need pnmtopng pngtopnm convert ppmtopgm pgmtoppm pngcheck
"$PATTERN" src.ppm 3 2
if ! "$TOOLS/rl-convert" src.ppm probe.png 2>err.txt; then
    grep -q "libpng-dev" err.txt || fail "PNG refused without saying why: $(cat err.txt)"
    echo "SKIP: this RayLab was built without libpng" >&2
    exit 77
fi

for size in $SIZES; do
    w=${size%x*} h=${size#*x}
    "$PATTERN" src.ppm "$w" "$h" || fail "rl-testpattern $size"
    "$TOOLS/rl-convert" src.ppm ours.png || fail "rl-convert to PNG ($size)"
    pngcheck -q ours.png >/dev/null || fail "pngcheck: $(pngcheck ours.png)"
    pngtopnm ours.png >netpbm.ppm 2>/dev/null || fail "pngtopnm refused our $size PNG"
    same_bytes src.ppm netpbm.ppm "our PNG $size through pngtopnm"

    pnmtopng -interlace src.ppm >interlaced.png 2>/dev/null || fail "pnmtopng -interlace"
    "$TOOLS/rl-convert" interlaced.png back.ppm || fail "reading an interlaced PNG ($size)"
    same_bytes src.ppm back.ppm "interlaced PNG $size"

    "$PATTERN" map.ppm "$w" "$h" 16
    # pnmtopng writes a palette PNG by itself for 256 colours or fewer; the
    # IHDR's colour type (byte 25) says it did (3).
    pnmtopng map.ppm >palette.png 2>/dev/null || fail "pnmtopng ($size, 16 colours)"
    [ "$(od -An -tu1 -j 25 -N 1 palette.png | tr -d ' ')" = 3 ] || fail "pnmtopng did not write a palette PNG ($size)"
    "$TOOLS/rl-convert" palette.png back.ppm || fail "reading a palette PNG ($size)"
    same_bytes map.ppm back.ppm "palette PNG $size"

    convert src.ppm -depth 16 deep.png || fail "convert to 16-bit PNG"
    "$TOOLS/rl-convert" deep.png back.ppm || fail "reading a 16-bit PNG ($size)"
    same_bytes src.ppm back.ppm "16-bit PNG $size"

    # Alpha is dropped: RGBA (colour type 6), and whatever convert picks
    # for TrueColorAlpha (often a palette with a tRNS chunk).
    for kind in "-define png:color-type=6" "-type TrueColorAlpha"; do
        # shellcheck disable=SC2086
        convert src.ppm -alpha set -channel A -evaluate set 50% +channel $kind alpha.png ||
            fail "convert to a PNG with alpha ($kind)"
        "$TOOLS/rl-convert" alpha.png back.ppm || fail "reading a PNG with alpha ($size, $kind)"
        same_bytes src.ppm back.ppm "PNG with alpha $size ($kind)"
    done

    ppmtopgm src.ppm >grey.pgm && pnmtopng grey.pgm >grey.png 2>/dev/null || fail "grey PNG"
    pgmtoppm '#ffffff' grey.pgm >grey.ppm 2>/dev/null || fail "pgmtoppm"
    "$TOOLS/rl-convert" grey.png back.ppm || fail "reading a grey PNG ($size)"
    same_bytes grey.ppm back.ppm "grey PNG $size"
    convert grey.pgm -alpha set -channel A -evaluate set 50% +channel -define png:color-type=4 greyalpha.png ||
        fail "convert to grey and alpha PNG"
    "$TOOLS/rl-convert" greyalpha.png back.ppm || fail "reading a grey and alpha PNG ($size)"
    same_bytes grey.ppm back.ppm "grey and alpha PNG $size"
done
echo "codecs_png: all sizes pass"
