/* Compiled with -std=c99 -pedantic -Werror by capi.header_is_strict_c99. */
#include "contour.h"

int header_compiles(void) { return CT_OK; }
