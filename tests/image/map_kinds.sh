# Every image file a user may have maps like the same picture as P6 PPM: a
# 64 x 32 picture saved by netpbm, ImageMagick and libpng in each TGA, netpbm
# and PNG kind, mapped on a plane seen head-on at ambient 1 (one texel a
# pixel), renders the same bytes as the P6 file an independent decoder makes
# of it, and those bytes are that P6 file's pixels.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
. "$RAYLAB_SOURCE_DIR/tests/cli/texel_map.sh"
need tgatoppm ppmtotga convert pamdepth ppmtoppm ppmtopgm pamditherbw pamtopnm pnmtoplainpnm pngtopnm pnmtopng
RAYLAB=${RAYLAB:?RAYLAB must name the raylab binary}
face="$RAYLAB_SOURCE_DIR/scenes/doc/textures/myface.ppm"
png=yes
"$TOOLS/rl-convert" "$face" probe.png >/dev/null 2>&1 || png=no

# render KIND FILE OUT
render() {
    texel_map_scene "$1" "$2"
    "$RAYLAB" -imap.rl -o"$3" -fppm -w64 -h32 --quiet || fail "rendering $2"
}

# mapped KIND FILE REFERENCE WHAT
mapped() {
    render "$1" "$2" got.ppm
    render ppm "$3" want.ppm
    same_bytes want.ppm got.ppm "$4: mapped unlike its P6 reading"
    same_bytes "$3" got.ppm "$4: the render is not the picture"
}

count=0
# TGA: tgatoppm is the reference (pamdepth rounds 16-bit files' 5-bit channels).
ppmtotga -rgb "$face" >t1.tga 2>/dev/null
convert "$face" -orient TopLeft -compress RLE t2.tga
convert "$face" -flip -orient BottomLeft -type Palette -compress RLE t3.tga
convert "$face" -orient TopLeft -type Palette t4.tga
convert "$face" -flip -orient BottomLeft -depth 5 t5.tga
convert "$face" -orient TopLeft -type Grayscale -compress RLE t6.tga
convert "$face" -flip -orient BottomLeft -type TrueColorAlpha -compress RLE t7.tga
for f in t1 t2 t3 t4 t5 t6 t7; do
    tgatoppm $f.tga 2>/dev/null | pamdepth 255 >$f.ppm 2>/dev/null || fail "tgatoppm $f.tga"
    mapped tga $f.tga $f.ppm "TGA $f (type $(od -A n -t u1 -j 2 -N 1 $f.tga | tr -d ' '))"
    count=$((count + 1))
done

# netpbm: PBM, PGM, PPM, plain and raw, 8- and 16-bit; the image keyword
# ppm reads the whole family.
ppmtopgm "$face" >n1.pgm
pnmtoplainpnm n1.pgm >n2.pgm
pamdepth 65535 n1.pgm >n3.pgm
pamditherbw n1.pgm | pamtopnm >n4.pbm
pnmtoplainpnm n4.pbm >n5.pbm
pnmtoplainpnm "$face" >n6.ppm
pamdepth 1000 "$face" >n7.ppm
for f in n1.pgm n2.pgm n3.pgm n4.pbm n5.pbm n6.ppm n7.ppm; do
    pamdepth 255 $f 2>/dev/null | ppmtoppm >ref-$f.ppm 2>/dev/null || fail "netpbm $f"
    mapped ppm $f ref-$f.ppm "netpbm $f ($(head -c 2 $f))"
    count=$((count + 1))
done

# PNG: palette, 4-bit grey, 16-bit RGBA.
if [ $png = yes ]; then
    pnmtopng -palette "$face" >p1.png 2>/dev/null || convert "$face" -type Palette p1.png
    convert "$face" -colorspace Gray -define png:bit-depth=4 -define png:color-type=0 p2.png
    convert "$face" -alpha set -define png:bit-depth=16 -define png:color-type=6 p3.png
    for f in p1 p2 p3; do
        pngtopnm $f.png 2>/dev/null | pamdepth 255 2>/dev/null | ppmtoppm >$f.ppm 2>/dev/null || fail "pngtopnm $f"
        mapped png $f.png $f.ppm "PNG $f"
        count=$((count + 1))
    done
else
    echo "note: PNG left out: this RayLab was built without libpng"
fi
echo "map_kinds: $count files map like their P6 reading"
