# Our PPM against netpbm's and ImageMagick's: our files (also shortened
# ones, with the padded height) through pnmtopng / pngtopnm and convert;
# 16-bit and maxval-100 files made by pamdepth read by us.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need pnmtopng pngtopnm pamdepth convert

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
done
# The rounding by hand, halves up: 1 -> 2.55 -> 3, 49 -> 124.95 -> 125,
# 50 -> 127.5 -> 128, 51 -> 130.05 -> 130, 99 -> 252.45 -> 252.
printf 'P6\n7 1\n100\n\000\001\061\062\063\143\144\000\001\061\062\063\143\144\000\001\061\062\063\143\144' >hand.ppm
"$TOOLS/rl-convert" hand.ppm hand-ours.ppm || fail "reading a maxval 100 PPM by hand"
got=$(od -An -tu1 -j 11 hand-ours.ppm | tr -s ' \n' '  ' | sed 's/^ //; s/ $//')
want="0 3 125 128 130 252 255 0 3 125 128 130 252 255 0 3 125 128 130 252 255"
[ "$got" = "$want" ] || fail "maxval 100 samples 0 1 49 50 51 99 100 read as '$got', expected '$want'"
echo "codecs_ppm: all sizes pass"
