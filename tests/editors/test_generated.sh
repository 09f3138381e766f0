# The editor files in tools/editors/ are what tools/editors/generate.py makes
# of the parser's keyword tables (rl-keywords), and every word the parser's
# sources test for is in those tables' list. A changed file or a word
# missing from the list must make the check fail.
. "$RAYLAB_SOURCE_DIR/tests/editors/editors_lib.sh"
command -v python3 >/dev/null 2>&1 || skip "python3 is not installed"
generate="$editors/generate.py"
python3 "$generate" --keywords "$RAYLAB_KEYWORDS" --check "$editors" --source "$RAYLAB_SOURCE_DIR/src/parse" >out.txt ||
  fail "the editor files are not current: $(head -20 out.txt)"

# it can fail: a word taken out of a file, and a table the list forgets
cp -r "$editors" copy
mkdir parse
sed 's/ picwidth / /' "$editors/vim/syntax/raylab.vim" >copy/vim/syntax/raylab.vim
python3 "$generate" --keywords "$RAYLAB_KEYWORDS" --check copy >out.txt && fail "a missing keyword went unnoticed"
grep -q "copy/vim/syntax/raylab.vim is not what the parser's tables make" out.txt || fail "message: $(head -3 out.txt)"
grep -q "^+.*picwidth" out.txt || fail "the difference does not show picwidth: $(head -8 out.txt)"
cp "$RAYLAB_SOURCE_DIR"/src/parse/*.c parse/
printf 'static const char *const sparkle_words[] = {"glitter", NULL};\n' >>parse/parser.c
python3 "$generate" --keywords "$RAYLAB_KEYWORDS" --check "$editors" --source parse >out.txt &&
  fail "a table missing from the list went unnoticed"
grep -q "'glitter' is tested for in parse but is not in rl-keywords' list" out.txt || fail "message: $(head -3 out.txt)"
finish
