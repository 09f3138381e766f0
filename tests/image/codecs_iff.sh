# Our IFF ILBM against netpbm's: our files through ilbmtoppm, and files made
# by ppmtoilbm (24-bit deep, colour-mapped, masked, uncompressed) read by us.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need ilbmtoppm ppmtoilbm ppmtopgm pgmtopbm

for size in $SIZES; do
    w=${size%x*} h=${size#*x}
    "$PATTERN" src.ppm "$w" "$h" || fail "rl-testpattern $size"
    "$TOOLS/rl-convert" src.ppm ours.iff || fail "rl-convert to IFF ($size)"
    ilbmtoppm ours.iff >theirs.ppm 2>/dev/null || fail "ilbmtoppm refused our $size IFF"
    same_bytes src.ppm theirs.ppm "our IFF $size through ilbmtoppm"

    ppmtoilbm -24force src.ppm >deep.iff 2>/dev/null || fail "ppmtoilbm -24force ($size)"
    "$TOOLS/rl-convert" deep.iff deep.ppm || fail "reading ppmtoilbm -24force ($size)"
    same_bytes src.ppm deep.ppm "ppmtoilbm -24force $size"

    ppmtoilbm -24force -nocompress src.ppm >raw.iff 2>/dev/null || fail "ppmtoilbm -nocompress ($size)"
    "$TOOLS/rl-convert" raw.iff raw.ppm || fail "reading ppmtoilbm -24force -nocompress ($size)"
    same_bytes src.ppm raw.ppm "ppmtoilbm -24force -nocompress $size"

    # colour-mapped: COLOURS:BITPLANES
    for kind in 2:1 16:4 200:8; do
        colours=${kind%:*} planes=${kind#*:}
        "$PATTERN" map.ppm "$w" "$h" "$colours" || fail "rl-testpattern $size $colours"
        ppmtoilbm -fixplanes "$planes" map.ppm >map.iff 2>/dev/null || fail "ppmtoilbm ($size, $planes planes)"
        "$TOOLS/rl-convert" map.iff map-ours.ppm || fail "reading colour-mapped $size ($planes planes)"
        same_bytes map.ppm map-ours.ppm "ppmtoilbm $size with $planes bitplanes"
    done

    # masking 1 (a mask plane after each row's planes), mapped and deep
    ppmtopgm map.ppm | pgmtopbm >mask.pbm 2>/dev/null
    ppmtoilbm -maskfile mask.pbm map.ppm >masked.iff 2>/dev/null || fail "ppmtoilbm -maskfile ($size)"
    "$TOOLS/rl-convert" masked.iff masked.ppm || fail "reading a masked ILBM ($size)"
    same_bytes map.ppm masked.ppm "ppmtoilbm -maskfile $size"
    ppmtoilbm -24force -maskfile mask.pbm map.ppm >masked.iff 2>/dev/null || fail "ppmtoilbm -24force -maskfile"
    "$TOOLS/rl-convert" masked.iff masked.ppm || fail "reading a masked deep ILBM ($size)"
    same_bytes map.ppm masked.ppm "ppmtoilbm -24force -maskfile $size"
    # masking 2 (a transparent colour). ppmtoilbm 11.01 crashes on it from
    # about 127 pixels wide, so only the narrow sizes.
    if [ "$w" -lt 64 ]; then
        "$PATTERN" map.ppm "$w" "$h" 16
        ppmtoilbm -transparent '#000000' map.ppm >transparent.iff 2>/dev/null || fail "ppmtoilbm -transparent"
        "$TOOLS/rl-convert" transparent.iff transparent.ppm || fail "reading a transparent-colour ILBM ($size)"
        same_bytes map.ppm transparent.ppm "ppmtoilbm -transparent $size"
    fi
done

# 4.4.11.1: HAM is refused with a message naming the file.
"$PATTERN" src.ppm 20 4
ppmtoilbm -hamforce src.ppm >ham.iff 2>/dev/null || fail "ppmtoilbm -hamforce"
if "$TOOLS/rl-convert" ham.iff ham.ppm 2>err.txt; then fail "a HAM ILBM was accepted"; fi
grep -q "^ham.iff: error: HAM (hold-and-modify) IFF pictures are not supported$" err.txt ||
    fail "HAM message: $(cat err.txt)"
[ ! -e ham.ppm ] || fail "a failed conversion left ham.ppm"
echo "codecs_iff: all sizes pass"
