/* PLY, the Stanford polygon file format (Turk, "The PLY Polygon File
 * Format", 1994): a text header of elements and their properties, then
 * the data, as text or binary in either byte order.
 *
 *   ply
 *   format ascii 1.0 | binary_little_endian 1.0 | binary_big_endian 1.0
 *   element vertex N     property TYPE x, y, z (required), nx, ny, nz
 *   element face M       property list COUNT_TYPE INDEX_TYPE vertex_indices
 *   end_header
 *
 * Any scalar type (char/int8 ... double/float64) for any property, vertex
 * properties in any order, faces fanned into triangles, other properties
 * and elements read and skipped. Binary fields are assembled byte by byte
 * in the file's order, so a big-endian host reads the same values. The
 * vertex element must come before the face element (as every exporter
 * writes them). */
#include <math.h>
#include <stdlib.h>

#include "geom/mesh_format.h"
#include "geom/trianglelist.h"
#include "util/grow.h"

typedef enum ply_type {
    PLY_NONE,
    PLY_INT8,
    PLY_UINT8,
    PLY_INT16,
    PLY_UINT16,
    PLY_INT32,
    PLY_UINT32,
    PLY_FLOAT32,
    PLY_FLOAT64
} ply_type;

typedef struct ply_type_info {
    const char *name, *alias;
    int size;
    int integral;
} ply_type_info;

static const ply_type_info ply_types[] = {
    {"", "", 0, 0},          {"char", "int8", 1, 1},     {"uchar", "uint8", 1, 1},   {"short", "int16", 2, 1},
    {"ushort", "uint16", 2, 1}, {"int", "int32", 4, 1}, {"uint", "uint32", 4, 1}, {"float", "float32", 4, 0},
    {"double", "float64", 8, 0}};

/* What a property means to RayLab. */
typedef enum ply_role { ROLE_NONE, ROLE_X, ROLE_Y, ROLE_Z, ROLE_NX, ROLE_NY, ROLE_NZ, ROLE_INDICES } ply_role;

static const char *const vertex_role_names[] = {"", "x", "y", "z", "nx", "ny", "nz"};

#define PLY_NAME_MAX 32

typedef struct ply_property {
    char name[PLY_NAME_MAX];
    ply_type type;       /* the value's, or a list's items' */
    ply_type count_type; /* a list's count; PLY_NONE for a scalar */
    ply_role role;
} ply_property;

typedef struct ply_element {
    char name[PLY_NAME_MAX];
    unsigned long long count;
    ply_property *properties;
    int property_count, property_capacity;
    int line;
    int has_normals; /* vertex: nx, ny and nz all given */
} ply_element;

typedef enum ply_encoding { PLY_ASCII, PLY_LITTLE_ENDIAN, PLY_BIG_ENDIAN } ply_encoding;

typedef struct ply_file {
    mesh_reader *r;
    ply_encoding encoding;
    int has_format;
    ply_element *elements;
    int element_count, element_capacity;
    int vertex_element, face_element; /* -1 when absent */
    uint32_t *vertices;               /* the file's vertex i is the list's vertices[i] */
    unsigned long long vertex_count;
} ply_file;

/* ---- the header ---- */

/* A name as the header gives it; a longer one is cut (and then matches no
 * name RayLab looks for). */
static void copy_name(char *to, const char *from)
{
    size_t n = strlen(from);
    if (n >= PLY_NAME_MAX)
        n = PLY_NAME_MAX - 1;
    memcpy(to, from, n);
    to[n] = '\0';
}

static int header_word(mesh_reader *r, const char *what)
{
    int status = mesh_token(r, 1);
    if (status == 0)
        return mesh_error_at_line(r, r->line, r->column, "the header line ends before %s", what);
    return status < 0 ? -1 : 0;
}

static ply_type type_named(const char *name)
{
    int i;
    for (i = 1; i < (int)(sizeof ply_types / sizeof ply_types[0]); i++)
        if (strcmp(name, ply_types[i].name) == 0 || strcmp(name, ply_types[i].alias) == 0)
            return (ply_type)i;
    return PLY_NONE;
}

static int read_type(mesh_reader *r, ply_type *type)
{
    if (header_word(r, "a property's type") != 0)
        return -1;
    *type = type_named(r->token);
    if (*type == PLY_NONE)
        return mesh_error_at_token(r, "unknown PLY property type '%s': expected char, uchar, short, ushort, int, "
                                      "uint, float or double (or int8 ... float64)", r->token);
    return 0;
}

static int read_format(mesh_reader *r, ply_file *f)
{
    if (header_word(r, "the format") != 0)
        return -1;
    if (strcmp(r->token, "ascii") == 0)
        f->encoding = PLY_ASCII;
    else if (strcmp(r->token, "binary_little_endian") == 0)
        f->encoding = PLY_LITTLE_ENDIAN;
    else if (strcmp(r->token, "binary_big_endian") == 0)
        f->encoding = PLY_BIG_ENDIAN;
    else
        return mesh_error_at_token(r, "unknown PLY format '%s': expected ascii, binary_little_endian or "
                                      "binary_big_endian", r->token);
    if (header_word(r, "the format's version") != 0)
        return -1;
    if (strcmp(r->token, "1.0") != 0 && strcmp(r->token, "1") != 0)
        return mesh_error_at_token(r, "PLY version '%s' is not supported: RayLab reads version 1.0", r->token);
    f->has_format = 1;
    return mesh_skip_line(r);
}

static int read_element(mesh_reader *r, ply_file *f)
{
    ply_element *e, *grown;
    double count;
    const char *why;
    grown = rl_grow_array(f->elements, &f->element_capacity, f->element_count + 1, sizeof *f->elements);
    if (!grown)
        return mesh_error_in_file(r, "out of memory reading the PLY header");
    f->elements = grown;
    e = &f->elements[f->element_count];
    memset(e, 0, sizeof *e);
    e->line = r->token_line;
    if (header_word(r, "the element's name") != 0)
        return -1;
    copy_name(e->name, r->token);
    if (header_word(r, "the element's count") != 0)
        return -1;
    if (mesh_token_value(r, &count, &why) != 0 || count < 0.0 || count != floor(count) || count > 4294967295.0)
        return mesh_error_at_token(r, "the count of element '%s' must be a whole number from 0 to 4294967295, "
                                      "not '%s'", e->name, r->token);
    e->count = (unsigned long long)count;
    f->element_count++;
    if (strcmp(e->name, "vertex") == 0 && f->vertex_element < 0)
        f->vertex_element = f->element_count - 1;
    else if (strcmp(e->name, "face") == 0 && f->face_element < 0)
        f->face_element = f->element_count - 1;
    return mesh_skip_line(r);
}

static ply_role role_of(const ply_file *f, const ply_property *p)
{
    int element = f->element_count - 1, i;
    if (element == f->vertex_element && p->count_type == PLY_NONE) {
        for (i = ROLE_X; i <= ROLE_NZ; i++)
            if (strcmp(p->name, vertex_role_names[i]) == 0)
                return (ply_role)i;
    } else if (element == f->face_element && p->count_type != PLY_NONE &&
               (strcmp(p->name, "vertex_indices") == 0 || strcmp(p->name, "vertex_index") == 0)) {
        return ROLE_INDICES;
    }
    return ROLE_NONE;
}

static int read_property(mesh_reader *r, ply_file *f)
{
    ply_element *e;
    ply_property p, *grown;
    int i;
    if (f->element_count == 0)
        return mesh_error_at_token(r, "a property before any element");
    e = &f->elements[f->element_count - 1];
    memset(&p, 0, sizeof p);
    if (header_word(r, "the property's type") != 0)
        return -1;
    if (strcmp(r->token, "list") == 0) {
        if (read_type(r, &p.count_type) != 0)
            return -1;
        if (!ply_types[p.count_type].integral)
            return mesh_error_at_token(r, "a list's count must be of an integer type, not '%s'", r->token);
        if (read_type(r, &p.type) != 0)
            return -1;
    } else if ((p.type = type_named(r->token)) == PLY_NONE) {
        return mesh_error_at_token(r, "unknown PLY property type '%s': expected char, uchar, short, ushort, int, "
                                      "uint, float, double (or int8 ... float64) or list", r->token);
    }
    if (header_word(r, "the property's name") != 0)
        return -1;
    copy_name(p.name, r->token);
    p.role = role_of(f, &p);
    for (i = 0; i < e->property_count; i++)
        if (p.role != ROLE_NONE && e->properties[i].role == p.role)
            return mesh_error_at_token(r, "element '%s' has a second property '%s'", e->name, p.name);
    if (f->element_count - 1 == f->face_element && p.role == ROLE_INDICES && !ply_types[p.type].integral &&
        p.type != PLY_FLOAT32 && p.type != PLY_FLOAT64)
        return mesh_error_at_token(r, "vertex indices of an unknown type");
    grown = rl_grow_array(e->properties, &e->property_capacity, e->property_count + 1, sizeof *e->properties);
    if (!grown)
        return mesh_error_in_file(r, "out of memory reading the PLY header");
    e->properties = grown;
    e->properties[e->property_count++] = p;
    return mesh_skip_line(r);
}

static int has_role(const ply_element *e, ply_role role)
{
    int i;
    for (i = 0; i < e->property_count; i++)
        if (e->properties[i].role == role)
            return 1;
    return 0;
}

/* The least an element's data can take: text needs a character and a
 * separator a value (a face at least four values), binary the fixed sizes
 * and each list's count (a face list at least three indices). */
static unsigned long long least_bytes_each(const ply_file *f, const ply_element *e)
{
    unsigned long long bytes = 0;
    int i;
    for (i = 0; i < e->property_count; i++) {
        const ply_property *p = &e->properties[i];
        int items = p->role == ROLE_INDICES ? 3 : 0;
        if (f->encoding == PLY_ASCII)
            bytes += 2u * (unsigned)(p->count_type != PLY_NONE ? 1 + items : 1);
        else if (p->count_type != PLY_NONE)
            bytes += (unsigned)(ply_types[p->count_type].size + items * ply_types[p->type].size);
        else
            bytes += (unsigned)ply_types[p->type].size;
    }
    return bytes;
}

/* Counts the file cannot hold are refused before anything is allocated. */
static int check_header(mesh_reader *r, ply_file *f)
{
    unsigned long long need = 0, left = mesh_remaining(r);
    int i;
    if (!f->has_format)
        return mesh_error_at_line(r, 1, 1, "the PLY header has no 'format' line");
    if (f->vertex_element < 0)
        return mesh_error_in_file(r, "the PLY file has no vertex element");
    if (f->face_element < 0)
        return mesh_error_in_file(r, "the PLY file has no face element (a point cloud?): RayLab reads faces");
    if (f->face_element < f->vertex_element)
        return mesh_error_at_line(r, f->elements[f->face_element].line, 1,
                                  "the face element comes before the vertex element: RayLab reads vertices first");
    for (i = ROLE_X; i <= ROLE_Z; i++)
        if (!has_role(&f->elements[f->vertex_element], (ply_role)i))
            return mesh_error_at_line(r, f->elements[f->vertex_element].line, 1,
                                      "the vertex element has no property '%s'", vertex_role_names[i]);
    f->elements[f->vertex_element].has_normals = has_role(&f->elements[f->vertex_element], ROLE_NX) &&
                                                 has_role(&f->elements[f->vertex_element], ROLE_NY) &&
                                                 has_role(&f->elements[f->vertex_element], ROLE_NZ);
    if (!has_role(&f->elements[f->face_element], ROLE_INDICES))
        return mesh_error_at_line(r, f->elements[f->face_element].line, 1,
                                  "the face element has no list property 'vertex_indices' (or 'vertex_index')");
    for (i = 0; i < f->element_count; i++) {
        const ply_element *e = &f->elements[i];
        unsigned long long each = least_bytes_each(f, e);
        if (e->count > 0 && e->property_count == 0)
            return mesh_error_at_line(r, e->line, 1, "element '%s' has no properties", e->name);
        need += each * e->count; /* counts < 2^32, each < 2^20: no overflow */
        if (need > left + (f->encoding == PLY_ASCII ? 1u : 0u))
            return mesh_error_at_line(r, e->line, 1,
                                      "the header promises more data than the file holds: %llu '%s' elements "
                                      "need at least %llu bytes with those before them, %llu follow the header",
                                      e->count, e->name, need, left);
    }
    return 0;
}

static int read_header(mesh_reader *r, ply_file *f)
{
    int status = mesh_token(r, 1);
    if (status < 0)
        return -1;
    if (status == 0 || strcmp(r->token, "ply") != 0)
        return mesh_error_at_line(r, 1, 1, "not a PLY file (it does not start with 'ply')");
    if (mesh_skip_line(r) != 0)
        return -1;
    for (;;) {
        if ((status = mesh_token(r, 0)) < 0)
            return -1;
        if (status == 0)
            return mesh_error_at_token(r, "the file ends in the PLY header: expected 'end_header'");
        if (strcmp(r->token, "end_header") == 0)
            break;
        if (strcmp(r->token, "comment") == 0 || strcmp(r->token, "obj_info") == 0) {
            status = mesh_skip_line(r);
        } else if (strcmp(r->token, "format") == 0) {
            status = read_format(r, f);
        } else if (strcmp(r->token, "element") == 0) {
            status = read_element(r, f);
        } else if (strcmp(r->token, "property") == 0) {
            status = read_property(r, f);
        } else {
            return mesh_error_at_token(r, "unknown PLY header line '%s': expected format, comment, element, "
                                          "property or end_header", r->token);
        }
        if (status != 0)
            return -1;
    }
    /* The data starts after end_header's line break. */
    if (mesh_skip_line(r) != 0)
        return -1;
    return check_header(r, f);
}

/* ---- values ---- */

/* Where a value is, for messages: "property 'x' of vertex 5". */
typedef struct ply_place {
    const ply_element *element;
    unsigned long long instance;
    const ply_property *property;
} ply_place;

static uint64_t field_bits(const unsigned char *p, int size, ply_encoding encoding)
{
    uint64_t bits = 0;
    int i;
    for (i = 0; i < size; i++)
        bits = bits << 8 | p[encoding == PLY_BIG_ENDIAN ? i : size - 1 - i];
    return bits;
}

static double decode(const unsigned char *p, ply_type type, ply_encoding encoding)
{
    uint64_t bits = field_bits(p, ply_types[type].size, encoding);
    switch (type) {
    case PLY_INT8:
        return bits >= 0x80u ? (double)bits - 256.0 : (double)bits;
    case PLY_INT16:
        return bits >= 0x8000u ? (double)bits - 65536.0 : (double)bits;
    case PLY_INT32:
        return bits >= 0x80000000u ? (double)bits - 4294967296.0 : (double)bits;
    case PLY_FLOAT32:
        return (double)mesh_float_from_bits((uint32_t)bits);
    case PLY_FLOAT64:
        return mesh_double_from_bits(bits);
    default:
        return (double)bits;
    }
}

/* "property 'x' of vertex 5" (instances count from 1 in messages) */
static void describe(const ply_place *place, char *what, size_t size)
{
    snprintf(what, size, "property '%s' of %s %llu", place->property->name, place->element->name,
             place->instance + 1);
}

static int error_at_value(mesh_reader *r, const ply_file *f, unsigned long long at, const ply_place *place,
                          const char *format, const char *detail)
{
    char what[128];
    describe(place, what, sizeof what);
    if (f->encoding == PLY_ASCII)
        return mesh_error_at_token(r, format, what, detail);
    return mesh_error_at_offset(r, at, format, what, detail);
}

/* "expected a number for property 'x' of vertex 2 but found 'zero': not
 * a number" (text) */
static int error_not_a_number(mesh_reader *r, const ply_file *f, unsigned long long at, const ply_place *place,
                              const char *why)
{
    char found[MESH_TOKEN_MAX + 64];
    snprintf(found, sizeof found, "'%s': %s", r->token, why);
    return error_at_value(r, f, at, place, "expected a number for %s but found %s", found);
}

/* The next value of the given type. *at receives its offset (binary). */
static int read_value(mesh_reader *r, const ply_file *f, ply_type type, const ply_place *place, double *value,
                      unsigned long long *at)
{
    const char *why;
    int status;
    *at = mesh_offset(r);
    if (f->encoding != PLY_ASCII) {
        const unsigned char *p = mesh_bytes(r, (size_t)ply_types[type].size);
        char what[128];
        if (!p) {
            describe(place, what, sizeof what);
            return mesh_error_truncated(r, *at, what);
        }
        *value = decode(p, type, f->encoding);
        return 0;
    }
    if ((status = mesh_token(r, 0)) < 0)
        return -1;
    if (status == 0)
        return error_at_value(r, f, *at, place, "the file ends before %s%s (is it truncated?)", "");
    if (mesh_token_value(r, value, &why) != 0)
        return error_not_a_number(r, f, *at, place, why);
    if (ply_types[type].integral && *value != floor(*value))
        return error_not_a_number(r, f, *at, place, "not a whole number");
    return 0;
}

/* Skips n values of one type. */
static int skip_values(mesh_reader *r, const ply_file *f, ply_type type, unsigned long long n, const ply_place *place)
{
    unsigned long long size = (unsigned long long)ply_types[type].size, at;
    double ignored;
    if (f->encoding != PLY_ASCII) {
        if (n * size > mesh_remaining(r))
            return mesh_error_truncated(r, mesh_offset(r), "the end of a list");
        while (n > 0) {
            unsigned long long chunk = n < MESH_BUFFER_SIZE / 8 ? n : MESH_BUFFER_SIZE / 8;
            if (!mesh_bytes(r, (size_t)(chunk * size)))
                return mesh_error_truncated(r, mesh_offset(r), "the end of a list");
            n -= chunk;
        }
        return 0;
    }
    for (; n > 0; n--)
        if (read_value(r, f, type, place, &ignored, &at) != 0)
            return -1;
    return 0;
}

/* A list's count: a whole number the rest of the file can hold. */
static int read_count(mesh_reader *r, const ply_file *f, const ply_place *place, unsigned long long *count,
                      unsigned long long *at_out)
{
    double value;
    unsigned long long at, least;
    if (read_value(r, f, place->property->count_type, place, &value, &at) != 0)
        return -1;
    least = f->encoding == PLY_ASCII ? 1u : (unsigned long long)ply_types[place->property->type].size;
    if (value < 0.0)
        return error_at_value(r, f, at, place, "the list count of %s is %s", "negative");
    if (value * (double)least > (double)mesh_remaining(r) + 1.0)
        return error_at_value(r, f, at, place, "the list count of %s is %s",
                              "larger than the rest of the file can hold");
    *count = (unsigned long long)value;
    if (at_out)
        *at_out = at;
    return 0;
}

/* Reads past one property's value (a list's count and items). */
static int skip_property(mesh_reader *r, const ply_file *f, const ply_place *place)
{
    unsigned long long count = 1;
    if (place->property->count_type != PLY_NONE && read_count(r, f, place, &count, NULL) != 0)
        return -1;
    return skip_values(r, f, place->property->type, count, place);
}

/* ---- the elements ---- */

static int read_vertex(mesh_reader *r, ply_file *f, const ply_element *e, unsigned long long i)
{
    double value[ROLE_NZ + 1] = {0};
    ply_place place;
    vec3 normal;
    long index;
    int k;
    place.element = e;
    place.instance = i;
    for (k = 0; k < e->property_count; k++) {
        const ply_property *p = &e->properties[k];
        unsigned long long at;
        double v;
        place.property = p;
        if (p->count_type != PLY_NONE) {
            if (skip_property(r, f, &place) != 0)
                return -1;
            continue;
        }
        if (read_value(r, f, p->type, &place, &v, &at) != 0)
            return -1;
        if (p->role == ROLE_NONE)
            continue;
        if (!isfinite(v))
            return error_at_value(r, f, at, &place, "%s is %s", mesh_not_finite(v));
        value[p->role] = v;
    }
    normal = vec3_make(value[ROLE_NX], value[ROLE_NY], value[ROLE_NZ]);
    index = mesh_vertex(r, vec3_make(value[ROLE_X], value[ROLE_Y], value[ROLE_Z]), e->has_normals ? &normal : NULL);
    if (index < 0)
        return -1;
    f->vertices[i] = (uint32_t)index;
    return 0;
}

/* The vertex indices of one face, fanned: (0 1 2), (0 2 3), ... */
static int read_indices(mesh_reader *r, ply_file *f, const ply_place *place)
{
    unsigned long long count, j, at;
    mesh_fan fan;
    mesh_fan_start(&fan);
    if (read_count(r, f, place, &count, &at) != 0)
        return -1;
    if (count < 3) {
        char detail[48];
        snprintf(detail, sizeof detail, "%llu vert%s", count, count == 1 ? "ex" : "ices");
        return error_at_value(r, f, at, place, "%s lists %s: a face needs at least 3", detail);
    }
    for (j = 0; j < count; j++) {
        double v;
        long vertex;
        if (read_value(r, f, place->property->type, place, &v, &at) != 0)
            return -1;
        if (!(v >= 0.0 && v < (double)f->vertex_count && v == floor(v))) {
            char detail[160];
            snprintf(detail, sizeof detail, "%.17g, but the file has %llu vertices (indices count from 0)", v,
                     f->vertex_count);
            return error_at_value(r, f, at, place, "a vertex index of %s is %s", detail);
        }
        vertex = (long)f->vertices[(unsigned long long)v];
        if (mesh_fan_add(r, &fan, vertex) != 0)
            return -1;
    }
    return 0;
}

/* A face, or an instance of an element RayLab skips (whose properties
 * have no role). */
static int read_face_or_skip(mesh_reader *r, ply_file *f, const ply_element *e, unsigned long long i)
{
    ply_place place;
    int k;
    place.element = e;
    place.instance = i;
    for (k = 0; k < e->property_count; k++) {
        place.property = &e->properties[k];
        if ((place.property->role == ROLE_INDICES ? read_indices(r, f, &place) : skip_property(r, f, &place)) != 0)
            return -1;
    }
    return 0;
}

static int read_elements(mesh_reader *r, ply_file *f)
{
    int i;
    for (i = 0; i < f->element_count; i++) {
        const ply_element *e = &f->elements[i];
        unsigned long long j;
        int (*read_one)(mesh_reader *, ply_file *, const ply_element *, unsigned long long) =
            i == f->vertex_element ? read_vertex : read_face_or_skip;
        if ((i == f->vertex_element && e->count > (unsigned long long)TRIANGLELIST_MAX_VERTICES) ||
            (i == f->face_element && e->count > (unsigned long long)TRIANGLELIST_MAX_TRIANGLES))
            return mesh_error_at_line(r, e->line, 1, "%llu %s elements are more than a Trianglelist holds", e->count,
                                      e->name);
        if (i == f->vertex_element) {
            f->vertex_count = e->count;
            f->vertices = rl_malloc_array((size_t)e->count, sizeof *f->vertices);
            if (!f->vertices || trianglelist_reserve(r->list, (long)e->count, 0) != 0)
                return mesh_error_in_file(r, "out of memory for %llu vertices", e->count);
        } else if (i == f->face_element && trianglelist_reserve(r->list, 0, (long)e->count) != 0) {
            return mesh_error_in_file(r, "out of memory for %llu faces", e->count);
        }
        for (j = 0; j < e->count; j++)
            if (read_one(r, f, e, j) != 0)
                return -1;
    }
    return 0;
}

static void warn_trailing(mesh_reader *r, const ply_file *f)
{
    if (f->encoding != PLY_ASCII) {
        if (mesh_remaining(r) > 0)
            mesh_warn(r, srcloc_file(r->name), "%llu bytes after the last element are ignored", mesh_remaining(r));
        return;
    }
    if (mesh_token(r, 0) > 0)
        mesh_warn(r, srcloc_make(r->name, r->token_line, r->token_column), "text after the last element is ignored");
}

static int read_ply(mesh_reader *r)
{
    ply_file f;
    int status, i;
    memset(&f, 0, sizeof f);
    f.r = r;
    f.vertex_element = f.face_element = -1;
    status = read_header(r, &f) == 0 && read_elements(r, &f) == 0 ? 0 : -1;
    if (status == 0)
        warn_trailing(r, &f);
    for (i = 0; i < f.element_count; i++)
        free(f.elements[i].properties);
    free(f.elements);
    free(f.vertices);
    return status;
}

const mesh_format_ops mesh_ply_ops = {MESH_FORMAT_PLY, "ply", "PLY", read_ply};
