# tools/completion/raylab.bash: raylab's flags as --help lists them (the
# value-taking ones without a space after), values attached to their flag
# (-i scene files, -o image files, -f formats, --gamma= curves), and the
# rl- tools' files, formats and flags.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
command -v bash >/dev/null 2>&1 || { echo "SKIP: bash is not installed"; exit 77; }
[ -z "${RAYLAB_EMULATOR:-}" ] || { echo "SKIP: raylab runs under an emulator here"; exit 77; }
cd "$work"
mkdir -p scenes/sub
touch scenes/a.rl scenes/B.RL scenes/notes.txt scenes/pic.tga scenes/pic.PNG scenes/strip.ppm

# complete.sh reads "FUNCTION WORD..." lines and prints, for each, the
# candidates for the last word, sorted, and [yes] when no space would follow
# (compopt works only inside a real completion: its nospace is recorded).
cat >complete.sh <<'SH'
. "$RAYLAB_SOURCE_DIR/tools/completion/raylab.bash"
compopt() { [ "$1 $2" = "-o nospace" ] && nospace=yes; return 0; }
complete_words() {
  f=$1
  shift
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  nospace=no
  "$f"
  printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' '
  echo "[$nospace]"
}
cd scenes
while read -r f words; do
  complete_words $f $words
done
SH

printf '%s\n' "_raylab $RAYLAB --ga" "_raylab $RAYLAB --gamma=s" "_raylab $RAYLAB --gamma=" "_raylab $RAYLAB -ft" \
  "_raylab $RAYLAB -fp" "_raylab $RAYLAB -i" "_raylab $RAYLAB -ia" "_raylab $RAYLAB -o" "_raylab $RAYLAB -a" \
  "_raylab $RAYLAB --st" "_raylab $RAYLAB --he" "_raylab $RAYLAB -w" \
  "_raylab_image_tool rl-convert strip.ppm out.tga t" "_raylab_image_tool rl-imgdiff a.tga b.tga --m" \
  "_raylab_image_tool rl-join out.tga p" >cases.txt
printf '%s\n' "--gamma= [yes]" "--gamma=srgb [no]" "--gamma=linear --gamma=srgb [no]" "-ftga [no]" \
  "-fpng -fppm [no]" "-iB.RL -ia.rl -isub/ [yes]" "-ia.rl [yes]" "-opic.PNG -opic.tga -ostrip.ppm -osub/ [yes]" \
  "-aj -ar -at [no]" "--stats --stats= [no]" "--help [no]" "-w [yes]" "tga [no]" \
  "--max-fraction --max-level [no]" "pic.PNG pic.tga [no]" >want.txt
RAYLAB_SOURCE_DIR=$RAYLAB_SOURCE_DIR bash complete.sh <cases.txt >got.txt 2>err.txt || fail "bash: $(head -3 err.txt)"
paste -d '|' cases.txt want.txt got.txt | while IFS='|' read -r words want got; do
  [ "$want" = "$got" ] || echo "'${words#* }': got '$got', expected '$want'"
done >wrong.txt
[ -s wrong.txt ] && fail "$(wc -l <wrong.txt) completions differ: $(cat wrong.txt)"

# every flag --help lists is offered (the completion reads --help itself)
"$RAYLAB" --help | grep -oE -- '^  --?[a-z][a-z-]*' | sed 's/^  //' | sort -u >help-flags.txt
[ "$(wc -l <help-flags.txt)" -ge 20 ] || fail "only $(wc -l <help-flags.txt) flags in --help"
echo "_raylab $RAYLAB -" | RAYLAB_SOURCE_DIR=$RAYLAB_SOURCE_DIR bash complete.sh | tr ' ' '\n' | sed 's/=$//' |
  sort -u >offered.txt
missing=$(comm -23 help-flags.txt offered.txt | tr '\n' ' ')
[ -z "$missing" ] || fail "flags of --help not completed: $missing"
finish
