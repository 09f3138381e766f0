#!/usr/bin/env python3
"""Checks a TextMate grammar the way an editor would apply it.

  check_tmlanguage.py GRAMMAR SCOPE-NAME FILE EXPECT

GRAMMAR (JSON, or a property list when it ends in .tmLanguage) must be a grammar whose rules are `match` rules (RayLab's words
and comments never span lines): its scopeName must be SCOPE-NAME, every
`include` must name a repository entry, every rule must have a name and a
regular expression that compiles. FILE is then tokenized line by line as
TextMate does: from the current position the rule whose match starts first
wins (the earlier rule on a tie), the position moves past it, and so on to
the end of the line. EXPECT holds lines "LINE COLUMN SCOPE WORD" (columns
from 1, SCOPE a scope name or a prefix of one ending in '.', or '-' for
none): the character at LINE:COLUMN must carry that scope. Mismatches are
printed; the exit status is 1 when there are any.

The grammar's expressions are written in the part of Oniguruma's syntax that
Python's re reads the same way (docs/editors.md), so this is a fair test of
what VS Code or Sublime Text will show.
"""
import json
import plistlib
import re
import sys


def rules_of(grammar, patterns, seen=()):
    """The match rules a pattern list stands for, includes resolved."""
    rules = []
    for pattern in patterns:
        if "include" in pattern:
            key = pattern["include"]
            if not key.startswith("#") or key[1:] not in grammar.get("repository", {}):
                raise ValueError("include %r names no repository entry" % key)
            if key in seen:
                raise ValueError("include %r includes itself" % key)
            rules += rules_of(grammar, [grammar["repository"][key[1:]]], seen + (key,))
        elif "patterns" in pattern and "match" not in pattern:
            rules += rules_of(grammar, pattern["patterns"], seen)
        else:
            if not isinstance(pattern.get("name"), str) or not isinstance(pattern.get("match"), str):
                raise ValueError("a rule without a name and a match: %r" % pattern)
            if "begin" in pattern or "end" in pattern:
                raise ValueError("begin/end rules are not expected here: %r" % pattern["name"])
            try:
                rules.append((pattern["name"], re.compile(pattern["match"])))
            except re.error as e:
                raise ValueError("rule %s: %s" % (pattern["name"], e))
    return rules


def tokenize(rules, line):
    """(start, end, scope) of each token of one line, in order."""
    tokens, position = [], 0
    while position <= len(line):
        best = None
        for name, expression in rules:
            m = expression.search(line, position)
            if m and (best is None or m.start() < best[0]):
                best = (m.start(), m.end(), name)
        if best is None:
            break
        tokens.append(best)
        position = best[1] if best[1] > best[0] else best[1] + 1
    return tokens


def scope_at(tokens, column):
    for start, end, name in tokens:
        if start <= column - 1 < end:
            return name
    return "-"


def matches(scope, want):
    if want == "-":
        return scope == "-"
    return scope == want or (want.endswith(".") and scope.startswith(want))


def main():
    if len(sys.argv) != 5:
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    grammar_path, scope_name, file_path, expect_path = sys.argv[1:]
    if grammar_path.endswith(".tmLanguage"):
        with open(grammar_path, "rb") as f:
            grammar = plistlib.load(f)
    else:
        with open(grammar_path, encoding="utf-8") as f:
            grammar = json.load(f)
    problems = []
    if grammar.get("scopeName") != scope_name:
        problems.append("scopeName is %r, not %r" % (grammar.get("scopeName"), scope_name))
    try:
        rules = rules_of(grammar, grammar.get("patterns", []))
    except ValueError as e:
        print("%s: %s" % (grammar_path, e))
        return 1
    if not rules:
        problems.append("the grammar has no rules")
    with open(file_path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    tokens = {}
    with open(expect_path, encoding="utf-8") as f:
        for spec in f:
            line, column, want, word = spec.split()[:4]
            line, column = int(line), int(column)
            if line not in tokens:
                tokens[line] = tokenize(rules, lines[line - 1])
            got = scope_at(tokens[line], column)
            if not matches(got, want):
                problems.append("%s:%d:%d '%s' has scope %s, not %s" % (file_path, line, column, word, got, want))
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
