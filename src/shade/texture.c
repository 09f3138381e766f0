/* Placeholder: implemented by its owner. */
#include "raylab/texture.h"

typedef int placeholder_texture;
