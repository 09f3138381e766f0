# The Vim syntax file (tools/editors/vim): a scene opened in vim -es is
# detected as raylab and each sample word is in its highlight group; so is
# every word of the language, in any case.
. "$RAYLAB_SOURCE_DIR/tests/editors/editors_lib.sh"
command -v vim >/dev/null 2>&1 || skip "vim is not installed (Debian: apt-get install vim-nox)"

# vim_groups FILE POSITIONS OUT: "LINE COLUMN GROUP LINKED" for each position,
# and the detected file type first.
vim_groups() {
  cat >groups.vim <<'VIM'
let out = [&filetype]
for spec in readfile($POSITIONS)
  let [l, c] = split(spec)[0:1]
  let id = synID(str2nr(l), str2nr(c), 1)
  call add(out, l . ' ' . c . ' ' . synIDattr(id, 'name') . ' ' . synIDattr(synIDtrans(id), 'name'))
endfor
call writefile(out, $OUT)
VIM
  POSITIONS=$2 OUT=$3 vim -es -N -u NONE -i NONE --cmd "set rtp^=$editors/vim" -c 'filetype on' -c 'syntax on' \
    -c "edit $1" -c 'source groups.vim' -c 'qa!' </dev/null >/dev/null 2>&1
  [ -s "$3" ] || fail "vim wrote no groups for $1"
}

# check POSITIONS GROUPS: each kind's group (and what it links to).
check() {
  [ "$(head -1 "$2")" = raylab ] || fail "$1: the file type is '$(head -1 "$2")', not raylab"
  tail -n +2 "$2" | paste -d ' ' "$1" - | while read -r line col kind word _ _ group linked; do
    case $kind in
    section) want="raylabSection Type" ;;
    end) want="raylabEnd Type" ;;
    keyword) want="raylabKeyword Statement" ;;
    value) want="raylabValue Constant" ;;
    number) want="raylabNumber Constant" ;;
    comment) want="raylabComment Comment" ;;
    *) want="" ;;
    esac
    got=${group:+$group $linked}
    [ "$got" = "$want" ] || echo "$line:$col '$word' ($kind) is in '$got', not '$want'"
  done >wrong.txt
  [ -s wrong.txt ] && fail "$(wc -l <wrong.txt) words in the wrong group, e.g.: $(head -5 wrong.txt)"
}

vim_groups sample.rl "$work/positions.txt" "$work/sample.groups"
check positions.txt sample.groups
cp words.rl all-words.rl
vim_groups all-words.rl "$work/words.txt" "$work/words.groups"
check words.txt words.groups
echo "$(wc -l <words.txt) words and $(wc -l <positions.txt) sample positions checked"
finish
