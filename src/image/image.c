/* Placeholder: implemented by its owner. */
#include "raylab/image.h"

typedef int placeholder_image;
