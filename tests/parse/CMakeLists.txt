raylab_add_suite(lexer test_lexer.c)
raylab_add_suite(parser test_parser.c)
raylab_add_suite(parse_errors test_parse_errors.c)
# The locale suite runs only under with_comma_locale.sh.
raylab_add_suite(locale test_locale.c MANUAL)
if(CHECK_FOUND)
  add_test(NAME unit.locale COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/with_comma_locale.sh
           $<TARGET_FILE:raylab_tests> locale)
  set_tests_properties(unit.locale PROPERTIES ENVIRONMENT "${RAYLAB_TEST_ENV}" SKIP_RETURN_CODE 77)
endif()
