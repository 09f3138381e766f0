# Shared by the shell tests: a scratch directory, assertions that say what
# went wrong, and the paths CTest passes in the environment.
set -u
: "${RAYLAB:?RAYLAB must name the raylab binary}"
: "${RAYLAB_SOURCE_DIR:?}"
: "${RAYLAB_TOOLS_DIR:=$RAYLAB_BUILD_DIR/tools}"
scenes="$RAYLAB_SOURCE_DIR/scenes"
work=$(mktemp -d "${TMPDIR:-/tmp}/raylab-test.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM
failures=0
# The hang guards' multiplier (10 under an emulator): a bounded wait in a
# test is a guard against a hang, never a timing (docs/testing.md, "Speed").
scale=${RAYLAB_TEST_TIME_SCALE:-1}

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect_status WANT COMMAND...: runs the command, output to $work/out and $work/err.
expect_status() {
  want=$1
  shift
  "$@" >"$work/out" 2>"$work/err"
  got=$?
  if [ "$got" != "$want" ]; then
    fail "exit status $got, expected $want: $*"
    sed 's/^/  stderr: /' "$work/err" | head -5
  fi
}

# expect_stderr TEXT: the last command's stderr contains TEXT.
expect_stderr() {
  grep -qF -- "$1" "$work/err" || { fail "stderr lacks '$1'"; sed 's/^/  stderr: /' "$work/err" | head -5; }
}

expect_stdout() {
  grep -qF -- "$1" "$work/out" || { fail "stdout lacks '$1'"; sed 's/^/  stdout: /' "$work/out" | head -5; }
}

# bytes FILE OFFSET COUNT: the bytes as unsigned decimals on one line.
bytes() {
  od -An -tu1 -j "$2" -N "$3" "$1" | tr -s ' \n' '  ' | sed 's/^ //; s/ $//'
}

finish() {
  if [ "$failures" -gt 0 ]; then
    echo "$failures check(s) failed"
    exit 1
  fi
  echo "all checks passed"
  exit 0
}

# ppm_pixels FILE: the pixel bytes of a conventional P6 file (header skipped).
ppm_pixels() {
  header=$(head -c 64 "$1" | tr '\n' ' ' | awk '{print $1" "$2" "$3" "$4}')
  set -- "$1" $header
  skip=$(printf 'P6\n%s %s\n%s\n' "$3" "$4" "$5" | wc -c)
  tail -c +$((skip + 1)) "$1"
}

# to_ppm IN OUT: any image RayLab reads, as a conventional P6 file.
to_ppm() {
  "$RAYLAB_TOOLS_DIR/rl-convert" "$1" "$2" ppm >/dev/null 2>&1
}

# expect_first_rows IMAGE FULL.ppm WIDTH ROWS WHAT: IMAGE (any format RayLab
# reads) is WIDTH x ROWS and holds exactly the first ROWS rows of FULL.ppm.
expect_first_rows() {
  to_ppm "$1" "$work/first.ppm" || { fail "$5: $1 is not a readable image"; return; }
  [ "$(sed -n 2p "$work/first.ppm")" = "$3 $4" ] || fail "$5: $1 is $(sed -n 2p "$work/first.ppm"), expected $3 $4"
  ppm_pixels "$work/first.ppm" >"$work/first.raw"
  ppm_pixels "$2" | head -c $(($3 * 3 * $4)) >"$work/want.raw"
  cmp -s "$work/first.raw" "$work/want.raw" || fail "$5: the $4 rows kept differ from the full render's first rows"
}
