raylab_add_shell_test(corpus.scenes run_scenes.sh)
