# Our PNG (when built with libpng) against netpbm's and pngcheck: our files
# through pngcheck and pngtopnm; interlaced, palette, grey, 16-bit and alpha
# files made by pnmtopng and convert read by us; then every colour type at
# every bit depth PNG allows, read by us exactly as pngtopnm reads it.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need pnmtopng pngtopnm convert ppmtopgm pgmtoppm pamdepth ppmtoppm pngcheck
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
# ihdr PNG DEPTH TYPE WHAT: the encoder wrote the bit depth and colour type
# asked for (IHDR bytes 24 and 25).
ihdr() {
    [ "$(od -A n -t u1 -j 24 -N 2 "$1" | tr -s ' ' | sed 's/^ //')" = "$2 $3" ] ||
        fail "$4: IHDR says depth and colour type $(od -A n -t u1 -j 24 -N 2 "$1"), not $2 $3"
}

# matrix PNG WHAT: we read it as pngtopnm does (alpha ignored), as 8-bit P6.
matrix() {
    pngtopnm "$1" 2>/dev/null | pamdepth 255 2>/dev/null | ppmtoppm >ref.ppm 2>/dev/null || fail "pngtopnm refused $2"
    "$TOOLS/rl-convert" "$1" back.ppm || fail "reading $2"
    same_bytes ref.ppm back.ppm "$2 (ours against pngtopnm)"
}

# Every colour type and bit depth of the PNG specification (11.2.2).
for size in 1x1 17x4 129x3; do
    w=${size%x*} h=${size#*x}
    "$PATTERN" src.ppm "$w" "$h" || fail "rl-testpattern $size"
    for spec in "0 1" "0 2" "0 4" "0 8" "0 16" "2 8" "2 16" "3 8" "4 8" "4 16" "6 8" "6 16"; do
        type=${spec% *} depth=${spec#* } extra=""
        case $type in 0 | 4) extra="-colorspace Gray" ;; esac
        case $type in 4 | 6) extra="$extra -alpha set -channel A -evaluate set 50% +channel" ;; esac
        picture=src.ppm
        if [ "$type" = 3 ]; then
            "$PATTERN" map.ppm "$w" "$h" 16 && picture=map.ppm
        fi
        # shellcheck disable=SC2086
        convert "$picture" $extra -define png:bit-depth="$depth" -define png:color-type="$type" m.png ||
            fail "convert to colour type $type, depth $depth ($size)"
        # ImageMagick stores a picture of one grey level at a lower depth
        [ "$size" = 1x1 ] || ihdr m.png "$depth" "$type" "convert colour type $type depth $depth $size"
        matrix m.png "colour type $type, depth $depth, $size"
        [ "$type" = 3 ] && same_bytes map.ppm back.ppm "palette PNG depth $depth $size"
    done
    # Palettes of 2, 4 and 16 colours: pnmtopng stores them at depths 1, 2, 4.
    for colours in 2 4 16; do
        "$PATTERN" map.ppm "$w" "$h" "$colours"
        pnmtopng map.ppm >m.png 2>/dev/null || fail "pnmtopng ($colours colours)"
        case $colours in 2) depth=1 ;; 4) depth=2 ;; *) depth=4 ;; esac
        [ "$size" = 1x1 ] || ihdr m.png "$depth" 3 "pnmtopng $colours colours $size"
        matrix m.png "palette of $colours colours, $size"
        same_bytes map.ppm back.ppm "palette PNG of $colours colours $size"
    done
done
echo "codecs_png: all sizes pass"
