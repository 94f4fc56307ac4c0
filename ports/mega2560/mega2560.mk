# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Arduino Mega 2560: ATmega2560, 8-bit AVR, 256 KB flash, 8 KB RAM, 16 MHz.
# Not a board of ports.mk (no picolibc, no semihosting): avr-gcc and avr-libc,
# the PPM over USART0, run by scripts/mega2560_run.sh under qemu-system-avr.
#   make mega2560-demo MEGA_SCENE=card [MEGA_SIZE=32x32] [MEGA_PROFILE=tiny|float]
#   (MEGA_PROFILE: the library full (default) or in the tiny profile, fixed, or
#   full in the float build: avr-libc's soft float, for make bench-boards)
#   make mega2560-demo MEGA_SCENE=balls_1 MEGA_NFF=1  (an SPD scene: nff2c --spd's
#   tables of $(SPD_DIR)/balls_1.nff in flash, the library built with
#   FXRT_SCENE_IN_FLASH 1)
#   make mega2560-run  (the same, and runs it under QEMU: build/mega2560/NAME.ppm)
#   make mega2560-cycles  (the same with MEGA_COUNTER=1 under simavr: the render's
#   clock cycles from Timer1; avr-libc's own linker script, as simavr loads only
#   .text and .data and has no trouble with ELPM)
MEGA_CC := avr-gcc
MEGA_FLAGS := -mmcu=atmega2560 -Os -ffunction-sections -fdata-sections
MEGA_SCENE ?= card
MEGA_SIZE ?=
MEGA_PROFILE ?= full
MEGA_SAMPLING ?=
MEGA_COUNTER ?= 0
MEGA_NFF ?= 0
# ports/mega2560/mega2560_config.h: the library's tables in flash, then the profile
MEGA_CONFIG := -Iports/mega2560 -DFXRT_CONFIG_FILE='"mega2560_config.h"'
MEGA_NUMBER_full := $(NUMBER_fixed) $(MEGA_CONFIG)
MEGA_NUMBER_tiny := $(NUMBER_fixed) $(MEGA_CONFIG) -DMEGA2560_PROFILE='"fxrt/profiles/tiny.h"'
MEGA_NUMBER_float := $(NUMBER_float) $(MEGA_CONFIG)
MEGA_NUMBER_full-flash := $(MEGA_NUMBER_full) -DFXRT_SCENE_IN_FLASH=1
MEGA_NUMBER_tiny-flash := $(MEGA_NUMBER_tiny) -DFXRT_SCENE_IN_FLASH=1

define MEGA_LIB
$(B)/mega2560/lib-$(1)/%.o: %.c
	@mkdir -p $$(@D)
	$(MEGA_CC) $(WARNINGS) $(MEGA_FLAGS) $(MEGA_NUMBER_$(1)) $(DEPFLAGS) -Iinclude -Isrc -c $$< -o $$@
MEGA_LIB_OBJS_$(1) := $(patsubst %.c,$(B)/mega2560/lib-$(1)/%.o,$(LIB_SRCS) $(SCENE_SRCS))
endef
$(foreach p,full tiny float full-flash tiny-flash,$(eval $(call MEGA_LIB,$(p))))

# One program a scene, size, sampling and profile: the Mega has no command line.
mega_size = $(if $(MEGA_SIZE),-DDEMO_WIDTH=$(word 1,$(subst x, ,$(MEGA_SIZE)))u -DDEMO_HEIGHT=$(word 2,$(subst x, ,$(MEGA_SIZE)))u)
mega_sampling = $(if $(MEGA_SAMPLING),-DDEMO_SAMPLING=FXRT_SAMPLING_$(shell echo $(MEGA_SAMPLING) | tr a-z A-Z))
# An nff2c scene: its tables in build/mega2560/scenes, a library whose render
# path reads scene arrays from flash (a lib-PROFILE-flash)
MEGA_LIB := $(MEGA_PROFILE)$(if $(filter 1,$(MEGA_NFF)),-flash)
MEGA_NFF_C := $(if $(filter 1,$(MEGA_NFF)),$(B)/mega2560/scenes/$(MEGA_SCENE).c)
$(B)/mega2560/scenes/%.c: $(SPD_DIR)/%.nff $(NFF2C)
	@mkdir -p $(@D)
	$(NFF2C) --spd $< -o $@
MEGA_NAME := demo-$(MEGA_SCENE)$(if $(MEGA_SIZE),-$(MEGA_SIZE))$(if $(MEGA_SAMPLING),-$(MEGA_SAMPLING))-$(MEGA_PROFILE)$(if $(filter 1,$(MEGA_COUNTER)),-count)
MEGA_LDSCRIPT := $(if $(filter 1,$(MEGA_COUNTER)),,-Wl,-T,ports/mega2560/mega2560.x)
MEGA_ELF := $(B)/mega2560/$(MEGA_NAME).elf

$(MEGA_ELF): ports/mega2560/demo.c $(MEGA_NFF_C) $(MEGA_LIB_OBJS_$(MEGA_LIB)) ports/mega2560/mega2560.mk \
		ports/mega2560/mega2560.x $(wildcard include/*.h src/*.h ports/mega2560/*.h)
	@mkdir -p $(@D)
	$(MEGA_CC) $(WARNINGS) $(MEGA_FLAGS) $(MEGA_NUMBER_$(MEGA_LIB)) -DDEMO_SCENE=fxrt_builtin_$(MEGA_SCENE) \
		$(mega_size) $(mega_sampling) -Iinclude ports/mega2560/demo.c $(MEGA_NFF_C) $(MEGA_LIB_OBJS_$(MEGA_LIB)) \
		-DDEMO_COUNTER=$(MEGA_COUNTER) -Wl,--gc-sections $(MEGA_LDSCRIPT) -o $@

.PHONY: mega2560-demo mega2560-run mega2560-cycles
mega2560-demo: $(MEGA_ELF)
	@avr-size $<
mega2560-run: $(MEGA_ELF)
	scripts/mega2560_run.sh $< $(B)/mega2560/$(MEGA_NAME).ppm
mega2560-cycles:
	$(MAKE) --no-print-directory -s mega2560-demo MEGA_COUNTER=1
	timeout 300 simavr -m atmega2560 -f 16000000 $(B)/mega2560/$(MEGA_NAME:-count=)-count.elf 2>&1 \
		| sed 's/\x1b\[[0-9;]*m//g' | grep -a -e '^cycles' -e '^stack_bytes' -e '^fxrt-board'
