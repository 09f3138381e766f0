# Out of memory anywhere (docs/limits.md): each allocation of a small render
# fails in turn (a preloaded allocator, fail_alloc.c, fails the Nth call and
# no other). Every run either succeeds with the right picture or exits 1
# with an error that says so; none crashes, and an earlier picture is kept
# whole, with nothing left beside it.
. "$(dirname "$0")/lib.sh"
shim=$1
cd "$work"
scene="$scenes/demo1.rl"
expect_status 0 "$RAYLAB" -i"$scene" -oref.tga -w8 -h6
printf 'an earlier picture\n' >earlier
run() { # N: the Nth allocation fails
  cp earlier pic.tga
  RAYLAB_FAIL_ALLOC=$1 RAYLAB_ALLOC_COUNT=$work/count LD_PRELOAD=$shim "$RAYLAB" -i"$scene" -opic.tga -w8 -h6 \
    --quiet >out 2>err
}
run 0
calls=$(cat count)
[ "$calls" -gt 20 ] || fail "the preloaded allocator saw only '$calls' calls"
failed=0 n=1
while [ $n -le "$calls" ]; do
  run $n
  status=$?
  case $status in
  0) cmp -s pic.tga ref.tga || fail "allocation $n failing: exit 0 but the picture is wrong" ;;
  1)
    failed=$((failed + 1))
    grep -q "error: .*\(out of memory\|Cannot allocate memory\)" err ||
      fail "allocation $n failing: exit 1 without saying so: $(head -c 200 err)"
    cmp -s pic.tga earlier || fail "allocation $n failing: the earlier picture changed"
    ;;
  *) fail "allocation $n failing: exit status $status: $(head -c 200 err)" ;;
  esac
  [ "$(ls -A | grep -c raylab-)" = 0 ] || fail "allocation $n failing: left $(ls -A | grep raylab-)"
  n=$((n + 1))
done
[ $failed -gt 10 ] || fail "only $failed of $calls failing allocations stopped the render"
echo "$calls allocations, $failed of them stopping the render"
finish
