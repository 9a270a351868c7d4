/*
 * contour.h - the stable C ABI of libcontour.
 *
 * Conventions (see capi/README.md):
 *  - every function returns int: CT_OK (0) on success, a negative CT_E* code on failure;
 *    ct_last_error() then describes the failure of the calling thread's last call.
 *  - published values never change meaning; new ones are only appended.
 *  - nothing ever throws, aborts or exits across this boundary.
 *  - one handle per thread unless a function says otherwise.
 */
#ifndef CONTOUR_H
#define CONTOUR_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(CONTOUR_BUILDING_CAPI)
#    define CT_API __declspec(dllexport)
#  else
#    define CT_API __declspec(dllimport)
#  endif
#else
#  define CT_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. Stable: values never change, new codes are appended. */
#define CT_OK 0
#define CT_EINVAL (-1)       /* an argument is NULL, out of range, NaN, ... */
#define CT_ENOMEM (-2)       /* out of memory, or beyond a documented size limit */
#define CT_EIO (-3)          /* a file could not be opened, read or written */
#define CT_EPARSE (-4)       /* a file or buffer is not in the expected format */
#define CT_EUNSUPPORTED (-5) /* valid input the library does not handle */
#define CT_ENUMERICAL (-6)   /* a solve is singular or too ill-conditioned to trust */
#define CT_EDEGENERATE (-7)  /* geometry too degenerate for the operation */
#define CT_ECANCELLED (-8)   /* a progress callback asked to stop */
#define CT_ENOTFOUND (-9)    /* an id that does not exist */
#define CT_EINTERNAL (-10)   /* a bug, or an unexpected failure in a dependency */
#define CT_EDEVICE (-11)     /* a camera or other device failed */

/* The ABI's version: bumped when a function or struct changes incompatibly.
 * It is also the shared library's soname number (libcontour.so.N). */
#define CT_ABI_VERSION 0

/* "0.1.0": the library's release. Never NULL. */
CT_API const char *ct_version(void);

/* CT_ABI_VERSION as the loaded library was built: compare with the header's. */
CT_API int ct_abi_version(void);

/* The message of the calling thread's last failed call, or "" if there was none.
 * Never NULL; valid until the same thread's next ct_* call. */
CT_API const char *ct_last_error(void);

/* The last failed call's status code on this thread (CT_OK if none). */
CT_API int ct_last_error_code(void);

/* A short constant name for a status code ("invalid argument"). Never NULL. */
CT_API const char *ct_status_name(int status);

#ifdef __cplusplus
}
#endif

#endif /* CONTOUR_H */
