# Shared by the editor tests (POSIX sh; sourced): tests/cli/lib.sh (a
# scratch directory, fail, finish), skip, and the expectations:
#   positions.txt  LINE COLUMN KIND WORD for tests/editors/sample.rl
#   words.rl       every word of rl-keywords, alone on a line, in lower,
#                  upper and mixed case
#   words.txt      LINE 1 KIND WORD for words.rl, KIND by precedence: a
#                  section or :end before a keyword before a value
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
: "${RAYLAB_KEYWORDS:?RAYLAB_KEYWORDS must name rl-keywords}"
editors="$RAYLAB_SOURCE_DIR/tools/editors"
here="$RAYLAB_SOURCE_DIR/tests/editors"

skip() {
  echo "SKIP: $*"
  exit 77
}

cd "$work" || exit 1
cp "$here/sample.rl" sample.rl
awk -f "$here/positions.awk" sample.rl "$here/sample.expect" >positions.txt || exit 1
$RAYLAB_KEYWORDS >keywords.txt || { echo "FAIL: rl-keywords"; exit 1; }
awk '{ rank = $1 == "value" ? 3 : $1 == "keyword" ? 2 : 1
       if (!($2 in best) || rank < best[$2]) { best[$2] = rank; kind[$2] = $1 } }
     END { for (w in kind) print w, kind[w] }' keywords.txt | sort >ranked.txt
[ "$(wc -l <ranked.txt)" -ge 100 ] || { echo "FAIL: only $(wc -l <ranked.txt) words from rl-keywords"; exit 1; }
: >words.rl
: >words.txt
n=0
while read -r word kind; do
  upper=$(printf '%s' "$word" | tr 'a-z' 'A-Z')
  mixed=$(printf '%s' "$upper" | cut -c1)$(printf '%s' "$word" | cut -c2-)
  for w in "$word" "$upper" "$mixed"; do
    n=$((n + 1))
    printf '%s\n' "$w" >>words.rl
    printf '%s 1 %s %s\n' "$n" "$kind" "$w" >>words.txt
  done
done <ranked.txt
