/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* version.c - what the library was built as, so a program can check it links
 * against a library built with its own options. */
#include "fxrt_version.h"

const char *fxrt_version(void) { return FXRT_VERSION; }

uint32_t fxrt_build_options(void) { return FXRT_BUILD_OPTIONS; }
