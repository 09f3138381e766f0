/* Placeholder: implemented by its owner. */
#include "raylab/scene.h"

typedef int placeholder_scene;
