# Textures: colormaps, patterns, noise and turbulence, texture transforms,
# image maps and whole textures.
raylab_add_suite(colormap test_colormap.c)
raylab_add_suite(pattern test_pattern.c)
raylab_add_suite(noise test_noise.c)
raylab_add_suite(warp test_warp.c)
raylab_add_suite(imagemap test_imagemap.c)
raylab_add_suite(texture test_texture.c)
raylab_add_shell_test(pattern_scenes pattern_scenes.sh)
