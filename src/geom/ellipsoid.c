/* Placeholder: implemented by its owner. */
#include "geom/ellipsoid.h"

typedef int placeholder_ellipsoid;
