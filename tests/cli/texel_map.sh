# Sourced by the tests that check an image map texel for texel:
# texel_map_scene KIND FILE writes map.rl, a plane seen head-on carrying
# the 64 x 32 picture FILE (read as KIND: iff, tga, ppm, png) planar-mapped
# at ambient 1, so that each pixel of a 64 x 32 render is one texel and the
# render is the picture's bytes (as in tests/cli/test_image_maps.sh).
texel_map_scene() {
  cat >map.rl <<SCENE
Plane: normal 0 -1 0 offset 0
  texture: ambient 1 diffuse 0 phong 0
    image: $1 $2 :end
    transform: scale 2 1 1 rotate 90 0 0 :end
  :end
:end
Light: :end
Camera: location 1 -2.5 0.5 viewpoint 1 0 0.5 aspect 4 2 5 :end
SCENE
}
