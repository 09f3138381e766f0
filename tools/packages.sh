# Sourced by tools/setup and tools/portability: Debian packages, installed
# when missing and possible (root with apt-get), or named for the user.
# Each function prints with say(), which the sourcing script defines.

missing_packages() {
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || printf '%s ' "$p"
  done
}

install_packages() {
  command -v dpkg-query >/dev/null 2>&1 || { say "not a Debian system: install the equivalents of: $*"; return 0; }
  need=$(missing_packages "$@")
  [ -n "$need" ] || return 0
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    say "installing: $need"
    export DEBIAN_FRONTEND=noninteractive
    if ! { apt-get install -y --no-install-recommends $need >/dev/null 2>&1 ||
           { apt-get update >/dev/null 2>&1 && apt-get install -y --no-install-recommends $need >/dev/null 2>&1; }; }; then
      say "could not install: $need (offline?). Install them with: apt-get install $need"
    fi
  else
    say "missing Debian packages: $need"
    say "install them with: sudo apt-get install $need"
  fi
}
