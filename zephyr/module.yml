# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt as a Zephyr module: west or ZEPHYR_EXTRA_MODULES finds this file.
name: fxrt
build:
  cmake: zephyr
  kconfig: zephyr/Kconfig
