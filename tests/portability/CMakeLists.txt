# Portability (docs/portability.md): the ISO C99 rule for src/ outside the
# platform layer. The builds for other machines are tools/portability's.
raylab_add_shell_test(portability.iso_headers test_iso_headers.sh)
