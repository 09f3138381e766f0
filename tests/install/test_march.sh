# RAYLAB_MARCH (docs/portability.md, "Floating point", the instruction set):
# a value the compiler refuses stops the configuration with a message that
# names it, before anything is built; none configures for the compiler's
# default instruction set.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
: "${CMAKE_COMMAND:?CMAKE_COMMAND must name cmake}"
expect_status 1 "$CMAKE_COMMAND" -S "$RAYLAB_SOURCE_DIR" -B "$work/refused" -DBUILD_TESTING=OFF \
  -DRAYLAB_MARCH=no-such-cpu
grep -qF -- "RAYLAB_MARCH: the compiler does not accept -march=no-such-cpu" "$work/err" ||
  { fail "no message naming the refused -march"; sed 's/^/  stderr: /' "$work/err" | tail -5; }
[ ! -f "$work/refused/Makefile" ] || fail "a refused RAYLAB_MARCH still wrote a Makefile"
expect_status 0 "$CMAKE_COMMAND" -S "$RAYLAB_SOURCE_DIR" -B "$work/none" -DBUILD_TESTING=OFF -DRAYLAB_MARCH=none
expect_stdout "RayLab instruction set: the compiler's default"
finish
