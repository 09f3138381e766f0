/* The command line (3.2): everything happens in raylab_main. */
#include <stdio.h>

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    puts("RayLab: not yet");
    return 0;
}
