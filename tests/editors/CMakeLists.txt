# The editor syntax files of tools/editors/ (docs/editors.md): what the
# parser's keyword tables make, and highlighting as the language reads in
# Vim and by the TextMate grammar.
raylab_program_path(keywords_path rl-keywords)
list(APPEND RAYLAB_TEST_ENV "RAYLAB_KEYWORDS=${keywords_path}")
raylab_add_shell_test(editors.generated test_generated.sh)
raylab_add_shell_test(editors.vim test_vim.sh)
raylab_add_shell_test(editors.textmate test_textmate.sh)
