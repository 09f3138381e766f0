/* Byte sinks for the writers: a FILE (seekable for header patching) and a
 * growable memory buffer with a position, so tests can patch headers too. */
#include "image/image_private.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static int file_sink_write(void *user, const void *data, size_t size)
{
    return fwrite(data, 1, size, (FILE *)user) == size ? 0 : -1;
}

static int file_sink_seek(void *user, long offset)
{
    return fseek((FILE *)user, offset, SEEK_SET) == 0 ? 0 : -1;
}

image_sink image_sink_file(FILE *file)
{
    image_sink sink;
    sink.write = file_sink_write;
    sink.seek = file_sink_seek;
    sink.user = file;
    return sink;
}

static int memory_buffer_reserve(memory_buffer *buffer, size_t needed)
{
    size_t capacity = buffer->capacity ? buffer->capacity : 4096;
    unsigned char *grown;
    if (needed <= buffer->capacity)
        return 0;
    while (capacity < needed) {
        if (capacity > SIZE_MAX / 2) {
            capacity = needed;
            break;
        }
        capacity *= 2;
    }
    grown = realloc(buffer->data, capacity);
    if (!grown) {
#ifdef ENOMEM /* (not C99's, but every hosted errno.h we know has it) */
        errno = ENOMEM;
#endif
        return -1;
    }
    buffer->data = grown;
    buffer->capacity = capacity;
    return 0;
}

static int memory_sink_write(void *user, const void *data, size_t size)
{
    memory_buffer *buffer = user;
    if (size > SIZE_MAX - buffer->position) {
        errno = EOVERFLOW;
        return -1;
    }
    if (memory_buffer_reserve(buffer, buffer->position + size) != 0)
        return -1;
    if (size > 0)
        memcpy(buffer->data + buffer->position, data, size);
    buffer->position += size;
    if (buffer->position > buffer->size)
        buffer->size = buffer->position;
    return 0;
}

static int memory_sink_seek(void *user, long offset)
{
    memory_buffer *buffer = user;
    if (offset < 0 || (unsigned long)offset > buffer->size) {
        errno = EINVAL;
        return -1;
    }
    buffer->position = (size_t)offset;
    return 0;
}

image_sink image_sink_memory(memory_buffer *buffer)
{
    image_sink sink;
    sink.write = memory_sink_write;
    sink.seek = memory_sink_seek;
    sink.user = buffer;
    return sink;
}

void memory_buffer_free(memory_buffer *buffer)
{
    free(buffer->data);
    buffer->data = NULL;
    buffer->size = buffer->capacity = buffer->position = 0;
}
