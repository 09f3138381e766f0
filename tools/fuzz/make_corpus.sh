#!/bin/sh
# make_corpus.sh BUILD_DIR CORPUS_DIR: small seed files for rl-fuzz-image,
# made by RayLab's writers and, when installed, by netpbm and ImageMagick
# (colour-mapped and masked ILBMs, bottom-left and 32-bit TGAs, 16-bit
# PPMs, interlaced and palette PNGs).
set -u
build=${1:?usage: make_corpus.sh BUILD_DIR CORPUS_DIR}
corpus=${2:?usage: make_corpus.sh BUILD_DIR CORPUS_DIR}
pattern=$build/tests/image/rl-testpattern
convert_tool=$build/tools/rl-convert
mkdir -p "$corpus" || exit 1
cd "$corpus" || exit 1
have() { command -v "$1" >/dev/null 2>&1; }

for size in "1 1" "3 2" "17 3" "33 2"; do
    set -- $size
    "$pattern" "p$1x$2.ppm" "$1" "$2"
    "$pattern" "m$1x$2.ppm" "$1" "$2" 16
    for format in iff tga png; do
        "$convert_tool" "p$1x$2.ppm" "p$1x$2.$format" 2>/dev/null
    done
    if have ppmtoilbm; then
        ppmtoilbm -fixplanes 4 "m$1x$2.ppm" >"m$1x$2-4.iff" 2>/dev/null
        ppmtoilbm -fixplanes 1 -nocompress "m$1x$2.ppm" >"m$1x$2-1raw.iff" 2>/dev/null
        ppmtopgm "m$1x$2.ppm" | pgmtopbm >mask.pbm 2>/dev/null &&
            ppmtoilbm -maskfile mask.pbm "m$1x$2.ppm" >"m$1x$2-mask.iff" 2>/dev/null
        ppmtoilbm -24force -nocompress "p$1x$2.ppm" >"p$1x$2-raw.iff" 2>/dev/null
        ppmtoilbm -hamforce "p$1x$2.ppm" >"p$1x$2-ham.iff" 2>/dev/null
        rm -f mask.pbm
    fi
    if have convert; then
        convert "p$1x$2.ppm" -flip -orient BottomLeft "p$1x$2-bl.tga" 2>/dev/null
        convert "p$1x$2.ppm" -alpha set -define png:color-type=6 "p$1x$2-rgba.png" 2>/dev/null
        convert "p$1x$2.ppm" -compress RLE "p$1x$2-rle.tga" 2>/dev/null
    fi
    have ppmtotga && ppmtotga -rgb -norle "p$1x$2.ppm" >"p$1x$2-nt.tga" 2>/dev/null
    have pamdepth && pamdepth 65535 "p$1x$2.ppm" >"p$1x$2-16.ppm" 2>/dev/null
    have pamdepth && pamdepth 7 "p$1x$2.ppm" >"p$1x$2-7.ppm" 2>/dev/null
    have pnmtopng && pnmtopng -interlace "m$1x$2.ppm" >"m$1x$2-i.png" 2>/dev/null
done
ls | wc -l
