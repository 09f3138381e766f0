# rl-keywords lists the scene language's words from the parser's tables;
# tools/editors/generate.py writes the editor syntax files from it. The
# target editor-files regenerates them in the source tree (tests/editors
# checks that they are current).
add_executable(rl-keywords ${CMAKE_CURRENT_LIST_DIR}/editors/keywords.c)
raylab_target_options(rl-keywords)
target_link_libraries(rl-keywords PRIVATE raylab_core)
set_target_properties(rl-keywords PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)

find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_custom_target(editor-files
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/editors/generate.py
            --keywords $<TARGET_FILE:rl-keywords> --out ${CMAKE_CURRENT_LIST_DIR}/editors
    DEPENDS rl-keywords
    COMMENT "Writing the editor syntax files in tools/editors/"
    VERBATIM)
endif()
