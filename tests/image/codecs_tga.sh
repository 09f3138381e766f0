# Our TGA against netpbm's and ImageMagick's: our files through tgatoppm and
# convert; every kind the encoders write (true colour 16, 24 and 32 bits,
# colour-mapped, grey; uncompressed and run-length; either origin) read by
# us exactly as tgatoppm reads them, and losslessly where the kind is.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need tgatoppm ppmtotga convert ppmtopgm pamdepth

# reference TGA OUT: tgatoppm's reading, as 8-bit P6 (16-bit files come out
# at maxval 31; pamdepth rounds them as we do).
reference() {
    tgatoppm "$1" 2>/dev/null | pamdepth 255 2>/dev/null >"$2" || fail "tgatoppm refused $1"
}

# check TGA WHAT [LOSSLESS_SOURCE]: we read TGA as tgatoppm does (and as the
# source it was made from, when the kind loses nothing).
check() {
    reference "$1" ref.ppm
    "$TOOLS/rl-convert" "$1" back.ppm || fail "reading $2"
    same_bytes ref.ppm back.ppm "$2 (ours against tgatoppm)"
    [ $# -lt 3 ] || same_bytes "$3" back.ppm "$2 (against its source)"
}

# header TGA OFFSET WANT WHAT: the encoder wrote the kind asked for.
header() {
    [ "$(od -A n -t u1 -j "$2" -N 1 "$1" | tr -d ' ')" = "$3" ] || fail "$4: header byte $2 is not $3"
}

for size in $SIZES; do
    w=${size%x*} h=${size#*x}
    "$PATTERN" src.ppm "$w" "$h" || fail "rl-testpattern $size"
    "$PATTERN" map.ppm "$w" "$h" 16 || fail "rl-testpattern $size 16"
    "$TOOLS/rl-convert" src.ppm ours.tga || fail "rl-convert to TGA ($size)"
    tgatoppm ours.tga >netpbm.ppm 2>/dev/null || fail "tgatoppm refused our $size TGA"
    same_bytes src.ppm netpbm.ppm "our TGA $size through tgatoppm"
    convert ours.tga -strip -depth 8 ppm:- >magick.ppm || fail "convert refused our $size TGA"
    same_bytes src.ppm magick.ppm "our TGA $size through convert"

    # netpbm: uncompressed and run-length true colour, colour-mapped, grey.
    ppmtotga -rgb -norle src.ppm >t.tga 2>/dev/null && header t.tga 2 2 "ppmtotga -rgb -norle"
    check t.tga "ppmtotga -rgb -norle $size" src.ppm
    ppmtotga -rgb src.ppm >t.tga 2>/dev/null && header t.tga 2 10 "ppmtotga -rgb"
    check t.tga "ppmtotga -rgb (run-length) $size" src.ppm
    ppmtotga -cmap map.ppm >t.tga 2>/dev/null && header t.tga 2 9 "ppmtotga -cmap"
    check t.tga "ppmtotga -cmap (run-length) $size" map.ppm
    ppmtotga -cmap -norle map.ppm >t.tga 2>/dev/null && header t.tga 2 1 "ppmtotga -cmap -norle"
    check t.tga "ppmtotga -cmap -norle $size" map.ppm
    # (-mono takes a grey picture; given colour it keeps the red channel)
    ppmtopgm src.ppm >grey.pgm && ppmtoppm <grey.pgm >grey.ppm 2>/dev/null || fail "ppmtopgm ($size)"
    ppmtotga -mono grey.pgm >t.tga 2>/dev/null && header t.tga 2 11 "ppmtotga -mono"
    check t.tga "ppmtotga -mono (run-length) $size" grey.ppm
    ppmtotga -mono -norle grey.pgm >t.tga 2>/dev/null && header t.tga 2 3 "ppmtotga -mono -norle"
    check t.tga "ppmtotga -mono -norle $size" grey.ppm

    # ImageMagick 6 treats the TGA origin as metadata and writes rows in
    # memory order: -orient TopLeft says so truly; -flip -orient BottomLeft
    # stores the rows bottom first. (Three sizes: one pixel, packets of 128
    # crossing a row's end, rows of several packets.)
    case $size in 1x1 | 129x3 | 300x7) ;; *) continue ;; esac
    for origin in "-orient TopLeft" "-flip -orient BottomLeft"; do
        for kind in "-compress RLE" "-type TrueColorAlpha -compress RLE" "-depth 5" "-depth 5 -compress RLE" \
            "-type Grayscale" "-type Grayscale -compress RLE"; do
            # shellcheck disable=SC2086
            convert src.ppm $origin $kind t.tga || fail "convert $origin $kind ($size)"
            case $kind in
            *5* | *Gray*) check t.tga "convert $origin $kind $size" ;;
            *) check t.tga "convert $origin $kind $size" src.ppm ;;
            esac
        done
        for kind in "-type Palette" "-type Palette -compress RLE"; do
            # shellcheck disable=SC2086
            convert map.ppm $origin $kind t.tga || fail "convert $origin $kind ($size)"
            check t.tga "convert $origin $kind $size" map.ppm
        done
    done
done
header t.tga 2 9 "convert -type Palette -compress RLE"
header t.tga 17 0 "convert -flip -orient BottomLeft"
echo "codecs_tga: all sizes pass"
