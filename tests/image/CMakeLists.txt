# The image stage: one suite per file, and shell tests that check our codecs
# against independent ones (netpbm, ImageMagick, pngcheck; skipped when
# missing). rl-testpattern writes the deterministic pictures they use.
raylab_add_suite(imagefmt test_imagefmt.c)
raylab_add_suite(byterun test_byterun.c)
raylab_add_suite(iff test_iff.c)
raylab_add_suite(tga test_tga.c)
raylab_add_suite(ppm test_ppm.c)
raylab_add_suite(png test_png.c)

add_executable(rl-testpattern testpattern.c)
raylab_posix_target(rl-testpattern)

add_executable(rl-truncwrite truncwrite.c)
raylab_posix_target(rl-truncwrite)
target_link_libraries(rl-truncwrite PRIVATE raylab_core)

raylab_program_path(pattern_path rl-testpattern)
raylab_program_path(truncwrite_path rl-truncwrite)
list(APPEND RAYLAB_TEST_ENV "RAYLAB_TEST_PATTERN=${pattern_path}" "RAYLAB_TEST_TRUNCWRITE=${truncwrite_path}")
raylab_add_shell_test(image.codecs_iff codecs_iff.sh)
raylab_add_shell_test(image.codecs_tga codecs_tga.sh)
raylab_add_shell_test(image.codecs_ppm codecs_ppm.sh)
raylab_add_shell_test(image.codecs_png codecs_png.sh)
raylab_add_shell_test(image.truncated codecs_truncated.sh)
raylab_add_shell_test(image.tools tools_image.sh)
raylab_add_shell_test(image.map_kinds map_kinds.sh)
