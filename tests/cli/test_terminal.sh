# Terminal manners (docs/output.md): in a pseudo-terminal of 30 columns the
# progress line is cut to fit and never wraps (at most 29 characters a
# redraw), shows the pixel within a row, and ends with a newline when the
# render is interrupted, before the "kept" message; narrower and wider
# terminals and COLUMNS (when stderr is no terminal) are heeded too.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"

# segments LOG: each redraw or line of LOG on a line of its own.
segments() { tr '\r' '\n' <"$1" | grep '^row '; }

# longest_row LOG: the length of the longest progress redraw.
longest_row() { segments "$1" | awk '{ if (length($0) > n) n = length($0) } END { print n + 0 }'; }

# --progress with stderr a file: COLUMNS decides, 80 without it
expect_status 0 env COLUMNS=24 RAYLAB_PROGRESS_INTERVAL=0 "$RAYLAB" -i"$scene" -ofile.tga -w20 -h6 --progress
[ "$(longest_row "$work/err")" -le 23 ] || fail "COLUMNS=24: a line of $(longest_row "$work/err") characters"
segments "$work/err" | grep -q 'px 7/20' || fail "no pixel count within a row: $(segments "$work/err" | head -3)"
expect_status 0 env -u COLUMNS "$RAYLAB" -i"$scene" -ofile.tga -w20 -h6 --progress
segments "$work/err" | grep -q '^row 6/6  100.0%  elapsed [0-9:]*  left 0:00 *$' ||
  fail "80 columns: the last line is '$(segments "$work/err" | tail -1)'"

if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  echo "SKIP (ISO C platform layer: no terminal width): the pseudo-terminal"
  finish
fi
if ! command -v script >/dev/null 2>&1; then
  echo "SKIP (no script(1), util-linux): the pseudo-terminal"
  finish
fi

# in_terminal COLUMNS LOG COMMAND...: COMMAND in a pseudo-terminal of
# COLUMNS columns (no \n to \r\n translation), what it writes in LOG.
in_terminal() {
  columns=$1 log=$2
  shift 2
  printf '%s' "stty cols $columns rows 20 -onlcr; exec" >cmd
  for a in "$@"; do printf " '%s'" "$a" >>cmd; done
  script -qec "sh $work/cmd" "$log" </dev/null >/dev/null 2>&1
}

# 30 columns, a redraw at every pixel, interrupted after 3 rows
in_terminal 30 t30.log env RAYLAB_PROGRESS_INTERVAL=0 "$RAYLAB" -i"$scene" -ot.tga -w20 -h6 -ar1 --interrupt-after=3
status=$?
[ "$status" = 130 ] || fail "in a terminal: exit status $status, expected 130"
[ "$(segments t30.log | wc -l)" -gt 60 ] || fail "30 columns: only $(segments t30.log | wc -l) redraws"
[ "$(longest_row t30.log)" -le 29 ] || fail "30 columns: a line of $(longest_row t30.log) characters: $(segments t30.log | awk 'length($0) > 29' | head -1)"
segments t30.log | grep -q '^row 2/6  px 13/20' || fail "30 columns: no pixel count within a row"
grep -q '^raylab: SIGINT: stopping after this row' t30.log || fail "30 columns: the notice does not start a line"
# the line ends before the message: the last redraw, a newline, the message
tr '\r' '\n' <t30.log | grep -B1 '^raylab: interrupted: kept 3 of 6 rows' | head -1 >last
grep -q '^row 3/6  50.0%  left [0-9:]*$' last || fail "30 columns: before the 'kept' message: '$(cat last)'"
grep -q '^Statistics: 20 x 6 pixels, 3 of 6 rows rendered (interrupted)' t30.log ||
  fail "30 columns: no statistics on their own line"

# 8 columns: only the row count, cut to 7 characters; 200: everything
in_terminal 8 t8.log env RAYLAB_PROGRESS_INTERVAL=0 "$RAYLAB" -i"$scene" -ot.tga -w20 -h6
[ "$(longest_row t8.log)" -le 7 ] || fail "8 columns: a line of $(longest_row t8.log) characters"
in_terminal 200 t200.log env "$RAYLAB" -i"$scene" -ot.tga -w20 -h6
segments t200.log | grep -q '^row 6/6  100.0%  elapsed [0-9:]*  left 0:00 *$' ||
  fail "200 columns: the last line is '$(segments t200.log | tail -1)'"
finish
