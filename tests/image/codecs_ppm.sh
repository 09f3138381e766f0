# Our PPM against netpbm's and ImageMagick's: our files (also shortened
# ones, with the padded height) through pnmtopng / pngtopnm and convert;
# 16-bit and maxval-100 files made by pamdepth read by us; every netpbm
# kind (PBM, PGM, PPM; plain and raw; maxval up to 65535) made by netpbm and
# ImageMagick read by us exactly as netpbm reads it.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need pnmtopng pngtopnm pamdepth convert ppmtopgm pamditherbw pamtopnm pnmtoplainpnm ppmtoppm

# check FILE WHAT [SOURCE]: we read FILE as netpbm does (as 8-bit P6), and
# as the picture it was made from when given.
check() {
    pamdepth 255 "$1" 2>/dev/null | ppmtoppm >ref.ppm 2>/dev/null || fail "netpbm refused $1 ($2)"
    "$TOOLS/rl-convert" "$1" back.ppm || fail "reading $2"
    same_bytes ref.ppm back.ppm "$2 (ours against netpbm)"
    [ $# -lt 3 ] || same_bytes "$3" back.ppm "$2 (against its source)"
}

# magic FILE WANT WHAT: the file is of the netpbm kind asked for.
magic() {
    [ "$(head -c 2 "$1")" = "$2" ] || fail "$3: $1 starts with $(head -c 2 "$1"), not $2"
}

for size in $SIZES; do
    w=${size%x*} h=${size#*x}
    "$PATTERN" src.ppm "$w" "$h" || fail "rl-testpattern $size"
    "$TOOLS/rl-convert" src.ppm ours.tga || fail "rl-convert to TGA ($size)"
    "$TOOLS/rl-convert" ours.tga ours.ppm || fail "rl-convert to PPM ($size)"
    same_bytes src.ppm ours.ppm "our PPM $size"
    pnmtopng ours.ppm 2>/dev/null | pngtopnm >netpbm.ppm 2>/dev/null || fail "netpbm refused our $size PPM"
    same_bytes src.ppm netpbm.ppm "our PPM $size through pnmtopng and pngtopnm"
    convert ours.ppm -depth 8 ppm:- >magick.ppm || fail "convert refused our $size PPM"
    same_bytes src.ppm magick.ppm "our PPM $size through convert"

    # Two-byte samples: v * 257 scales back to v exactly.
    pamdepth 65535 src.ppm >deep.ppm 2>/dev/null || fail "pamdepth 65535 ($size)"
    "$TOOLS/rl-convert" deep.ppm back.ppm || fail "reading a 16-bit PPM ($size)"
    same_bytes src.ppm back.ppm "16-bit PPM $size"
    # Maxval 100 does not divide 255, so rescaling must round (v * 255 /
    # 100 to the nearest); netpbm must agree with ours.
    pamdepth 100 src.ppm >small.ppm 2>/dev/null || fail "pamdepth 100 ($size)"
    pamdepth 255 small.ppm >small-netpbm.ppm 2>/dev/null || fail "pamdepth 255 ($size)"
    "$TOOLS/rl-convert" small.ppm small-ours.ppm || fail "reading a maxval 100 PPM ($size)"
    same_bytes small-netpbm.ppm small-ours.ppm "maxval 100 PPM $size"

    # The other kinds: PGM and PBM, plain and raw, 8- and 16-bit.
    ppmtopgm src.ppm >grey.pgm && magic grey.pgm P5 ppmtopgm
    ppmtoppm <grey.pgm >grey.ppm 2>/dev/null
    check grey.pgm "PGM $size" grey.ppm
    pnmtoplainpnm grey.pgm >plain.pgm 2>/dev/null && magic plain.pgm P2 pnmtoplainpnm
    check plain.pgm "plain PGM $size" grey.ppm
    pamdepth 65535 grey.pgm >deep.pgm 2>/dev/null && check deep.pgm "16-bit PGM $size" grey.ppm
    pamdepth 1000 grey.pgm | pnmtoplainpnm >plain1000.pgm 2>/dev/null && check plain1000.pgm "plain PGM maxval 1000 $size"
    pamdepth 3 grey.pgm >small.pgm 2>/dev/null && check small.pgm "PGM maxval 3 $size"
    pnmtoplainpnm src.ppm >plain.ppm 2>/dev/null && magic plain.ppm P3 pnmtoplainpnm
    check plain.ppm "plain PPM $size" src.ppm
    pamdepth 65535 src.ppm | pnmtoplainpnm >plain-deep.ppm 2>/dev/null && check plain-deep.ppm "plain 16-bit PPM $size" src.ppm
    pamditherbw grey.pgm | pamtopnm >bits.pbm 2>/dev/null && magic bits.pbm P4 pamditherbw
    check bits.pbm "PBM $size"
    pnmtoplainpnm bits.pbm >plain.pbm 2>/dev/null && magic plain.pbm P1 pnmtoplainpnm
    check plain.pbm "plain PBM $size"
    # ImageMagick's plain files (-compress none) and its PBM and PGM (three
    # sizes: one pixel, a PBM row of 17 bytes, rows of 300).
    case $size in 1x1 | 129x3 | 300x7) ;; *) continue ;; esac
    for kind in "ppm:-compress none" "pgm:" "pgm:-compress none" "pbm:" "pbm:-compress none" "pgm:-depth 16"; do
        ext=${kind%%:*}
        # shellcheck disable=SC2086
        convert src.ppm ${kind#*:} "$ext:magick.$ext" || fail "convert to $kind ($size)"
        check "magick.$ext" "ImageMagick $kind $size"
    done
done
# The rounding by hand, halves up: 1 -> 2.55 -> 3, 49 -> 124.95 -> 125,
# 50 -> 127.5 -> 128, 51 -> 130.05 -> 130, 99 -> 252.45 -> 252.
printf 'P6\n7 1\n100\n\000\001\061\062\063\143\144\000\001\061\062\063\143\144\000\001\061\062\063\143\144' >hand.ppm
"$TOOLS/rl-convert" hand.ppm hand-ours.ppm || fail "reading a maxval 100 PPM by hand"
got=$(od -An -tu1 -j 11 hand-ours.ppm | tr -s ' \n' '  ' | sed 's/^ //; s/ $//')
want="0 3 125 128 130 252 255 0 3 125 128 130 252 255 0 3 125 128 130 252 255"
[ "$got" = "$want" ] || fail "maxval 100 samples 0 1 49 50 51 99 100 read as '$got', expected '$want'"
echo "codecs_ppm: all sizes pass"
