# Every scene shipped in scenes/ (every example of the documentation among
# them, in scenes/doc/) is read and rendered without an error; the
# documentation's examples also without a warning.
. "$(dirname "$0")/lib.sh"
count=0
for f in $(find "$scenes" -name '*.rl' | sort); do
  count=$((count + 1))
  # scenes/models/ loads meshes the build makes with OpenSCAD (tools/models.cmake)
  case "$f" in */scenes/models/*) [ -f "${f%.rl}.stl" ] || { echo "skipped $f: no mesh (no openscad)"; continue; } ;; esac
  expect_status 0 "$RAYLAB" -i"$f" -fnone -w16 -h12 -d0 --quiet
  case "$f" in
  */scenes/doc/*)
    if [ -s "$work/err" ]; then
      fail "$f printed: $(head -3 "$work/err")"
    fi
    ;;
  esac
done
[ "$count" -ge 27 ] || fail "only $count scenes found under $scenes"
finish
