# cmake --install into a temporary prefix: every file in its place, and the
# installed programs render and join an installed scene as the build's do;
# RAYLAB_MARCH's refusal of a value the compiler does not know.
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " raylab_emulator)
list(APPEND RAYLAB_TEST_ENV "CMAKE_COMMAND=${CMAKE_COMMAND}" "RAYLAB_EMULATOR=${raylab_emulator}")
raylab_add_shell_test(install.prefix test_install.sh)
raylab_add_shell_test(install.completion test_completion.sh)
raylab_add_shell_test(install.march test_march.sh)
