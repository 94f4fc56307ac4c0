/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fxrt_config_small.h - a user's configuration header (fxrt_options.h), the one
 * scripts/check_install.sh builds `make lib CPU=... CONFIG=` with: a ray tree of
 * depth 4 at most, no dispersion, no ray tree recording, and the split multiply
 * (which fxrt_build_options() reports, so a program sees the header was used). */
#ifndef FXRT_CONFIG_SMALL_H
#define FXRT_CONFIG_SMALL_H

#define FXRT_MAX_DEPTH 4
#define FXRT_DISPERSION 0
#define FXRT_RAY_TREE 0
#define FXRT_MUL_SPLIT 1

#endif /* FXRT_CONFIG_SMALL_H */
