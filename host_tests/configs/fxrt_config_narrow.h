/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* A user configuration for the host tests: the paths a 32-bit core without a
 * long multiply takes (Cortex-M0), built and tested on the desktop.  Also shows
 * that FXRT_CONFIG_FILE reaches the library. */
#define FXRT_MUL_SPLIT 1
#define FXRT_DIV_WIDE 0
#define FXRT_DIVIDE_FREE 1
#define FXRT_TEST_CONFIG_NAME "narrow"
