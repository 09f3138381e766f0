# The output, by kind (docs/output.md): a symbolic link is followed and its
# target replaced, the link kept; a character device, FIFO or socket is
# written to directly and stays what it was; -o- is standard output; a
# block device is refused; -c on anything but a file is refused; a
# 250-character name works; a name whose extension says another format
# gets a warning naming both. Device nodes are made with mknod here, never
# the machine's own.
. "$(dirname "$0")/lib.sh"
cd "$work"
scene="$scenes/doc/4.10-lights.rl"
size="-w64 -h48"
formats="iff tga ppm"
"$RAYLAB" -i"$scene" -oprobe.png -w2 -h2 --quiet >/dev/null 2>&1 && formats="$formats png"
for f in $formats; do
  expect_status 0 "$RAYLAB" -i"$scene" -oref.$f $size
  expect_status 130 "$RAYLAB" -i"$scene" -opart5.$f $size --interrupt-after=5
done

# The ISO C platform layer cannot tell one kind of file from another (and
# opening a FIFO to look blocks): standard output, the long name and the
# format warning only (docs/portability.md).
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  echo "SKIP (ISO C platform layer): FIFOs, sockets, devices and links"
else
# ---- a FIFO with a reader, every format: the same bytes, still a FIFO ----
mkfifo fifo
for f in $formats; do
  cat fifo >got.$f &
  reader=$!
  expect_status 0 "$RAYLAB" -i"$scene" -ofifo -f$f $size
  wait $reader
  cmp -s got.$f ref.$f || fail "$f through a FIFO differs from a file render"
  [ -p fifo ] || fail "$f: the FIFO was replaced"
done
# interrupted: TGA and PPM have sent their header and the rows done; IFF
# and PNG are sent whole, as the 5-row image a file would hold
for f in $formats; do
  cat fifo >got5.$f &
  reader=$!
  expect_status 130 "$RAYLAB" -i"$scene" -ofifo -f$f $size --interrupt-after=5
  wait $reader
  case $f in
  tga | ppm)
    expect_stderr "interrupted: sent 5 of 48 rows to fifo (SIGINT; the header sent said 48)"
    head -c $(($(wc -c <ref.$f) - 43 * 64 * 3)) ref.$f >want5.$f
    cmp -s got5.$f want5.$f || fail "$f: an interrupted FIFO did not get the header and 5 rows"
    ;;
  *)
    expect_stderr "interrupted: sent 5 of 48 rows to fifo, as a complete 5-row image (SIGINT)"
    cmp -s got5.$f part5.$f || fail "$f: an interrupted FIFO did not get the 5-row image"
    ;;
  esac
done
[ -p fifo ] || fail "the FIFO was replaced"
expect_status 2 "$RAYLAB" -i"$scene" -ofifo $size -c
expect_stderr "fifo: error: -c continues a file, and the output is a FIFO"

fi

# ---- standard output, every format, piped into cmp ----
for f in $formats; do
  "$RAYLAB" -i"$scene" -o- -f$f $size 2>err | cmp -s - ref.$f || fail "-o- -f$f differs from a file render"
done
expect_status 2 "$RAYLAB" -i"$scene" -o- $size -c
expect_stderr "-c cannot continue standard output (-o-)"

# ---- a socket: connected to and written as a stream ----
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  : # (above)
elif command -v python3 >/dev/null 2>&1; then
  python3 -c '
import socket, sys
server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
server.bind(sys.argv[1])
server.listen(1)
open(sys.argv[3], "w").close()
connection, _ = server.accept()
with open(sys.argv[2], "wb") as out:
    while True:
        data = connection.recv(65536)
        if not data:
            break
        out.write(data)
' sock got-sock.tga ready &
  server=$!
  i=0
  while [ ! -e ready ] && [ $i -lt $((6000 * scale)) ]; do sleep 0.05; i=$((i + 1)); done
  expect_status 0 "$RAYLAB" -i"$scene" -osock -ftga $size
  wait $server
  cmp -s got-sock.tga ref.tga || fail "a socket did not get the picture"
  [ -S sock ] || fail "the socket was replaced"
else
  echo "SKIP (no python3): the socket output"
fi

# ---- device nodes (made here: 1,3 is a null device) ----
if [ "${RAYLAB_PLATFORM:-posix}" = iso ]; then
  :
elif [ "$(id -u)" = 0 ] && mknod null c 1 3 2>/dev/null; then
  expect_status 0 "$RAYLAB" -i"$scene" -onull $size
  [ -c null ] || fail "the character device was replaced"
  expect_status 130 "$RAYLAB" -i"$scene" -onull $size --interrupt-after=3
  [ -c null ] || fail "the character device was replaced after an interrupt"
  expect_status 2 "$RAYLAB" -i"$scene" -onull $size -c
  expect_stderr "null: error: -c continues a file, and the output is a character device"
  mknod block b 7 200
  expect_status 1 "$RAYLAB" -i"$scene" -oblock $size
  expect_stderr "block: error: the output is a block device"
  [ -b block ] || fail "the block device was replaced"
  rm -f null block
else
  echo "SKIP (not root, or mknod refused): the device-node outputs"
fi
[ "$(ls -A | grep -c raylab-)" = 0 ] || fail "temporary files left: $(ls -A | grep raylab-)"

# ---- symbolic links: the target replaced, the link kept ----
if [ "${RAYLAB_PLATFORM:-posix}" != iso ]; then
mkdir d
printf 'old\n' >d/real.tga
ln -s real.tga d/link.tga       # relative to its own folder
ln -s d/link.tga chain.tga      # a link to a link
ln -s nothing-yet.tga dangling.tga
ln -s fifo tofifo
expect_status 0 "$RAYLAB" -i"$scene" -ochain.tga $size
[ -L chain.tga ] && [ -L d/link.tga ] || fail "a link was replaced"
cmp -s d/real.tga ref.tga || fail "the link's target was not written"
expect_status 0 "$RAYLAB" -i"$scene" -odangling.tga $size
[ -L dangling.tga ] || fail "the dangling link was replaced"
cmp -s nothing-yet.tga ref.tga || fail "the dangling link's target was not created"
cat fifo >got-link.tga &
reader=$!
expect_status 0 "$RAYLAB" -i"$scene" -otofifo $size -ftga
wait $reader
cmp -s got-link.tga ref.tga || fail "a link to a FIFO did not stream"
# -c through a link continues its target
expect_status 130 "$RAYLAB" -i"$scene" -ochain.tga $size --interrupt-after=7
expect_status 0 "$RAYLAB" -i"$scene" -ochain.tga $size -c
cmp -s d/real.tga ref.tga || fail "-c through a link differs from a full render"
[ -L chain.tga ] || fail "-c replaced the link"
[ "$(ls -A d | tr '\n' ' ')" = "link.tga real.tga " ] || fail "the link's folder holds: $(ls -A d)"
fi

# ---- a 250-character name (the temporary name is cut to fit) ----
long=$(printf '%0246d' 0 | tr 0 n).tga
mkdir long
for named in "" 1; do
  expect_status 0 env RAYLAB_NAMED_TEMP=$named "$RAYLAB" -i"$scene" -olong/$long $size
  [ "$(ls -A long)" = "$long" ] || fail "a 250-character output (named temp '$named'): the folder holds $(ls -A long)"
  cmp -s long/$long ref.tga || fail "the 250-character output is not the picture"
done

# ---- the name's extension and the format disagree: a warning, -f decides ----
expect_status 0 "$RAYLAB" -i"$scene" -ox.png -ftga $size
expect_stderr "x.png: warning: the name says png, but -ftga writes tga (-f decides)"
cmp -s x.png ref.tga || fail "-ftga -ox.png did not write TGA"
printf 'Globals:\n  format ppm\n:end\nSphere: :end\nLight: location 0 -5 5 :end\n' >fmt.rl
expect_status 0 "$RAYLAB" -ifmt.rl -oy.tga -w8 -h6
expect_stderr "fmt.rl:2:10: warning: \`format ppm\` writes ppm, but the output y.tga says tga (-f decides)"
[ "$(head -c 2 y.tga)" = P6 ] || fail "the scene's format did not decide"
expect_status 0 "$RAYLAB" -ifmt.rl -oz.ppm -w8 -h6
[ ! -s err ] || fail "a format that agrees with the name warned: $(cat err)"
finish
