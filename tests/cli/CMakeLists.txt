raylab_add_shell_test(cli.demo1 test_demo1.sh)
raylab_add_shell_test(cli.command_line test_command_line.sh)
raylab_add_shell_test(cli.scene_errors test_scene_errors.sh)
raylab_add_shell_test(cli.all_scenes test_all_scenes.sh)
