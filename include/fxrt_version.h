/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_version.h - the version of fxrt, and what the library was built as.
 *
 * A program compares the macros (what it was compiled against) with
 * fxrt_version() and fxrt_build_options() (what it links with). */
#ifndef FXRT_VERSION_H
#define FXRT_VERSION_H

#include <stdint.h>

#include "fxrt_options.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Semantic versioning: a change of MAJOR (or, before 1.0, of MINOR) may break
 * programs written against the API. */
#define FXRT_VERSION_MAJOR 0
#define FXRT_VERSION_MINOR 3
#define FXRT_VERSION_PATCH 0
/* "MAJOR.MINOR.PATCH" of the three above (host_tests check that they agree). */
#define FXRT_VERSION "0.3.0"

/* The version the library was built as: FXRT_VERSION of its own sources. */
const char *fxrt_version(void);
/* FXRT_BUILD_OPTIONS (fxrt_options.h) as the library saw it when it was built. */
uint32_t fxrt_build_options(void);

#ifdef __cplusplus
}
#endif

#endif /* FXRT_VERSION_H */
