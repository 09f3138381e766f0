/* `smooth` (src/geom/trianglelist.c): angle-weighted vertex normals, the
 * file's normals interpolated at a hit, flat shading without it; and a UV
 * sphere from OBJ, with and without vn, shaded much closer to the analytic
 * Sphere than its flat facets. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/world.h"
#include "mesh_support.h"
#include "raylab/parser.h"
#include "raylab/render.h"

static int prepare_list(object *list)
{
    rl_error err;
    return list->ops->prepare(list, NULL, &err);
}

/* The kept triangle with corner p, and which corner it is. */
static long find_corner(const object *list, vec3 p, int *k)
{
    long i;
    for (i = 0; i < trianglelist_kept_count(list); i++) {
        vec3 c[3];
        trianglelist_corners(list, i, c);
        for (*k = 0; *k < 3; (*k)++)
            if (c[*k].x == p.x && c[*k].y == p.y && c[*k].z == p.z)
                return i;
    }
    return -1;
}

/* A cube's corner at the origin, its three faces outward (-x, -y, -z),
 * the z = 0 face cut into two triangles there. Angle weighting counts each
 * face by its 90 degrees, so the normal is -(1,1,1)/sqrt(3); an average
 * of the triangles' normals would lean to -z, (-1,-1,-2)/sqrt(6). */
START_TEST(test_vertex_normals_are_angle_weighted)
{
    object *list = trianglelist_new();
    vec3 o = vec3_make(0, 0, 0), n;
    double third = 1.0 / sqrt(3.0);
    long i;
    int k;
    trianglelist_add(list, o, vec3_make(0, 1, 0), vec3_make(1, 1, 0));
    trianglelist_add(list, o, vec3_make(1, 1, 0), vec3_make(1, 0, 0));
    trianglelist_add(list, o, vec3_make(1, 0, 0), vec3_make(0, 0, 1));
    trianglelist_add(list, o, vec3_make(0, 0, 1), vec3_make(0, 1, 0));
    trianglelist_set_smooth(list, 1);
    ck_assert(!trianglelist_has_normals(list));
    ck_assert_int_eq(prepare_list(list), 0);
    ck_assert(trianglelist_has_normals(list));
    i = find_corner(list, o, &k);
    ck_assert_int_ge(i, 0);
    n = trianglelist_corner_normal(list, i, k);
    ck_assert_vec3_near(n, -third, -third, -third, 1e-7); /* floats */
    /* (1,1,0): only the two z = 0 triangles: -z */
    i = find_corner(list, vec3_make(1, 1, 0), &k);
    ck_assert_vec3_near(trianglelist_corner_normal(list, i, k), 0, 0, -1, 0.0);
    list->ops->destroy(list);
}
END_TEST

/* The budget: 64 bytes a triangle, and 12 a vertex for the normals. */
START_TEST(test_smooth_memory_budget)
{
    object *list = trianglelist_new();
    int i, j;
    size_t bytes, budget;
    for (i = 0; i < 100; i++)
        for (j = 0; j < 100; j++) {
            vec3 p00 = vec3_make(i, j, sin(0.3 * i) * cos(0.2 * j));
            vec3 p10 = vec3_make(i + 1, j, sin(0.3 * (i + 1)) * cos(0.2 * j));
            vec3 p01 = vec3_make(i, j + 1, sin(0.3 * i) * cos(0.2 * (j + 1)));
            vec3 p11 = vec3_make(i + 1, j + 1, sin(0.3 * (i + 1)) * cos(0.2 * (j + 1)));
            ck_assert_int_eq(trianglelist_add(list, p00, p10, p11), 0);
            ck_assert_int_eq(trianglelist_add(list, p00, p11, p01), 0);
        }
    trianglelist_set_smooth(list, 1);
    ck_assert_int_eq(prepare_list(list), 0);
    ck_assert(trianglelist_has_normals(list));
    bytes = trianglelist_memory(list);
    budget = 64 * 20000 + 12 * (size_t)trianglelist_vertex_count(list);
    ck_assert_msg(bytes <= budget, "%zu bytes, budget %zu", bytes, budget);
    list->ops->destroy(list);
}
END_TEST

/* A ray down the z axis onto the triangle (0,0,0) (1,0,0) (0,1,0) at
 * barycentrics u = 0.2, v = 0.3. */
static hit hit_at_barycentrics(object *list, vec3 *point)
{
    ray r;
    hit h;
    geom_ctx ctx;
    geom_ctx_init(&ctx);
    r.origin = vec3_make(0.2, 0.3, 5.0);
    r.direction = vec3_make(0, 0, -1);
    ck_assert(object_intersect(list, &r, 0.0, INFINITY, &h, &ctx));
    geom_ctx_free(&ctx);
    *point = hit_point(&h, &r);
    return h;
}

START_TEST(test_file_normals_are_interpolated)
{
    object *list = trianglelist_new();
    vec3 n0 = vec3_make(0, 0, 1), n1 = vec3_make(1, 0, 1), n2 = vec3_make(0, -2, 2), point, n, want;
    long a = trianglelist_vertex(list, vec3_make(0, 0, 0), &n0);
    long b = trianglelist_vertex(list, vec3_make(1, 0, 0), &n1);
    long c = trianglelist_vertex(list, vec3_make(0, 1, 0), &n2);
    hit h;
    ck_assert_int_eq(trianglelist_add_indexed(list, a, b, c), 0);
    trianglelist_set_smooth(list, 1);
    ck_assert_int_eq(prepare_list(list), 0);
    h = hit_at_barycentrics(list, &point);
    ck_assert(fabs(h.u - 0.2) < 1e-15 && fabs(h.v - 0.3) < 1e-15);
    n = hit_normal(&h, point);
    /* 0.5 (0,0,1) + 0.2 (1,0,1)/sqrt2 + 0.3 (0,-1,1)/sqrt2, normalised */
    want = vec3_normalize(vec3_make(0.2 / sqrt(2.0), -0.3 / sqrt(2.0), 0.5 + 0.5 / sqrt(2.0)));
    ck_assert_vec3_near(n, want.x, want.y, want.z, 1e-7);
    list->ops->destroy(list);
}
END_TEST

/* A corner normal facing away from the triangle's side is turned round
 * (a file's normals and its winding need not agree). */
START_TEST(test_corner_normals_face_the_triangles_side)
{
    object *list = trianglelist_new();
    vec3 down = vec3_make(0, 0, -1), point, n;
    long a = trianglelist_vertex(list, vec3_make(0, 0, 0), &down);
    long b = trianglelist_vertex(list, vec3_make(1, 0, 0), &down);
    long c = trianglelist_vertex(list, vec3_make(0, 1, 0), &down);
    hit h;
    ck_assert_int_eq(trianglelist_add_indexed(list, a, b, c), 0); /* geometric normal +z */
    trianglelist_set_smooth(list, 1);
    ck_assert_int_eq(prepare_list(list), 0);
    h = hit_at_barycentrics(list, &point);
    n = hit_normal(&h, point);
    ck_assert_vec3_near(n, 0, 0, 1, 0.0);
    list->ops->destroy(list);
}
END_TEST

START_TEST(test_without_smooth_the_facets_are_flat)
{
    object *list = trianglelist_new();
    vec3 n0 = vec3_make(1, 1, 1), point;
    long a = trianglelist_vertex(list, vec3_make(0, 0, 0), &n0);
    long b = trianglelist_vertex(list, vec3_make(1, 0, 0), &n0);
    long c = trianglelist_vertex(list, vec3_make(0, 1, 0), &n0);
    hit h;
    ck_assert_int_eq(trianglelist_add_indexed(list, a, b, c), 0);
    ck_assert(trianglelist_has_normals(list));
    ck_assert_int_eq(prepare_list(list), 0);
    ck_assert(!trianglelist_has_normals(list)); /* dropped: 12 bytes a vertex saved */
    h = hit_at_barycentrics(list, &point);
    ck_assert_vec3_near(hit_normal(&h, point), 0, 0, 1, 0.0);
    list->ops->destroy(list);
}
END_TEST

/* Two triangles sharing an edge, each corner with its facet's normal (as
 * a PLY written corner by corner has them): six vertices while building;
 * a flat list merges them by position (four), a smooth one keeps them. */
START_TEST(test_flat_lists_merge_what_normals_kept_apart)
{
    static const double corners[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}}};
    vec3 up = vec3_make(0, 0, 1), tilted = vec3_make(-0.5, -0.5, 1);
    int smooth, t, k;
    for (smooth = 0; smooth < 2; smooth++) {
        object *list = trianglelist_new();
        long index[3];
        for (t = 0; t < 2; t++) {
            for (k = 0; k < 3; k++)
                index[k] = trianglelist_vertex(list, vec3_make(corners[t][k][0], corners[t][k][1], corners[t][k][2]),
                                               t == 0 ? &up : &tilted);
            ck_assert_int_eq(trianglelist_add_indexed(list, index[0], index[1], index[2]), 0);
        }
        ck_assert_int_eq(trianglelist_vertex_count(list), 6);
        trianglelist_set_smooth(list, smooth);
        ck_assert_int_eq(prepare_list(list), 0);
        ck_assert_int_eq(trianglelist_vertex_count(list), smooth ? 6 : 4);
        ck_assert_int_eq(trianglelist_kept_count(list), 2);
        ck_assert(trianglelist_has_normals(list) == smooth);
        list->ops->destroy(list);
    }
}
END_TEST

/* ---- a UV sphere against the analytic one --------------------------------- */

#define SLICES 48
#define STACKS 24
#define WIDTH 160
#define HEIGHT 120

/* A unit sphere at the origin as OBJ: SLICES x STACKS quads (triangles at
 * the poles), with exact unit normals when with_normals. */
static void write_uv_sphere(const char *path, int with_normals)
{
    FILE *f = fopen(path, "w");
    int i, j;
    ck_assert_ptr_nonnull(f);
    fprintf(f, "v 0 0 1\n");
    if (with_normals)
        fprintf(f, "vn 0 0 1\n");
    for (i = 1; i < STACKS; i++)
        for (j = 0; j < SLICES; j++) {
            double theta = RL_PI * i / STACKS, phi = 2.0 * RL_PI * j / SLICES;
            double x = sin(theta) * cos(phi), y = sin(theta) * sin(phi), z = cos(theta);
            fprintf(f, "v %.17g %.17g %.17g\n", x, y, z);
            if (with_normals)
                fprintf(f, "vn %.17g %.17g %.17g\n", x, y, z);
        }
    fprintf(f, "v 0 0 -1\n");
    if (with_normals)
        fprintf(f, "vn 0 0 -1\n");
    /* vertex 1 is the north pole, 2 + (i - 1) SLICES + j ring i, the last the south pole */
    for (i = 0; i < STACKS; i++)
        for (j = 0; j < SLICES; j++) {
            int k = (j + 1) % SLICES, corner[4], n = 0, c;
            if (i == 0) {
                corner[n++] = 1;
            } else {
                corner[n++] = 2 + (i - 1) * SLICES + j;
            }
            if (i == STACKS - 1) {
                corner[n++] = 2 + (STACKS - 1) * SLICES;
            } else {
                corner[n++] = 2 + i * SLICES + j;
                corner[n++] = 2 + i * SLICES + k;
            }
            if (i > 0)
                corner[n++] = 2 + (i - 1) * SLICES + k;
            fprintf(f, "f");
            for (c = 0; c < n; c++)
                fprintf(f, with_normals ? " %d//%d" : " %d", corner[c], corner[c]);
            fprintf(f, "\n");
        }
    fclose(f);
}

static unsigned char *render_object(const char *dir, const char *object_text, const char *texture)
{
    char text[2048], name[1024];
    scene *s;
    rl_error err;
    render_settings rs;
    render_ctx *ctx;
    unsigned char *pixels = malloc(WIDTH * HEIGHT * 3);
    int y;
    ck_assert_ptr_nonnull(pixels);
    snprintf(name, sizeof name, "%s/sphere.rl", dir); /* the meshes are found beside it */
    snprintf(text, sizeof text,
             "Globals: picwidth %d picheight %d :end\n%s texture: %s :end :end\n"
             "Light: location 5 -8 6 :end\nCamera: location 0 -6 1.5 viewpoint 0 0 0 :end\n",
             WIDTH, HEIGHT, object_text, texture);
    ck_assert_msg(scene_parse_text(name, text, strlen(text), &s, NULL, &err) == 0, "%s", err.message);
    ck_assert_int_eq(scene_prepare(s, NULL, &err), 0);
    render_settings_from_globals(&rs, &s->globals);
    ctx = render_ctx_new(s, &rs, &err);
    ck_assert_ptr_nonnull(ctx);
    for (y = 0; y < HEIGHT; y++)
        ck_assert_int_eq(render_row(ctx, y, pixels + (size_t)y * WIDTH * 3, &err), 0);
    render_ctx_free(ctx);
    scene_free(s);
    return pixels;
}

/* Inside the analytic silhouette, 3 pixels away from it (the mesh's own
 * silhouette lies within a pixel of it). */
static int *inside_mask(const unsigned char *white)
{
    int *mask = calloc(WIDTH * HEIGHT, sizeof *mask), x, y, dx, dy;
    ck_assert_ptr_nonnull(mask);
    for (y = 3; y < HEIGHT - 3; y++)
        for (x = 3; x < WIDTH - 3; x++) {
            int all = 1;
            for (dy = -3; dy <= 3; dy++)
                for (dx = -3; dx <= 3; dx++)
                    all &= white[3 * ((y + dy) * WIDTH + x + dx)] == 255;
            mask[y * WIDTH + x] = all;
        }
    return mask;
}

static double masked_psnr(const unsigned char *a, const unsigned char *b, const int *mask, int *count)
{
    double sum = 0.0;
    int i, c;
    *count = 0;
    for (i = 0; i < WIDTH * HEIGHT; i++) {
        if (!mask[i])
            continue;
        (*count)++;
        for (c = 0; c < 3; c++) {
            double d = (double)a[3 * i + c] - b[3 * i + c];
            sum += d * d;
        }
    }
    return sum == 0.0 ? INFINITY : 10.0 * log10(255.0 * 255.0 / (sum / (3.0 * *count)));
}

START_TEST(test_smooth_uv_sphere_is_close_to_the_sphere)
{
    static const char shaded[] = "color 0.9 0.7 0.4 diffuse 0.8 phong 0.6 phongsize 20";
    char *dir = make_temp_dir(), path[1024];
    unsigned char *white, *sphere, *flat, *smooth_file, *smooth_computed;
    int *mask, count;
    double psnr_flat, psnr_file, psnr_computed;
    snprintf(path, sizeof path, "%s/with-vn.obj", dir);
    write_uv_sphere(path, 1);
    snprintf(path, sizeof path, "%s/without-vn.obj", dir);
    write_uv_sphere(path, 0);
    white = render_object(dir, "Sphere: centre 0 0 0 radius 1", "color 1 1 1 ambient 1 diffuse 0 phong 0");
    sphere = render_object(dir, "Sphere: centre 0 0 0 radius 1", shaded);
    flat = render_object(dir, "Trianglelist: obj with-vn.obj", shaded);
    smooth_file = render_object(dir, "Trianglelist: obj with-vn.obj smooth", shaded);
    smooth_computed = render_object(dir, "Trianglelist: obj without-vn.obj smooth", shaded);
    mask = inside_mask(white);
    psnr_flat = masked_psnr(sphere, flat, mask, &count);
    ck_assert_int_gt(count, 2000);
    psnr_file = masked_psnr(sphere, smooth_file, mask, &count);
    psnr_computed = masked_psnr(sphere, smooth_computed, mask, &count);
    /* POV-Ray's smooth_triangle gains about 15 dB on such a sphere; half
     * of that is the least we accept. */
    ck_assert_msg(psnr_file >= psnr_flat + 7.5, "vn: %.2f dB, flat %.2f dB", psnr_file, psnr_flat);
    ck_assert_msg(psnr_computed >= psnr_flat + 7.5, "computed: %.2f dB, flat %.2f dB", psnr_computed, psnr_flat);
    fprintf(stderr, "smooth UV sphere %dx%d inside the silhouette (%d pixels): flat %.2f dB, vn %.2f dB, "
                    "computed %.2f dB\n", SLICES, STACKS, count, psnr_flat, psnr_file, psnr_computed);
    free(white);
    free(sphere);
    free(flat);
    free(smooth_file);
    free(smooth_computed);
    free(mask);
    remove_tree(dir);
    free(dir);
}
END_TEST

Suite *suite_mesh_smooth(void)
{
    Suite *s = suite_create("mesh_smooth");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_vertex_normals_are_angle_weighted);
    tcase_add_test(tc, test_smooth_memory_budget);
    tcase_add_test(tc, test_file_normals_are_interpolated);
    tcase_add_test(tc, test_corner_normals_face_the_triangles_side);
    tcase_add_test(tc, test_without_smooth_the_facets_are_flat);
    tcase_add_test(tc, test_flat_lists_merge_what_normals_kept_apart);
    tcase_add_test(tc, test_smooth_uv_sphere_is_close_to_the_sphere);
    suite_add_tcase(s, tc);
    return s;
}
