/*
 * isolayout/status.h - status codes shared by every module.
 *
 * One list, ISO_STATUS_MAP, generates the enum, iso_status_name() and
 * iso_strerror() (the libuv UV_ERRNO_MAP pattern).  0 is success; every
 * failure is negative.  Positive values are reserved for stop reasons of
 * iterative work (for example an optimizer that stopped on its budget),
 * which are outcomes, not failures.
 *
 * Details of a failure (which field, which line) live in the object that
 * failed or in an iso_diag filled by the caller's request; the status
 * says only what kind of failure it was.
 */
#ifndef ISOLAYOUT_STATUS_H
#define ISOLAYOUT_STATUS_H

#include "isolayout/export.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_STATUS_MAP(XX)                                                     \
  XX(OK, 0, "success")                                                         \
  XX(EINVAL, -1, "invalid argument")                                           \
  XX(ENOMEM, -2, "out of memory")                                              \
  XX(EIO, -3, "input/output error")                                            \
  XX(EPARSE, -4, "problem file is not valid")                                  \
  XX(EMASS, -5, "mass matrix is not positive definite")                        \
  XX(ECONVERGE, -6, "eigensolver did not converge")                            \
  XX(EBUG, -7, "internal error (LAPACK rejected an argument)")                 \
  XX(ERANGE, -8, "value out of range")                                         \
  XX(ENOTFOUND, -9, "no such item")                                            \
  XX(ENONFINITE, -10, "result is not finite")                                  \
  XX(EINTERRUPTED, -11, "interrupted")                                         \
  XX(EBUSY, -12, "in use by another run")                                     \
  XX(EEXIST, -13, "holds files isolayout did not write")

typedef enum iso_status {
#define XX(name, value, text) ISO_##name = (value),
  ISO_STATUS_MAP(XX)
#undef XX
} iso_status;

/* "ISO_EPARSE" for ISO_EPARSE; "ISO_UNKNOWN" for a value not in the list. */
ISO_API const char *iso_status_name(int status);

/* A one-line English description of the status. */
ISO_API const char *iso_strerror(int status);

#ifdef __cplusplus
}
#endif
#endif
