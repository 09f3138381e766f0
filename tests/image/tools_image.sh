# The image tools: rl-imgdiff's line, exit codes and difference picture;
# rl-join's strips, refusals and temporary file; rl-convert's errors.
. "$RAYLAB_SOURCE_DIR/tests/image/image_lib.sh"
need pamcut

# set_sample FILE OFFSET VALUE: overwrites one byte (VALUE in decimal).
set_sample() {
    printf "\\$(printf '%03o' "$3")" | dd of="$1" bs=1 seek="$2" conv=notrunc 2>/dev/null
}
sample_at() {
    od -A n -t u1 -j "$2" -N 1 "$1" | tr -d ' '
}
expect_exit() {
    want=$1
    shift
    "$@" >out.txt 2>err.txt
    got=$?
    [ "$got" = "$want" ] || fail "'$*' exited $got, expected $want: $(cat out.txt err.txt)"
}
expect_line() {
    [ "$(cat "$1")" = "$2" ] || fail "output '$(cat "$1")', expected '$2'"
}

"$PATTERN" a.ppm 37 11
# ---- rl-imgdiff ----
expect_exit 0 "$TOOLS/rl-imgdiff" a.ppm a.ppm
expect_line out.txt "37x11: largest difference 0, 0 pixels (0.0000%) differ by more than 1, largest cluster 0, PSNR inf dB: within tolerance"

# The header is 13 bytes ("P6\n37 11\n255\n"); pixel (5, 2) green is byte
# 13 + (2 * 37 + 5) * 3 + 1. 
offset=$((13 + (2 * 37 + 5) * 3 + 1))
old=$(sample_at a.ppm $offset)
cp a.ppm one.ppm
if [ "$old" -ge 128 ]; then new=$((old - 1)); else new=$((old + 1)); fi
set_sample one.ppm $offset $new
expect_exit 0 "$TOOLS/rl-imgdiff" a.ppm one.ppm
expect_line out.txt "37x11: largest difference 1, 0 pixels (0.0000%) differ by more than 1, largest cluster 0, PSNR 79.00 dB: within tolerance"

cp a.ppm two.ppm
if [ "$old" -ge 128 ]; then new=$((old - 2)); else new=$((old + 2)); fi
set_sample two.ppm $offset $new
# 1 pixel of 407 is 0.2457 %, over the default 0.1 %.
expect_exit 1 "$TOOLS/rl-imgdiff" a.ppm two.ppm
expect_line out.txt "37x11: largest difference 2, 1 pixels (0.2457%) differ by more than 1, largest cluster 1, PSNR 72.98 dB: DIFFERENT"
expect_exit 0 "$TOOLS/rl-imgdiff" a.ppm two.ppm --max-fraction 0.003
expect_exit 0 "$TOOLS/rl-imgdiff" --max-level 2 a.ppm two.ppm
expect_exit 1 "$TOOLS/rl-imgdiff" a.ppm one.ppm --max-level 0 --max-fraction 0
expect_exit 1 "$TOOLS/rl-imgdiff" a.ppm two.ppm --max-fraction 0.003 --max-cluster 0

# The largest cluster: differing pixels 8-connected, whichever row joins
# them. mask_image FILE W H "x,y ...": those pixels light, the rest dark.
mask_image() {
    LC_ALL=C awk -v w="$2" -v h="$3" -v points="$4" 'BEGIN {
        n = split(points, p, " "); for (i = 1; i <= n; i++) lit[p[i]] = 1
        printf "P6\n%d %d\n255\n", w, h
        for (y = 0; y < h; y++) for (x = 0; x < w; x++) { c = ((x "," y) in lit) ? 200 : 10; printf "%c%c%c", c, c, c } }' >"$1"
}
mask_image m-dark.ppm 12 8 ""
mask_image m-speck.ppm 12 8 "5,5"
# a U whose arms meet only at the bottom, diagonally: one cluster of 11
mask_image m-u.ppm 12 8 "1,1 1,2 1,3 1,4 5,1 5,2 5,3 5,4 2,5 3,6 4,5"
# a corner of 3 and an arch of 6 joined by a diagonal on its last row
mask_image m-two.ppm 12 8 "0,0 1,0 0,1 9,5 10,5 11,5 10,6 11,7 9,7"
# a diagonal line of 8, and a lone pixel in the last column
mask_image m-diagonal.ppm 12 8 "0,0 1,1 2,2 3,3 4,4 5,5 6,6 7,7 11,0"
# case: file, pixels that differ, largest cluster, percent, PSNR
for case in speck:1:1:1.0417:22.38 u:11:11:11.4583:11.96 two:9:6:9.3750:12.84 diagonal:9:8:9.3750:12.84; do
    IFS=: read -r file pixels cluster percent psnr <<EOF
$case
EOF
    expect_exit 0 "$TOOLS/rl-imgdiff" m-dark.ppm m-$file.ppm --max-fraction 1 --max-cluster $cluster
    expect_line out.txt "12x8: largest difference 190, $pixels pixels ($percent%) differ by more than 1, largest cluster $cluster, PSNR $psnr dB: within tolerance"
    expect_exit 1 "$TOOLS/rl-imgdiff" m-dark.ppm m-$file.ppm --max-fraction 1 --max-cluster $((cluster - 1))
done
# the default allows clusters of 4 (with the fraction opened up)
expect_exit 0 "$TOOLS/rl-imgdiff" m-dark.ppm m-speck.ppm --max-fraction 1
expect_exit 1 "$TOOLS/rl-imgdiff" m-dark.ppm m-two.ppm --max-fraction 1
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm a.ppm --max-cluster -1

# Formats do not matter, only pixels.
"$TOOLS/rl-convert" a.ppm a.iff || fail "rl-convert to IFF"
"$TOOLS/rl-convert" two.ppm two.tga || fail "rl-convert to TGA"
expect_exit 1 "$TOOLS/rl-imgdiff" a.iff two.tga
expect_line out.txt "37x11: largest difference 2, 1 pixels (0.2457%) differ by more than 1, largest cluster 1, PSNR 72.98 dB: DIFFERENT"

# The difference picture: |a - b| x 8, here one sample of 16, the rest 0;
# written even within tolerance.
expect_exit 0 "$TOOLS/rl-imgdiff" a.ppm two.ppm --diff d.ppm --max-level 5
[ "$(head -c 13 d.ppm)" = "$(printf 'P6\n37 11\n255')" ] || fail "difference picture header"
[ "$(sample_at d.ppm $offset)" = 16 ] || fail "difference picture: sample is $(sample_at d.ppm $offset), expected 16"
[ "$(tail -c +14 d.ppm | od -A n -t u1 -v | tr -s ' ' '\n' | grep -c '^[1-9]')" = 1 ] ||
    fail "difference picture: more than one non-zero sample"
expect_exit 1 "$TOOLS/rl-imgdiff" a.ppm two.ppm --diff d.tga
[ "$(od -A n -t u1 -j 2 -N 1 d.tga | tr -d ' ')" = 2 ] || fail "--diff d.tga did not write a TGA"

"$PATTERN" small.ppm 37 10
expect_exit 1 "$TOOLS/rl-imgdiff" a.ppm small.ppm
expect_line out.txt "a.ppm is 37x11 but small.ppm is 37x10: DIFFERENT sizes"
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm missing.ppm
expect_line err.txt "missing.ppm: error: cannot open the image: No such file or directory"
printf 'P6 4 4 255\nabc' >short.ppm
expect_exit 2 "$TOOLS/rl-imgdiff" short.ppm a.ppm
expect_line err.txt "short.ppm: error: the file is truncated: a 4x4 PPM image needs 48 bytes of pixels, the file holds 3 (enough for 0 of the 4 rows)"
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm a.ppm --max-level x
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm a.ppm --max-fraction 2
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm a.ppm --frobnicate
expect_exit 2 "$TOOLS/rl-imgdiff" a.ppm a.ppm a.ppm

# ---- rl-join ----
pamcut -top 0 -height 4 a.ppm >s1.ppm
pamcut -top 4 -height 1 a.ppm >s2.ppm
pamcut -top 5 -height 6 a.ppm >s3.ppm
for f in s1 s2 s3 a; do "$TOOLS/rl-convert" $f.ppm $f.tga || fail "rl-convert $f"; done
expect_exit 0 "$TOOLS/rl-join" joined.tga s1.tga s2.tga s3.tga
same_bytes a.tga joined.tga "three TGA strips joined"
expect_exit 0 "$TOOLS/rl-join" joined.out s1.tga s2.tga s3.tga
same_bytes a.tga joined.out "strips joined into their own format"
expect_exit 0 "$TOOLS/rl-join" joined.ppm s1.tga s2.tga s3.tga
same_bytes a.ppm joined.ppm "TGA strips joined into a PPM"
expect_exit 0 "$TOOLS/rl-join" joined.iff s1.ppm s2.ppm s3.ppm
same_pixels a.ppm joined.iff "PPM strips joined into an IFF"
[ "$(ls -l joined.ppm | cut -c 1-10)" != "-rw-------" ] || fail "the joined file kept mkstemp's private mode"

"$PATTERN" wide.ppm 38 2
"$TOOLS/rl-convert" wide.ppm wide.tga
cp a.tga keep.tga
expect_exit 2 "$TOOLS/rl-join" keep.tga s1.tga wide.tga
expect_line err.txt "wide.tga: error: this strip is 38 pixels wide but s1.tga is 37: strips must all have the same width"
same_bytes a.tga keep.tga "a refused join left its output alone"
expect_exit 2 "$TOOLS/rl-join" mixed.tga s1.tga s2.ppm
expect_line err.txt "s2.ppm: error: this strip is a ppm file but s1.tga is tga: strips must all be in the same format"
[ ! -e mixed.tga ] || fail "a refused join created its output"
head -c 100 s3.tga >cut.tga
expect_exit 2 "$TOOLS/rl-join" broken.tga s1.tga cut.tga
[ ! -e broken.tga ] || fail "a failed join created its output"
[ -z "$(ls -A | grep 'XXXXXX\|\.tga\.\|raylab-')" ] || fail "temporary files left: $(ls -A)"
expect_exit 2 "$TOOLS/rl-join" only.tga

# ---- rl-convert ----
expect_exit 2 "$TOOLS/rl-convert" a.ppm out.gif
expect_line err.txt "out.gif: error: cannot tell the output format from the name: use .iff, .tga, .ppm or .png, or name the format"
expect_exit 2 "$TOOLS/rl-convert" a.ppm out.img gif
expect_line err.txt "out.img: error: 'gif' is not an image format (iff, tga, ppm or png)"
expect_exit 0 "$TOOLS/rl-convert" a.ppm out.img tga
same_bytes a.tga out.img "rl-convert with a format name"
expect_exit 2 "$TOOLS/rl-convert" a.ppm
[ -z "$(ls -A | grep 'XXXXXX\|\.img\.\|\.gif\|raylab-')" ] || fail "temporary files left: $(ls -A)"

# ---- outputs by kind, as raylab's (docs/output.md) ----
# The ISO C platform layer cannot tell one kind of file from another
# (docs/portability.md): standard output and the directory only there.
if [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then
# A symbolic link: its target gets the picture, the link stays a link.
printf 'earlier\n' >target.tga
ln -s target.tga link.tga
expect_exit 0 "$TOOLS/rl-convert" a.ppm link.tga
[ -L link.tga ] || fail "rl-convert replaced the symbolic link with a file"
same_bytes a.tga target.tga "rl-convert through a symbolic link"
expect_exit 0 "$TOOLS/rl-join" link.tga s1.tga s2.tga s3.tga
[ -L link.tga ] || fail "rl-join replaced the symbolic link with a file"
same_bytes a.tga target.tga "rl-join through a symbolic link"
# A FIFO is written directly, not replaced by a file.
mkfifo pipe.tga
cat pipe.tga >from-pipe.tga &
reader=$!
expect_exit 0 "$TOOLS/rl-join" pipe.tga s1.tga s2.tga s3.tga
wait $reader
[ -p pipe.tga ] || fail "rl-join replaced the FIFO with a file"
same_bytes a.tga from-pipe.tga "rl-join into a FIFO"
fi
# Standard output, with the format named.
"$TOOLS/rl-convert" a.ppm - tga >stdout.tga 2>err.txt || fail "rl-convert to standard output failed: $(cat err.txt)"
same_bytes a.tga stdout.tga "rl-convert to standard output"
# A directory is refused before anything is read.
mkdir folder.tga
expect_exit 2 "$TOOLS/rl-convert" a.ppm folder.tga
[ -d folder.tga ] || fail "rl-convert touched the directory"
[ -z "$(ls -A | grep 'raylab-')" ] || fail "temporary files left: $(ls -A)"
echo "tools_image: all checks pass"
