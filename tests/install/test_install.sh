# cmake --install into a temporary prefix (README.md): raylab, rl-join,
# rl-imgdiff and rl-convert in bin/, the manual page, the documentation under
# share/doc/raylab, the scenes, the editor files and bash completion. The
# installed raylab renders an installed scene (its image maps found beside
# it) with the same bytes as the build's raylab renders the source scene;
# installed strips joined by the installed rl-join make the whole picture;
# --help and the man page name the tools as installed; Vim finds the
# installed syntax; the installed completion completes raylab's flags.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
: "${CMAKE_COMMAND:?CMAKE_COMMAND must name cmake}"
: "${RAYLAB_BUILD_DIR:?}"
emulator=${RAYLAB_EMULATOR:-}
prefix="$work/prefix"
"$CMAKE_COMMAND" --install "$RAYLAB_BUILD_DIR" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  { fail "cmake --install: $(tail -5 "$work/install.log")"; finish; }

for f in bin/raylab bin/rl-join bin/rl-imgdiff bin/rl-convert; do
  [ -x "$prefix/$f" ] || fail "$f is not installed"
done
for f in share/man/man1/raylab.1 share/raylab/scenes/demo1.rl share/raylab/scenes/doc/textures/myface.iff \
  share/vim/vimfiles/syntax/raylab.vim share/vim/vimfiles/ftdetect/raylab.vim \
  share/raylab/editors/raylab.tmLanguage.json share/raylab/editors/raylab.tmLanguage \
  share/raylab/editors/vim/syntax/raylab.vim share/raylab/editors/vscode/package.json \
  share/raylab/editors/vscode/raylab.tmLanguage.json share/doc/raylab/README.md \
  share/bash-completion/completions/raylab share/bash-completion/completions/rl-join; do
  [ -f "$prefix/$f" ] || fail "$f is not installed"
done
# every document, and every scene
for f in "$RAYLAB_SOURCE_DIR"/docs/*; do
  [ ! -f "$f" ] || cmp -s "$f" "$prefix/share/doc/raylab/${f##*/}" || fail "docs/${f##*/} is not installed"
done
(cd "$RAYLAB_SOURCE_DIR/scenes" && find . -name '*.rl') | while read -r f; do
  cmp -s "$RAYLAB_SOURCE_DIR/scenes/$f" "$prefix/share/raylab/scenes/$f" || echo "$f"
done >missing.txt
[ -s missing.txt ] && fail "scenes not installed: $(head -3 missing.txt)"

# The installed binary renders an installed scene, from another folder: its
# image maps (textures/...) are found beside the scene.
cd "$work"
scene="$prefix/share/raylab/scenes/doc/4.4.11-image.rl"
expect_status 0 $emulator "$prefix/bin/raylab" -i"$scene" -oinstalled.ppm -w64 -h48 --quiet
expect_status 0 "$RAYLAB" -i"$RAYLAB_SOURCE_DIR/scenes/doc/4.4.11-image.rl" -obuilt.ppm -w64 -h48 --quiet
cmp -s installed.ppm built.ppm || fail "the installed raylab renders the installed scene differently"
[ "$(head -c 2 installed.ppm)" = P6 ] || fail "the installed raylab wrote no picture"
# strips from the installed raylab, joined by the installed rl-join
for rows in 0:20 20:48; do
  expect_status 0 $emulator "$prefix/bin/raylab" -i"$prefix/share/raylab/scenes/demo1.rl" -os$rows.tga -w64 -h48 \
    --quiet --rows=$rows
done
expect_status 0 $emulator "$prefix/bin/raylab" -i"$prefix/share/raylab/scenes/demo1.rl" -owhole.tga -w64 -h48 --quiet
expect_status 0 $emulator "$prefix/bin/rl-join" joined.tga s0:20.tga s20:48.tga
cmp -s joined.tga whole.tga || fail "the installed rl-join's strips differ from the whole picture"
expect_status 0 $emulator "$prefix/bin/rl-imgdiff" joined.tga whole.tga
expect_stdout "64x48: largest difference 0"
expect_status 0 $emulator "$prefix/bin/rl-convert" whole.tga whole.ppm

# The tools are named as installed.
expect_status 0 $emulator "$prefix/bin/raylab" --help
expect_stdout "rl-join joins strips"
grep -q "tools/rl-" out && fail "--help names tools/rl-...: $(grep tools/rl- out)"
grep -q 'rl\\-join' "$prefix/share/man/man1/raylab.1" || fail "the man page does not name rl-join"
grep -q 'tools/rl' "$prefix/share/man/man1/raylab.1" && fail "the man page names tools/rl-..."
grep -q 'share/doc/raylab' "$prefix/share/man/man1/raylab.1" || fail "the man page does not say where the docs are"
if command -v mandoc >/dev/null 2>&1; then
  mandoc -T lint -W error "$prefix/share/man/man1/raylab.1" >lint.txt 2>&1 || fail "mandoc: $(head -3 lint.txt)"
fi

# Vim with the installed vimfiles detects and highlights a scene.
if command -v vim >/dev/null 2>&1; then
  vim -es -N -u NONE -i NONE --cmd "set rtp^=$prefix/share/vim/vimfiles" -c 'filetype on' -c 'syntax on' \
    -c "edit $prefix/share/raylab/scenes/demo1.rl" \
    -c "call writefile([&filetype, synIDattr(synID(search('Sphere:'), 1, 1), 'name')], 'vim.txt')" \
    -c 'qa!' </dev/null >/dev/null 2>&1
  [ "$(cat vim.txt 2>/dev/null | tr '\n' ' ')" = "raylab raylabSection " ] ||
    fail "vim and the installed files: $(cat vim.txt 2>/dev/null)"
else
  echo "note: vim is not installed; the installed syntax files were not tried"
fi

# The installed completion, with the installed raylab first in PATH.
if command -v bash >/dev/null 2>&1 && [ -z "$emulator" ]; then
  PATH="$prefix/bin:$PATH" bash -c '
    . "$1/share/bash-completion/completions/raylab"
    COMP_WORDS=(raylab --gam); COMP_CWORD=1; _raylab; printf "%s " "${COMPREPLY[@]}"
    COMP_WORDS=(raylab -fp); COMP_CWORD=1; _raylab; printf "%s " "${COMPREPLY[@]}"' sh "$prefix" >completion.txt
  [ "$(cat completion.txt)" = "--gamma= -fppm -fpng " ] || fail "the installed completion: $(cat completion.txt)"
fi
finish
