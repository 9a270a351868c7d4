// The C ABI's per-thread error state and the guard every entry point runs in.
#pragma once

#include "contour.h"
#include "contour/status.hpp"

namespace contour::capi {

// Records status as this thread's last error and returns its code.
int set_last_error(const Status& status);
int set_last_error(int code, const char* message);
void clear_last_error();

// Returns the code for status, recording it when it is an error.
inline int report(const Status& status)
{
    if (status.ok()) {
        clear_last_error();
        return CT_OK;
    }
    return set_last_error(status);
}

}  // namespace contour::capi
