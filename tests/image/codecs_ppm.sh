# Our PPM against netpbm's and ImageMagick's: our files (also shortened
# ones, with the padded height) through pnmtopng / pngtopnm and convert;
# 16-bit and small-maxval files made by pamdepth read by us.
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
    # Maxval 15 rounds each sample; netpbm must agree with our rescaling.
    pamdepth 15 src.ppm >small.ppm 2>/dev/null || fail "pamdepth 15 ($size)"
    pamdepth 255 small.ppm >small-netpbm.ppm 2>/dev/null || fail "pamdepth 255 ($size)"
    "$TOOLS/rl-convert" small.ppm small-ours.ppm || fail "reading a maxval 15 PPM ($size)"
    same_bytes small-netpbm.ppm small-ours.ppm "maxval 15 PPM $size"
done
echo "codecs_ppm: all sizes pass"
