# The TextMate grammar (tools/editors/raylab.tmLanguage.json, scope
# source.raylab): valid, and applied as an editor applies it
# (tools/editors/check_tmlanguage.py) each sample word and every word of
# the language, in any case, gets its scope; so in its property-list form.
. "$RAYLAB_SOURCE_DIR/tests/editors/editors_lib.sh"
command -v python3 >/dev/null 2>&1 || skip "python3 is not installed"
grammar="$editors/raylab.tmLanguage.json"

# scopes POSITIONS OUT: the scope each kind must have.
scopes() {
  while read -r line col kind word; do
    case $kind in
    section) scope=entity.name.section.raylab ;;
    end) scope=keyword.control.end.raylab ;;
    keyword) scope=keyword.other.raylab ;;
    value) scope=constant.language.raylab ;;
    number) scope=constant.numeric.raylab ;;
    comment) scope=comment.line. ;;
    *) scope=- ;;
    esac
    echo "$line $col $scope $word"
  done <"$1" >"$2"
}

scopes positions.txt sample.scopes
python3 "$editors/check_tmlanguage.py" "$grammar" source.raylab sample.rl sample.scopes >out.txt ||
  fail "the sample: $(head -5 out.txt)"
scopes words.txt words.scopes
for g in "$grammar" "$editors/raylab.tmLanguage"; do
  python3 "$editors/check_tmlanguage.py" "$g" source.raylab words.rl words.scopes >out.txt ||
    fail "the words, $g: $(head -5 out.txt)"
done
# each comment style has its own scope
printf '# a\n; b\n* c\n' >comments.rl
printf '1 1 comment.line.number-sign.raylab #\n2 3 comment.line.semicolon.raylab b\n3 1 comment.line.asterisk.raylab *\n' \
  >comments.scopes
python3 "$editors/check_tmlanguage.py" "$grammar" source.raylab comments.rl comments.scopes >out.txt ||
  fail "the comment styles: $(head -5 out.txt)"
# the checker itself fails on a wrong expectation and on a broken grammar
printf '1 1 keyword.other.raylab #\n' >wrong.scopes
python3 "$editors/check_tmlanguage.py" "$grammar" source.raylab comments.rl wrong.scopes >out.txt &&
  fail "the checker accepted a wrong scope"
sed 's/"#keyword"/"#no-such-rule"/' "$grammar" >broken.json
python3 "$editors/check_tmlanguage.py" broken.json source.raylab comments.rl comments.scopes >out.txt &&
  fail "the checker accepted an include of nothing"
grep -q "names no repository entry" out.txt || fail "the checker's message: $(cat out.txt)"
grep -q '"fileTypes": \[' "$grammar" && grep -A1 '"fileTypes": \[' "$grammar" | grep -q '"rl"' ||
  fail "the grammar does not claim .rl files"
echo "$(wc -l <words.txt) words and $(wc -l <positions.txt) sample positions checked"
finish
