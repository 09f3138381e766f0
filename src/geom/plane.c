/* Placeholder: implemented by its owner. */
#include "geom/plane.h"

typedef int placeholder_plane;
