/* Placeholder: implemented by its owner. */
#include "geom/box.h"

typedef int placeholder_box;
