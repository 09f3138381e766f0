/* Placeholder: implemented by its owner. */
#include "raylab/display.h"

typedef int placeholder_display;
