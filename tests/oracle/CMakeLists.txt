# POV-Ray as an oracle: skipped (with a message) without povray or python3.
raylab_add_shell_test(oracle.povray test_povray.sh)
