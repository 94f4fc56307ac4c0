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

CROSS_OPT := -Os -ffunction-sections -fdata-sections
