/* main.c: bladesh, an interactive shell for the vibration of turbine blades
 * damped by dry friction. Everything is in src/sh_*.c. */
#include "sh_main.h"

int main(int argc, char **argv)
{
	return sh_main(argc, argv);
}
