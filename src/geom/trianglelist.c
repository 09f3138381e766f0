/* Placeholder: implemented by its owner. */
#include "geom/trianglelist.h"

typedef int placeholder_trianglelist;
