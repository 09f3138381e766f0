#!/bin/sh
# Runs a command under a comma-decimal locale (de_DE.UTF-8), generating the
# locale into the build tree with localedef when the system has none.
# Exit 77 (skipped) when no locale can be had.
set -u
dir="${RAYLAB_BUILD_DIR:-.}/tests/locale"
# Compiled locales are in the byte order of the machine that reads them: a
# big-endian build run under an emulator needs its own (--big-endian).
endian_flag=
if [ "${RAYLAB_TARGET_BYTE_ORDER:-}" = BIG_ENDIAN ]; then
  endian_flag=--big-endian
fi
if [ -z "$endian_flag" ] && locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\{0,1\}8$'; then
  LC_ALL=de_DE.UTF-8 exec "$@"
fi
if ! command -v localedef >/dev/null 2>&1 || [ ! -f /usr/share/i18n/locales/de_DE ]; then
  echo "skipped: no de_DE locale and no locale sources to make one (apt-get install locales)"
  exit 77
fi
mkdir -p "$dir"
if [ ! -d "$dir/de_DE.UTF-8" ]; then
  localedef $endian_flag -i de_DE -f UTF-8 "$dir/de_DE.UTF-8" >/dev/null 2>&1
  if [ ! -d "$dir/de_DE.UTF-8" ]; then
    echo "skipped: localedef could not make de_DE.UTF-8"
    exit 77
  fi
fi
LOCPATH="$dir" LC_ALL=de_DE.UTF-8 exec "$@"
