/* Placeholder: implemented by its owner. */
#include "geom/cone.h"

typedef int placeholder_cone;
