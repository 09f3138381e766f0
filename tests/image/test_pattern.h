/* The deterministic test picture shared by the image suites and
 * rl-testpattern (no dependence on check). */
#ifndef RAYLAB_TESTS_IMAGE_TEST_PATTERN_H
#define RAYLAB_TESTS_IMAGE_TEST_PATTERN_H

/* A 32-bit integer hash (Wellons' lowbias32), for noise-like pixels. */
static inline unsigned test_hash(unsigned x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x & 0xffffffffU;
}

/* Pixels that exercise both ByteRun1 run kinds: noise in some 8-pixel
 * blocks, flat colour in others, so rows hold literal and repeat runs. */
static inline unsigned char test_pixel(int x, int y, int channel, unsigned seed)
{
    unsigned block = test_hash((unsigned)(x / 8) * 7919U + (unsigned)y * 104729U + seed);
    if (block & 1)
        return (unsigned char)(test_hash((unsigned)x * 73856093U ^ (unsigned)y * 19349663U ^
                                         (unsigned)channel * 83492791U ^ seed) &
                               0xff);
    return (unsigned char)(block >> (8 + 8 * channel));
}

#endif
