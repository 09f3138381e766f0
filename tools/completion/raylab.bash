# Bash completion for raylab and the rl- image tools (docs/raylab.1).
# Installed as share/bash-completion/completions/{raylab,rl-join,rl-imgdiff,
# rl-convert} (bash-completion loads it on first use); or source it from
# ~/.bashrc.
#
# raylab's flags take their value attached (-w320, -iscene.rl, 3.2), so a
# word is completed as the flag followed by its value: -i completes .rl
# files, -o image files, -f the formats, --gamma= the curves. The flags
# themselves are read from `raylab --help`, so a new flag needs nothing here.

# _raylab_files PREFIX CURRENT EXT...: the files (and folders) starting with
# CURRENT whose extension is one of EXT (any case), each after PREFIX.
_raylab_files() {
    local prefix=$1 cur=$2 f ext want IFS=$'\n'
    shift 2
    for f in $(compgen -f -- "$cur"); do
        if [[ -d $f ]]; then
            COMPREPLY+=("$prefix$f/")
            continue
        fi
        ext=${f##*.}
        ext=${ext,,}
        for want in "$@"; do
            if [[ $ext == "$want" ]]; then
                COMPREPLY+=("$prefix$f")
                break
            fi
        done
    done
}

# The flags `raylab --help` lists, one a line, those taking an attached value
# marked with a trailing '<' (-i<) or '=' (--rows=).
_raylab_flags() {
    "$1" --help 2>/dev/null | grep -oE -- '(^  |; |  )--?[a-z][a-z-]*(=|<)?' | sed -E 's/^[ ;]+//' | sort -u
}

_raylab() {
    local cur=${COMP_WORDS[COMP_CWORD]} flag
    COMPREPLY=()
    case $cur in
    -i*)
        compopt -o nospace 2>/dev/null
        _raylab_files -i "${cur#-i}" rl
        ;;
    -o*)
        compopt -o nospace 2>/dev/null
        _raylab_files -o "${cur#-o}" iff ilbm lbm tga ppm pnm png
        ;;
    -f*)
        COMPREPLY=($(compgen -P -f -W "iff tga ppm png none" -- "${cur#-f}"))
        ;;
    --gamma=*)
        COMPREPLY=($(compgen -P --gamma= -W "srgb linear" -- "${cur#--gamma=}"))
        ;;
    --stats=*)
        compopt -o nospace 2>/dev/null
        _raylab_files --stats= "${cur#--stats=}" json
        ;;
    -*)
        for flag in $(_raylab_flags "${COMP_WORDS[0]}"); do
            [[ ${flag%[<=]} == "$cur"* ]] && COMPREPLY+=("${flag%<}")
        done
        # a flag whose value is attached goes on without a space
        if [[ ${#COMPREPLY[@]} == 1 ]] && _raylab_flags "${COMP_WORDS[0]}" | grep -qxF -e "${COMPREPLY[0]}<" \
            -e "${COMPREPLY[0]%=}="; then
            compopt -o nospace 2>/dev/null
        fi
        ;;
    *)
        COMPREPLY=(-i)
        compopt -o nospace 2>/dev/null
        ;;
    esac
}

# rl-join OUT STRIP..., rl-convert IN OUT [FORMAT], rl-imgdiff A B [flags]:
# image files, rl-convert's formats and rl-imgdiff's flags.
_raylab_image_tool() {
    local cur=${COMP_WORDS[COMP_CWORD]} tool=${COMP_WORDS[0]##*/}
    COMPREPLY=()
    if [[ $tool == rl-imgdiff && $cur == -* ]]; then
        COMPREPLY=($(compgen -W "--max-level --max-fraction --diff" -- "$cur"))
        return
    fi
    if [[ $tool == rl-convert && $COMP_CWORD == 3 ]]; then
        COMPREPLY=($(compgen -W "iff tga ppm png" -- "$cur"))
        return
    fi
    compopt -o filenames 2>/dev/null
    _raylab_files "" "$cur" iff ilbm lbm tga ppm pnm pgm pbm png
}

complete -F _raylab raylab
complete -F _raylab_image_tool rl-join rl-convert rl-imgdiff
