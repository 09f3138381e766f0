/* Byte sources for the readers, and the endian helpers of the headers. */
#include "image/image_private.h"

#include <errno.h>
#include <limits.h>
#include <string.h>

#include "platform/platform.h"

int image_source_open_file(image_source *source, const char *path, rl_error *err)
{
    unsigned long long size;
    int status;
    FILE *file = fopen(path, "rb");
    memset(source, 0, sizeof *source);
    source->name = path;
    if (!file) {
        rl_error_set(err, srcloc_file(path), "cannot open the image: %s", strerror(errno));
        return -1;
    }
    /* The size bounds what a header may promise; a pipe has none. */
    status = platform_regular_file_size(file, &size);
    if (status != 0) {
        if (status > 0)
            rl_error_set(err, srcloc_file(path), "cannot read the image: it is not a regular file");
        else
            rl_error_set(err, srcloc_file(path), "cannot read the image: %s", strerror(errno));
        fclose(file);
        return -1;
    }
    source->file = file;
    source->size = size;
    return 0;
}

void image_source_memory(image_source *source, const unsigned char *data, size_t size, const char *name)
{
    memset(source, 0, sizeof *source);
    source->data = data;
    source->size = size;
    source->name = name;
}

void image_source_close(image_source *source)
{
    if (source->file)
        fclose(source->file);
    source->file = NULL;
}

int image_source_read(image_source *source, void *buffer, size_t size)
{
    if (size > image_source_remaining(source))
        return -1;
    if (source->file) {
        if (fread(buffer, 1, size, source->file) != size)
            return -1;
    } else if (size > 0) {
        memcpy(buffer, source->data + source->position, size);
    }
    source->position += size;
    return 0;
}

int image_source_read_byte(image_source *source)
{
    int c;
    if (source->position >= source->size)
        return -1;
    if (source->file) {
        c = getc(source->file);
        if (c == EOF)
            return -1;
    } else {
        c = source->data[source->position];
    }
    source->position++;
    return c;
}

/* fseek takes a long, which may be 32 bits: longer distances are taken in
 * steps from the start (a binary stream may seek relative to where it is). */
static int seek_from_start(FILE *file, unsigned long long position)
{
    if (fseek(file, 0, SEEK_SET) != 0)
        return -1;
    while (position > 0) {
        long step = position > (unsigned long long)LONG_MAX ? LONG_MAX : (long)position;
        if (fseek(file, step, SEEK_CUR) != 0)
            return -1;
        position -= (unsigned long long)step;
    }
    return 0;
}

int image_source_seek(image_source *source, unsigned long long position)
{
    if (position > source->size)
        return -1;
    if (source->file && seek_from_start(source->file, position) != 0)
        return -1;
    source->position = position;
    return 0;
}

unsigned long long image_source_remaining(const image_source *source)
{
    return source->position < source->size ? source->size - source->position : 0;
}

unsigned image_get_u16_be(const unsigned char *p) { return (unsigned)p[0] << 8 | p[1]; }

unsigned image_get_u16_le(const unsigned char *p) { return (unsigned)p[1] << 8 | p[0]; }

unsigned long image_get_u32_be(const unsigned char *p)
{
    return (unsigned long)p[0] << 24 | (unsigned long)p[1] << 16 | (unsigned long)p[2] << 8 | p[3];
}

void image_put_u16_be(unsigned char *p, unsigned value)
{
    p[0] = (unsigned char)(value >> 8 & 0xff);
    p[1] = (unsigned char)(value & 0xff);
}

void image_put_u16_le(unsigned char *p, unsigned value)
{
    p[0] = (unsigned char)(value & 0xff);
    p[1] = (unsigned char)(value >> 8 & 0xff);
}

void image_put_u32_be(unsigned char *p, unsigned long value)
{
    p[0] = (unsigned char)(value >> 24 & 0xff);
    p[1] = (unsigned char)(value >> 16 & 0xff);
    p[2] = (unsigned char)(value >> 8 & 0xff);
    p[3] = (unsigned char)(value & 0xff);
}

void image_printable_id(const unsigned char *id, char *text)
{
    int i;
    for (i = 0; i < 4; i++)
        text[i] = id[i] >= 0x20 && id[i] < 0x7f ? (char)id[i] : '?';
    text[4] = '\0';
}
