/* Numbers mean the same under a comma-decimal locale: run by
 * with_comma_locale.sh with LC_ALL=de_DE.UTF-8. */
#include <locale.h>
#include <stdlib.h>
#include <string.h>

#include "geom/sphere.h"
#include "parse/lexer.h"
#include "raylab/parser.h"
#include "support.h"

START_TEST(numbers_ignore_the_locale)
{
    static const char text[] = "Sphere: radius 1.5 centre 0.25 -2.5e1 1.00000000000000000000001 :end Light: :end";
    scene *s = NULL;
    rl_error err;
    const sphere_shape *sp;
    ck_assert_ptr_nonnull(setlocale(LC_ALL, ""));
    /* The locale really is comma-decimal: the C library now reads "1.5" as 1. */
    ck_assert_str_eq(localeconv()->decimal_point, ",");
    ck_assert(strtod("1.5", NULL) == 1.0);
    ck_assert_int_eq(scene_parse_text("t.rl", text, strlen(text), &s, NULL, &err), 0);
    sp = (const sphere_shape *)s->objects[0];
    ck_assert(sp->radius == 1.5);
    ck_assert(sp->centre.x == 0.25 && sp->centre.y == -25.0);
    /* more than 19 digits: the slow path, under the C locale */
    ck_assert(sp->centre.z == 1.0);
    scene_free(s);
    setlocale(LC_ALL, "C");
}
END_TEST

Suite *suite_locale(void)
{
    Suite *s = suite_create("locale");
    TCase *tc = tcase_create("locale");
    tcase_add_test(tc, numbers_ignore_the_locale);
    suite_add_tcase(s, tc);
    return s;
}
