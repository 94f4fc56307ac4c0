# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The QEMU boards.  Each port is a folder with a board.mk (CPU, memory map, how
# to run it); the architecture's counter.c comes from ports/arm or ports/riscv.
# Programs link with picolibc's own script and semihosting crt0, print over
# semihosting (picolibc: qemu's stderr) and return main's status as qemu's exit
# status.  They always run under timeout with stdin closed.
BOARDS :=
include $(sort $(wildcard ports/*/board.mk))

# The stack the programs get below the top of RAM (picolibc's default is 2 KB).
BOARD_STACK := 0x2000

comma := ,
board_map = $(word $(2),$(subst $(comma), ,$(BOARD_MAP_$(1))))
BOARD_LDFLAGS = --oslib=semihost --crt0=semihost -Wl,--gc-sections \
	-Wl,--defsym=__flash=$(call board_map,$(1),1),--defsym=__flash_size=$(call board_map,$(1),2) \
	-Wl,--defsym=__ram=$(call board_map,$(1),3),--defsym=__ram_size=$(call board_map,$(1),4) \
	-Wl,--defsym=__stack_size=$(BOARD_STACK)
BOARD_RUN = timeout 300 $(BOARD_QEMU_$(1)) -nographic -monitor none -icount shift=0 \
	-semihosting-config enable=on,target=native -kernel
