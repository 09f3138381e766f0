/* rl-testpattern OUT.ppm WIDTH HEIGHT [COLOURS]: writes a deterministic
 * test picture as a binary PPM, by hand (not through RayLab's writer), for
 * the shell tests that pass pictures between our codecs and netpbm or
 * ImageMagick. Without COLOURS the picture mixes noise and flat blocks
 * (both ByteRun1 run kinds); with COLOURS (2..256) it uses only that many
 * colours, for colour-mapped IFF files. */
#include <stdio.h>
#include <stdlib.h>

#include "test_pattern.h"

static unsigned char palette_sample(int x, int y, int c, int colours)
{
    unsigned index = test_hash((unsigned)(x / 3) * 31U + (unsigned)(y / 2) * 977U) % (unsigned)colours;
    return (unsigned char)(test_hash(index * 3U + (unsigned)c + 11U) & 0xff);
}

int main(int argc, char **argv)
{
    FILE *out;
    int width, height, colours = 0, x, y, c;
    if (argc < 4 || argc > 5) {
        fprintf(stderr, "usage: rl-testpattern OUT.ppm WIDTH HEIGHT [COLOURS]\n");
        return 2;
    }
    width = atoi(argv[2]);
    height = atoi(argv[3]);
    if (argc == 5)
        colours = atoi(argv[4]);
    if (width < 1 || height < 1 || colours < 0 || colours == 1 || colours > 256) {
        fprintf(stderr, "rl-testpattern: bad size or colour count\n");
        return 2;
    }
    out = fopen(argv[1], "wb");
    if (!out) {
        perror(argv[1]);
        return 2;
    }
    fprintf(out, "P6\n%d %d\n255\n", width, height);
    for (y = 0; y < height; y++)
        for (x = 0; x < width; x++)
            for (c = 0; c < 3; c++)
                putc(colours ? palette_sample(x, y, c, colours) : test_pixel(x, y, c, 1), out);
    return fclose(out) == 0 ? 0 : 2;
}
