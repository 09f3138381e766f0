/* 4.4.3.9 blurb: solid noise as the colormap index. */
#include "shade/noise.h"
#include "shade/pattern.h"

/* noise3's -1..1 mapped linearly onto 0..1. */
static double pattern_blurb_value(vec3 p) { return 0.5 + 0.5 * noise3(p); }

const pattern_method pattern_blurb_method = {PATTERN_BLURB, "blurb", pattern_blurb_value};
