raylab_add_suite(lexer test_lexer.c)
raylab_add_suite(parser test_parser.c)
raylab_add_suite(parse_errors test_parse_errors.c)
# The locale suite runs only under with_comma_locale.sh (unit.locale, which
# tests/CMakeLists.txt registers once raylab_tests exists).
raylab_add_suite(locale test_locale.c MANUAL)
raylab_add_suite(parse_mesh test_parse_mesh.c)
