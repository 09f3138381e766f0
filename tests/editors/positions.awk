# positions.awk SCENE EXPECT: turns "LINE WORD KIND" lines (the WORD-th
# word of line LINE, split at white space) into "LINE COLUMN KIND WORD".
NR == FNR { text[FNR] = $0; next }
/^#/ { next }
{
    line = text[$1]; n = 0; col = 0
    for (i = 1; i <= length(line); i++) {
        c = substr(line, i, 1)
        prev = i == 1 ? " " : substr(line, i - 1, 1)
        if (c != " " && c != "\t" && (prev == " " || prev == "\t") && ++n == $2) {
            col = i
            break
        }
    }
    if (col == 0) {
        print "positions.awk: line " $1 " has no word " $2 > "/dev/stderr"
        exit 1
    }
    word = substr(line, col)
    sub(/[ \t].*/, "", word)
    print $1, col, $3, word
}
