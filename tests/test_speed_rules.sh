# Tests never depend on the machine's speed (docs/testing.md, "Speed"): no
# check suite sets a timeout of its own (tests/main.c sets one guard for
# all), and no CMake file gives a test a TIMEOUT but RAYLAB_TEST_TIMEOUT.
# The same checks run on a seeded tree first, to prove that they can fail.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
# offences DIR: the lines that break the rules, one a line.
offences() {
  grep -rn --include='*.c' --include='*.h' 'tcase_set_timeout *(' "$1" | grep -v '^[^:]*:[0-9]*: *\*\|/\*'
  grep -rn --include='CMakeLists.txt' --include='*.cmake' 'TIMEOUT' "$1" | grep -v 'RAYLAB_TEST_TIMEOUT\|^[^:]*:[0-9]*: *#'
}
mkdir -p "$work/seeded/geom"
printf '    TCase *tc = tcase_create("x");\n    tcase_set_timeout(tc, 60);\n' >"$work/seeded/geom/test_x.c"
printf 'set_tests_properties(x PROPERTIES TIMEOUT 120)\n' >"$work/seeded/geom/CMakeLists.txt"
printf '/* tcase_set_timeout(tc, 60) in a comment is fine */\n# TIMEOUT 5 in a comment too\n' >"$work/seeded/ok.c"
[ "$(offences "$work/seeded" | wc -l)" = 2 ] || fail "the check does not find the 2 seeded offences: $(offences "$work/seeded")"
found=$(offences "$RAYLAB_SOURCE_DIR/tests")
[ -z "$found" ] || fail "a test relies on a timeout of its own: $found"
finish
