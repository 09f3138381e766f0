#!/bin/sh
# docs/images.md, "Fuzzing":
# The fuzz smoke run of the test command: builds the libFuzzer
# harnesses with clang and runs each for SECONDS (default 60) from seed
# corpora made of scenes/, tests/corpus/, small images and small meshes.
#   tools/fuzz/smoke.sh BUILD_DIR REGULAR_BUILD_DIR [SECONDS]
# A crash, leak or timeout stops it with the harness's report and status 1;
# without clang it says so and does nothing.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:?usage: smoke.sh BUILD_DIR REGULAR_BUILD_DIR [SECONDS]}
regular=${2:?usage: smoke.sh BUILD_DIR REGULAR_BUILD_DIR [SECONDS]}
seconds=${3:-60}
if ! command -v clang >/dev/null 2>&1; then
  echo "fuzz smoke run skipped: clang is not installed (apt-get install clang)"
  exit 0
fi
mkdir -p "$build"
build=$(cd "$build" && pwd)
case "$regular" in /*) ;; *) regular="$PWD/$regular" ;; esac
CC=clang cmake -S "$top" -B "$build" -DRAYLAB_FUZZ=ON -DBUILD_TESTING=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target rl-fuzz-scene rl-fuzz-image rl-fuzz-mesh >"$build/build.log" 2>&1 ||
  { tail -30 "$build/build.log"; exit 1; }

scenes="$build/corpus-scene"
images="$build/corpus-image"
meshes="$build/corpus-mesh"
mkdir -p "$scenes" "$images" "$meshes"
i=0
for f in $(find "$top/scenes" "$top/tests/corpus/scenes" -name '*.rl' -size -64k); do
  i=$((i + 1))
  cp "$f" "$scenes/seed$i.rl"
done
cp "$top"/tests/corpus/images/* "$top"/scenes/doc/textures/* "$images/" 2>/dev/null
[ -x "$regular/tests/image/rl-testpattern" ] && sh "$top/tools/fuzz/make_corpus.sh" "$regular" "$images" >/dev/null 2>&1
cp "$top"/tests/corpus/meshes/* "$meshes/"
python3 "$top/tools/fuzz/make_mesh_seeds.py" "$meshes" 2>/dev/null

status=0
for harness in scene image mesh; do
  corpus="$scenes"
  extra="-dict=$top/tools/fuzz/scene.dict"
  [ "$harness" = image ] && corpus="$images" extra=""
  [ "$harness" = mesh ] && corpus="$meshes" extra="-dict=$top/tools/fuzz/mesh.dict"
  echo "fuzzing the $harness harness for $seconds s"
  # -timeout: no input may take longer than 10 s; the final line is the summary.
  if ! (cd "$build" && ./tools/rl-fuzz-$harness -max_total_time="$seconds" -max_len=16384 -timeout=10 \
    -rss_limit_mb=2048 $extra "$corpus" >"fuzz-$harness.log" 2>&1); then
    echo "the $harness fuzzer found a problem:"
    grep -A30 -E "ERROR|SUMMARY|crash-|timeout-|leak-" "$build/fuzz-$harness.log" | head -60
    status=1
  else
    tail -1 "$build/fuzz-$harness.log"
  fi
done
exit $status
