/* Placeholder: implemented by its owner. */
#include "geom/sphere.h"

typedef int placeholder_sphere;
