/* Placeholder: implemented by its owner. */
#include "geom/triangle.h"

typedef int placeholder_triangle;
