#include "contour.h"
#include "contour/version.hpp"

extern "C" {

const char* ct_version(void) { return contour::version_string(); }

int ct_abi_version(void) { return CT_ABI_VERSION; }

}  // extern "C"
