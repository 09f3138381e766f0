raylab_add_shell_test(corpus.scenes run_scenes.sh)
raylab_add_shell_test(corpus.images run_images.sh)
raylab_add_shell_test(corpus.meshes run_meshes.sh)
