# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Cross targets: the library built for each board CPU, as objects only (the
# boards themselves come with ports/).  One line per CPU: compiler and flags.
CROSS_CPUS := cortex-m0 cortex-m3 cortex-m4f rv32imac

CROSS_CC_cortex-m0 := arm-none-eabi-gcc
CROSS_FLAGS_cortex-m0 := -mthumb -mcpu=cortex-m0 -mfloat-abi=soft --specs=picolibc.specs
CROSS_CC_cortex-m3 := arm-none-eabi-gcc
CROSS_FLAGS_cortex-m3 := -mthumb -mcpu=cortex-m3 -mfloat-abi=soft --specs=picolibc.specs
CROSS_CC_cortex-m4f := arm-none-eabi-gcc
CROSS_FLAGS_cortex-m4f := -mthumb -mcpu=cortex-m4 -mfloat-abi=hard -mfpu=fpv4-sp-d16 --specs=picolibc.specs
CROSS_CC_rv32imac := riscv64-unknown-elf-gcc
CROSS_FLAGS_rv32imac := -march=rv32imac -mabi=ilp32 -mcmodel=medany --specs=picolibc.specs

# Optimisation per CPU: -Os, but -O2 on RV32, where gcc's -Os turns every copy
# of a 12-byte vector into a call of picolibc's byte-by-byte memcpy (29% of a
# render's instructions at -Os).
CROSS_OPT_SECTIONS := -ffunction-sections -fdata-sections
CROSS_OPT_cortex-m0 := -Os $(CROSS_OPT_SECTIONS)
CROSS_OPT_cortex-m3 := -Os $(CROSS_OPT_SECTIONS)
CROSS_OPT_cortex-m4f := -Os $(CROSS_OPT_SECTIONS)
CROSS_OPT_rv32imac := -O2 $(CROSS_OPT_SECTIONS)
