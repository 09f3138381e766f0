#!/bin/sh
# check_iso_headers.sh ROOT: every source file under ROOT/src and
# ROOT/include, but the platform layer's, is ISO C99 (docs/portability.md):
# it includes only C99's 24 standard headers and RayLab's own, and asks for
# no system extensions. Prints each offence as file:line and exits 1.
set -u
root=${1:?usage: check_iso_headers.sh ROOT}
cd "$root" || exit 2

# The platform layer: POSIX and the display libraries are allowed here only.
platform_files="src/platform/posix.c src/platform/posix_process.c src/display/x11.c src/display/sdl.c"
# Optional libraries, each in the one file that wraps it.
library_headers="src/image/png.c:png.h"

c99_headers="assert.h complex.h ctype.h errno.h fenv.h float.h inttypes.h iso646.h limits.h locale.h
math.h setjmp.h signal.h stdarg.h stdbool.h stddef.h stdint.h stdio.h stdlib.h string.h tgmath.h
time.h wchar.h wctype.h"

offences=0
for file in $(find src include -name '*.[ch]' | LC_ALL=C sort); do
  case " $platform_files " in *" $file "*) continue ;; esac
  # '#  include <x.h>' lines, as "line:header"
  for hit in $(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*<' "$file" |
               sed 's/^\([0-9]*\):.*<\([^>]*\)>.*/\1:\2/'); do
    line=${hit%%:*}
    header=${hit#*:}
    case " $(echo $c99_headers) " in *" $header "*) continue ;; esac
    case " $library_headers " in *" $file:$header "*) continue ;; esac
    echo "$file:$line: <$header> is not an ISO C99 header (only the platform layer may include it)"
    offences=$((offences + 1))
  done
  for hit in $(grep -n -E '^[[:space:]]*#[[:space:]]*define[[:space:]]+_(POSIX_C_SOURCE|XOPEN_SOURCE|GNU_SOURCE|DEFAULT_SOURCE|BSD_SOURCE)' "$file" |
               cut -d: -f1); do
    echo "$file:$hit: asks for system extensions (only the platform layer may)"
    offences=$((offences + 1))
  done
done
if [ "$offences" -gt 0 ]; then
  echo "$offences offence(s): move the call into src/platform/ (platform.h)"
  exit 1
fi
echo "ISO C99 outside the platform layer: $(find src include -name '*.[ch]' | wc -l) files checked"
exit 0
