/* The single check runner: `raylab_tests` runs every suite, `raylab_tests
 * NAME` runs one (CTest runs them one by one, in parallel). */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Tests never depend on the machine's speed (docs/testing.md, "Speed").
 * check kills a test that runs longer than its timeout, 4 s unless told;
 * on a loaded machine or under an emulator honest tests took longer. So
 * every test case gets one deliberate timeout, a guard against a hang far
 * above any test's time: RAYLAB_TEST_CASE_SECONDS times the build's time
 * scale (1 natively, more under an emulator). CK_DEFAULT_TIMEOUT in the
 * environment still wins, and check multiplies by CK_TIMEOUT_MULTIPLIER.
 * No suite sets a timeout of its own. */
#ifndef RAYLAB_TEST_TIME_SCALE
#define RAYLAB_TEST_TIME_SCALE 1
#endif
#define RAYLAB_TEST_CASE_SECONDS 300

static void set_case_timeout(void)
{
    char seconds[32];
    const char *set = getenv("CK_DEFAULT_TIMEOUT");
    if (set && *set)
        return;
    snprintf(seconds, sizeof seconds, "%d", RAYLAB_TEST_CASE_SECONDS * RAYLAB_TEST_TIME_SCALE);
    setenv("CK_DEFAULT_TIMEOUT", seconds, 1); /* read by tcase_create */
}

#define RAYLAB_SUITE(name, automatic) Suite *suite_##name(void);
#include "suites.inc"
#undef RAYLAB_SUITE

typedef struct suite_entry {
    const char *name;
    Suite *(*make)(void);
    int automatic; /* run when no suite is named (the others need a wrapper) */
} suite_entry;

static const suite_entry all_suites[] = {
#define RAYLAB_SUITE(name, automatic) {#name, suite_##name, automatic},
#include "suites.inc"
#undef RAYLAB_SUITE
    {NULL, NULL, 0}};

int main(int argc, char **argv)
{
    SRunner *runner = NULL;
    int i, failed, matched = 0;
    set_case_timeout();
    for (i = 0; all_suites[i].name; i++) {
        if (argc > 1 ? strcmp(argv[1], all_suites[i].name) != 0 : !all_suites[i].automatic)
            continue;
        matched++;
        if (!runner)
            runner = srunner_create(all_suites[i].make());
        else
            srunner_add_suite(runner, all_suites[i].make());
    }
    if (!runner) {
        fprintf(stderr, "raylab_tests: no suite named '%s'\n", argc > 1 ? argv[1] : "");
        return argc > 1 ? 2 : 0;
    }
    srunner_run_all(runner, CK_NORMAL);
    failed = srunner_ntests_failed(runner);
    srunner_free(runner);
    (void)matched;
    return failed == 0 ? 0 : 1;
}
