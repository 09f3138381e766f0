/* Placeholder: implemented by its owner. */
#include "geom/disc.h"

typedef int placeholder_disc;
