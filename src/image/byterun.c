/* ByteRun1 packing and unpacking (byterun.h). */
#include "image/byterun.h"

#include <string.h>

size_t byterun_max_packed_size(size_t size) { return size + (size + 127) / 128; }

/* Equal bytes starting at in[0], at most 128 (the longest repeat run). */
static size_t repeat_length(const unsigned char *in, size_t size)
{
    size_t n = 1;
    while (n < size && n < 128 && in[n] == in[0])
        n++;
    return n;
}

/* Bytes from in[0] worth sending literally: up to the start of a run of 3
 * equal bytes (a repeat run then saves space), at most 128. */
static size_t literal_length(const unsigned char *in, size_t size)
{
    size_t n = 1;
    while (n < size && n < 128) {
        if (n + 2 < size && in[n] == in[n + 1] && in[n] == in[n + 2])
            break;
        n++;
    }
    return n;
}

size_t byterun_pack(const unsigned char *in, size_t size, unsigned char *out)
{
    size_t at = 0, used = 0, n;
    while (at < size) {
        n = repeat_length(in + at, size - at);
        if (n >= 2) {
            out[used++] = (unsigned char)(257 - n); /* -(n - 1) as a byte */
            out[used++] = in[at];
        } else {
            n = literal_length(in + at, size - at);
            out[used++] = (unsigned char)(n - 1);
            memcpy(out + used, in + at, n);
            used += n;
        }
        at += n;
    }
    return used;
}

static int next_byte(image_source *source, unsigned long long limit)
{
    return source->position < limit ? image_source_read_byte(source) : -1;
}

byterun_status byterun_unpack(image_source *source, unsigned long long limit, unsigned char *out, size_t size)
{
    size_t at = 0, n;
    int control, value;
    while (at < size) {
        control = next_byte(source, limit);
        if (control < 0)
            return BYTERUN_END_OF_DATA;
        if (control == 128)
            continue;
        if (control < 128) {
            n = (size_t)control + 1;
            if (n > size - at)
                return BYTERUN_OVERRUN;
            if (source->position + n > limit || image_source_read(source, out + at, n) != 0)
                return BYTERUN_END_OF_DATA;
        } else {
            n = (size_t)(257 - control);
            if (n > size - at)
                return BYTERUN_OVERRUN;
            value = next_byte(source, limit);
            if (value < 0)
                return BYTERUN_END_OF_DATA;
            memset(out + at, value, n);
        }
        at += n;
    }
    return BYTERUN_OK;
}
