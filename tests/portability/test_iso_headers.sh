# portability.iso_headers: the real tree passes check_iso_headers.sh, and a
# tree with a POSIX header, an extension macro or a library header outside
# its file fails it, naming each line.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
checker="$RAYLAB_SOURCE_DIR/tests/portability/check_iso_headers.sh"

expect_status 0 sh "$checker" "$RAYLAB_SOURCE_DIR"
expect_stdout "ISO C99 outside the platform layer"

mkdir -p "$work/tree/src/app" "$work/tree/src/platform" "$work/tree/src/image" "$work/tree/include"
printf '#include <stdio.h>\n#include "app/app.h"\n  #  include <unistd.h>\n' >"$work/tree/src/app/bad.c"
printf '#define _GNU_SOURCE 1\n#include <math.h>\n' >"$work/tree/src/app/ext.c"
printf '#include <png.h>\n' >"$work/tree/include/lib.h"
printf '#include <png.h>\n' >"$work/tree/src/image/png.c"
printf '#define _POSIX_C_SOURCE 200809L\n#include <unistd.h>\n' >"$work/tree/src/platform/posix.c"
expect_status 1 sh "$checker" "$work/tree"
expect_stdout "src/app/bad.c:3: <unistd.h> is not an ISO C99 header"
expect_stdout "src/app/ext.c:1: asks for system extensions"
expect_stdout "include/lib.h:1: <png.h> is not an ISO C99 header"
expect_stdout "3 offence(s)"
grep -q 'platform/posix.c\|image/png.c' "$work/out" && fail "the platform layer or png.c was flagged: $(cat "$work/out")"
finish
