# POV-Ray 3.7 as an oracle (docs/comparison.md, docs/testing.md): the
# silhouettes of scenes/geometry/ agree to the pixel away from edges, and the
# shading of scenes/shading/ within the bounds tools/povcompare.py writes
# for each scene (one level where the two models agree). Then the same
# check against a RayLab that drops every reflection (-r1) must fail, which
# proves the oracle can. Small pictures (160 x 120) keep it quick.
. "$RAYLAB_SOURCE_DIR/tests/cli/lib.sh"
for tool in povray python3; do
  command -v $tool >/dev/null 2>&1 || { echo "SKIP: $tool is not installed (apt-get install $tool)"; exit 77; }
done
if [ "${RAYLAB_TEST_EMULATED:-0}" = 1 ]; then
  echo "SKIP: under an emulator; tools/portability compares these renders byte for byte with the native build's"
  exit 77
fi
export HOME="$work" # POV-Ray keeps its user configuration there
compare="$RAYLAB_SOURCE_DIR/tools/povcompare.py"
if ! python3 "$compare" --raylab "$RAYLAB" --out "$work/out" --size 160x120 --check >"$work/log" 2>&1; then
  cat "$work/log"
  fail "RayLab and POV-Ray disagree beyond the bounds (pictures in a scratch folder, removed)"
fi
grep -q "povcompare: 0 beyond their bounds" "$work/log" || fail "no verdict: $(tail -3 "$work/log")"
# The same check with reflections off must fail on the mirror scene.
printf '#!/bin/sh\nexec "%s" "$@" -r1\n' "$RAYLAB" >"$work/no-reflections"
chmod +x "$work/no-reflections"
if python3 "$compare" --raylab "$work/no-reflections" --out "$work/out" --size 160x120 --check --only shading \
  >"$work/log" 2>&1; then
  fail "the oracle passed a RayLab without reflections"
fi
grep -q "FAIL: shading/reflection.rl" "$work/log" || fail "reflections off, yet: $(grep FAIL "$work/log")"
finish
