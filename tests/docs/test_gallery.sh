# tools/gallery --check: every picture in docs/img/ is, pixel for pixel, what
# raylab renders from its scene now, and the gallery sections of the docs are
# what the tool writes (docs/testing.md, "The gallery").
command -v python3 >/dev/null 2>&1 || { echo "SKIP: python3 is not installed (apt-get install python3)"; exit 77; }
: "${RAYLAB:?RAYLAB must name the raylab binary}"
exec python3 "$RAYLAB_SOURCE_DIR/tools/gallery" --check --raylab "$RAYLAB"
