/* raylab: the command line of 3.2. */
#include "app/app.h"

int main(int argc, char **argv) { return raylab_main(argc, argv); }
