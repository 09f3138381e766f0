# Our TGA against netpbm's and ImageMagick's: our files through tgatoppm and
# convert; files made by ppmtotga and by convert (bottom-left origin,
# 32-bit with alpha) read by us; RLE refused.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need tgatoppm ppmtotga convert

for size in $SIZES; do
    w=${size%x*} h=${size#*x}
    "$PATTERN" src.ppm "$w" "$h" || fail "rl-testpattern $size"
    "$TOOLS/rl-convert" src.ppm ours.tga || fail "rl-convert to TGA ($size)"
    tgatoppm ours.tga >netpbm.ppm 2>/dev/null || fail "tgatoppm refused our $size TGA"
    same_bytes src.ppm netpbm.ppm "our TGA $size through tgatoppm"
    convert ours.tga -strip -depth 8 ppm:- >magick.ppm || fail "convert refused our $size TGA"
    same_bytes src.ppm magick.ppm "our TGA $size through convert"

    ppmtotga -rgb -norle src.ppm >netpbm.tga 2>/dev/null || fail "ppmtotga ($size)"
    "$TOOLS/rl-convert" netpbm.tga back.ppm || fail "reading ppmtotga's $size TGA"
    same_bytes src.ppm back.ppm "ppmtotga $size"

    # ImageMagick 6 treats the TGA origin as metadata: -flip stores the rows
    # bottom first, -orient BottomLeft says so (descriptor bit 5 clear).
    convert src.ppm -flip -orient BottomLeft bottom.tga || fail "convert to a bottom-left TGA ($size)"
    [ "$(od -A n -t u1 -j 17 -N 1 bottom.tga | tr -d ' ')" = 0 ] || fail "convert did not write a bottom-left TGA"
    tgatoppm bottom.tga | cmp -s - src.ppm || fail "tgatoppm disagrees on convert's bottom-left TGA ($size)"
    "$TOOLS/rl-convert" bottom.tga back.ppm || fail "reading a bottom-left TGA ($size)"
    same_bytes src.ppm back.ppm "convert's bottom-left TGA $size"

    convert src.ppm -flip -orient BottomLeft -type TrueColorAlpha -depth 8 alpha.tga || fail "convert to 32-bit TGA"
    [ "$(od -A n -t u1 -j 16 -N 1 alpha.tga | tr -d ' ')" = 32 ] || fail "convert did not write a 32-bit TGA"
    "$TOOLS/rl-convert" alpha.tga back.ppm || fail "reading a 32-bit TGA ($size)"
    same_bytes src.ppm back.ppm "convert's 32-bit TGA $size"
done

# 4.4.11.2: only uncompressed files.
convert src.ppm -compress RLE rle.tga || fail "convert to RLE TGA"
if "$TOOLS/rl-convert" rle.tga rle.ppm 2>err.txt; then fail "an RLE TGA was accepted"; fi
grep -q "^rle.tga: error: run-length compressed TGA files are not supported: save it uncompressed (24-bit)$" err.txt ||
    fail "RLE message: $(cat err.txt)"
echo "codecs_tga: all sizes pass"
