/* Placeholder: implemented by its owner. */
#include "geom/cylinder.h"

typedef int placeholder_cylinder;
