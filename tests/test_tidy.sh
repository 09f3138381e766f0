# STYLE.md and the brief's "How we write code": a comment or document names
# the spec section or the document it implements, never a work item (an
# issue or brief number means nothing to a reader of the code), and the
# documents name paths relative to the repository, never a machine's.
# The same checks run on a seeded tree first, to prove that they can fail.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
# offences DIR: the lines that break the rules, one a line.
offences() {
  grep -rnIiE --exclude-dir='build*' --exclude-dir='.git' \
    '\b(issue|brief|work item|work-item|ticket)s? ?#?[0-9]' \
    "$1/src" "$1/include" "$1/tests" "$1/tools" "$1/docs" "$1/scenes" "$1/README.md" 2>/dev/null
  grep -rnIE --exclude-dir='build*' '(/work/|/home/|/root/|/Users/)' "$1/docs" "$1/README.md" 2>/dev/null
}
seeded="$work/seeded"
mkdir -p "$seeded/src" "$seeded/docs" "$seeded/tests"
printf '/* %s 6: nothing lost */\n' Issue >"$seeded/src/x.c"
printf '# see brief %s\n' '#2' >"$seeded/tests/x.sh"
printf 'cmake -S %s/main -B build\n' /work >"$seeded/docs/x.md"
printf 'Sections 4.2.1 and 4.3 of the spec, docs/output.md and tissue 3 are fine.\n' >"$seeded/docs/ok.md"
printf 'Paths such as build/raylab and tools/bench.py are fine.\n' >"$seeded/README.md"
n=$(offences "$seeded" | wc -l)
[ "$n" = 3 ] || fail "the check finds $n of the 3 seeded offences: $(offences "$seeded")"
found=$(offences "$RAYLAB_SOURCE_DIR")
[ -z "$found" ] || fail "a comment names a work item or a document a machine's path: $found"
finish
