/* Placeholder: implemented by its owner. */
#include "geom/csg.h"

typedef int placeholder_csg;
