/* Placeholder: implemented by its owner. */
#include "geom/world.h"

typedef int placeholder_bvh;
