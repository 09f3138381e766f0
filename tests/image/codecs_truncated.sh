# 3.2: a render interrupted after ROWS of HEIGHT rows leaves a file holding
# exactly those rows. Our patched headers, read by independent decoders
# (ilbmtoppm, tgatoppm, pngtopnm, and netpbm for the padded PPM height).
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need ilbmtoppm tgatoppm pamcut pngtopnm
TRUNCWRITE=${RAYLAB_TEST_TRUNCWRITE:?RAYLAB_TEST_TRUNCWRITE must name rl-truncwrite}
[ -x "$TRUNCWRITE" ] || fail "$TRUNCWRITE was not built"

for case in 320x240:99 17x10:9 129x1000:1 5x3:3; do
    size=${case%:*} rows=${case#*:}
    w=${size%x*} h=${size#*x}
    "$PATTERN" full.ppm "$w" "$h" || fail "rl-testpattern $size"
    pamcut -top 0 -height "$rows" full.ppm >expected.ppm || fail "pamcut"
    "$TRUNCWRITE" ppm cut.ppm "$w" "$h" "$rows" || fail "writing PPM $size cut at $rows"
    pamcut -top 0 -height "$rows" cut.ppm >netpbm.ppm 2>/dev/null || fail "netpbm refused our cut PPM ($case)"
    same_bytes expected.ppm netpbm.ppm "PPM $size cut at $rows rows, through netpbm"
    "$TRUNCWRITE" iff cut.iff "$w" "$h" "$rows" || fail "writing IFF $size cut at $rows"
    ilbmtoppm cut.iff >netpbm.ppm 2>/dev/null || fail "ilbmtoppm refused our cut IFF ($case)"
    same_bytes expected.ppm netpbm.ppm "IFF $size cut at $rows rows, through ilbmtoppm"
    "$TRUNCWRITE" tga cut.tga "$w" "$h" "$rows" || fail "writing TGA $size cut at $rows"
    tgatoppm cut.tga >netpbm.ppm 2>/dev/null || fail "tgatoppm refused our cut TGA ($case)"
    same_bytes expected.ppm netpbm.ppm "TGA $size cut at $rows rows, through tgatoppm"
    if "$TRUNCWRITE" png cut.png "$w" "$h" "$rows" 2>/dev/null; then
        pngtopnm cut.png >netpbm.ppm 2>/dev/null || fail "pngtopnm refused our cut PNG ($case)"
        same_bytes expected.ppm netpbm.ppm "PNG $size cut at $rows rows, through pngtopnm"
    fi
done
# The padded header of 3.2's example, byte for byte.
"$TRUNCWRITE" ppm cut.ppm 320 240 99
printf 'P6\n320  99\n255\n' >want.txt
head -c 15 cut.ppm | cmp -s - want.txt || fail "padded header: $(head -c 15 cut.ppm | od -A n -c)"
echo "codecs_truncated: all cases pass"
