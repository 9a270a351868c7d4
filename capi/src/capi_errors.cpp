#include "capi_errors.hpp"

#include <string>

namespace contour::capi {
namespace {

// Published codes are the core's Errc values: keep them in step.
static_assert(CT_EINVAL == static_cast<int>(Errc::invalid_argument));
static_assert(CT_ENOMEM == static_cast<int>(Errc::out_of_memory));
static_assert(CT_EIO == static_cast<int>(Errc::io));
static_assert(CT_EPARSE == static_cast<int>(Errc::parse));
static_assert(CT_EUNSUPPORTED == static_cast<int>(Errc::unsupported));
static_assert(CT_ENUMERICAL == static_cast<int>(Errc::numerical));
static_assert(CT_EDEGENERATE == static_cast<int>(Errc::degenerate));
static_assert(CT_ECANCELLED == static_cast<int>(Errc::cancelled));
static_assert(CT_ENOTFOUND == static_cast<int>(Errc::not_found));
static_assert(CT_EINTERNAL == static_cast<int>(Errc::internal));
static_assert(CT_EDEVICE == static_cast<int>(Errc::device));

struct LastError {
    int code = CT_OK;
    std::string message;
};

thread_local LastError last_error;

}  // namespace

int set_last_error(const Status& status) { return set_last_error(static_cast<int>(status.code()), status.message().c_str()); }

int set_last_error(int code, const char* message)
{
    last_error.code = code;
    last_error.message = message != nullptr ? message : "";
    return code;
}

void clear_last_error()
{
    last_error.code = CT_OK;
    last_error.message.clear();
}

}  // namespace contour::capi

extern "C" {

const char* ct_last_error(void) { return contour::capi::last_error.message.c_str(); }

int ct_last_error_code(void) { return contour::capi::last_error.code; }

const char* ct_status_name(int status)
{
    if (status > 0 || status < CT_EDEVICE) return "unknown status";
    return contour::errc_name(static_cast<contour::Errc>(status));
}

}  // extern "C"
