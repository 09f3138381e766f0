# run_python.sh TEST.py: a Python unittest file beside this script; skipped
# (exit 77) without python3.
command -v python3 >/dev/null 2>&1 || { echo "SKIP: python3 is not installed (apt-get install python3)"; exit 77; }
exec python3 "$(dirname "$0")/$1"
