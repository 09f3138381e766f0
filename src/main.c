/* raylab: the command line of 3.2. */
#include "app/app.h"
#include "platform/platform.h"

int main(int argc, char **argv)
{
    platform_tune_memory();
    return raylab_main(argc, argv);
}
