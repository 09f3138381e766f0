/* The sRGB transfer curve (IEC 61966-2-1), for --gamma=srgb
 * (docs/images.md). RayLab's colours are linear; under sRGB they are
 * encoded when written, and image maps are decoded before use. Decoding
 * and quantising use tables computed once in exact arithmetic
 * (tools/srgb-tables), so every platform gives the same bytes whatever
 * its libm. */
#ifndef RAYLAB_SHADE_SRGB_H
#define RAYLAB_SHADE_SRGB_H

/* The linear value of each sRGB byte: 0 for 0, 1 for 255. */
extern const double srgb_byte_to_linear[256];
/* srgb_byte_threshold[b]: the linear value whose encoding is (b + 0.5) /
 * 255, where rounding moves from byte b to b + 1. */
extern const double srgb_byte_threshold[255];

/* The byte sRGB stores for a linear value, rounded to nearest (halves up);
 * below 0 and NaN give 0, above 1 gives 255. Exact for every byte:
 * srgb_encode_byte(srgb_byte_to_linear[b]) == b. */
unsigned char srgb_encode_byte(double linear);

/* The encoded value in 0..1 (continuous: for comparisons of values as
 * written, 4.12.7); the same clamping. */
double srgb_encode(double linear);

#endif
