/* fxrt.h - the whole public API of fxrt, a Whitted ray tracer in portable C99
 * that computes with fixed-point integers only (see README.md).
 *
 *   fxrt_options.h  compile-time options and their defaults
 *   fxrt_status.h   fxrt_status: errors are values
 *   fxrt_real.h     fx_real, the number type (fixed Q16.16, float or double)
 *   fxrt_vec.h      fx_vec3, 3-vectors of fx_real
 */
#ifndef FXRT_H
#define FXRT_H

#include "fxrt_options.h"
#include "fxrt_status.h"
#include "fxrt_real.h"
#include "fxrt_vec.h"

#define FXRT_VERSION "0.1.0"

#ifdef __cplusplus
extern "C" {
#endif

/* The version the library was built as, e.g. "0.1.0". */
const char *fxrt_version(void);
/* FXRT_BUILD_OPTIONS as the library saw it when it was built. */
uint32_t fxrt_build_options(void);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_H */
