/* ByteRun1, the run-length code of IFF ILBM BODY chunks (EA IFF 85, the
 * same scheme as Apple's PackBits). A control byte n is followed by:
 *   0..127     n + 1 literal bytes;
 *   -1..-127   one byte, repeated 1 - n times (2..128);
 *   -128       nothing (a no-op).
 * ILBM packs every row of every bitplane on its own, so neither side lets
 * a run cross the end of a row. */
#ifndef RAYLAB_IMAGE_BYTERUN_H
#define RAYLAB_IMAGE_BYTERUN_H

#include <stddef.h>

#include "image/image_private.h"

/* The most bytes byterun_pack can produce for size input bytes: a control
 * byte per 128 literal bytes. */
size_t byterun_max_packed_size(size_t size);

/* Packs size bytes into out (byterun_max_packed_size(size) bytes) and
 * returns the packed length. Runs of 3 or more equal bytes become repeat
 * runs; so does a run of 2 that does not interrupt a literal run. */
size_t byterun_pack(const unsigned char *in, size_t size, unsigned char *out);

typedef enum byterun_status {
    BYTERUN_OK,
    BYTERUN_END_OF_DATA, /* the source (or limit) ended first */
    BYTERUN_OVERRUN      /* a run went past the end of the row */
} byterun_status;

/* Unpacks exactly size bytes from source, reading no further than the
 * absolute position limit. */
byterun_status byterun_unpack(image_source *source, unsigned long long limit, unsigned char *out, size_t size);

#endif
