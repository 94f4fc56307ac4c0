# QEMU boards: how to link a bare-metal program for each, and how to run it.
# picolibc's own linker script and semihosting crt0; each board gives only its
# memory map.  Programs print over semihosting (picolibc: qemu's stderr) and
# return main's status as qemu's exit status.  Always under timeout, stdin closed.
BOARDS := microbit mps2-an385 mps2-an386 virt-rv32

BOARD_CPU_microbit := cortex-m0
BOARD_MAP_microbit := 0x0,0x40000,0x20000000,0x4000
BOARD_QEMU_microbit := qemu-system-arm -M microbit
BOARD_TICK_NS_X1000_microbit := 62500

BOARD_CPU_mps2-an385 := cortex-m3
BOARD_MAP_mps2-an385 := 0x0,0x400000,0x20000000,0x400000
BOARD_QEMU_mps2-an385 := qemu-system-arm -M mps2-an385
BOARD_TICK_NS_X1000_mps2-an385 := 40000

BOARD_CPU_mps2-an386 := cortex-m4f
BOARD_MAP_mps2-an386 := 0x0,0x400000,0x20000000,0x400000
BOARD_QEMU_mps2-an386 := qemu-system-arm -M mps2-an386
BOARD_TICK_NS_X1000_mps2-an386 := 40000

BOARD_CPU_virt-rv32 := rv32imac
BOARD_MAP_virt-rv32 := 0x80000000,0x100000,0x80100000,0x100000
BOARD_QEMU_virt-rv32 := qemu-system-riscv32 -M virt -bios none
BOARD_TICK_NS_X1000_virt-rv32 := 1000

comma := ,
board_map = $(word $(2),$(subst $(comma), ,$(BOARD_MAP_$(1))))
BOARD_LDFLAGS = --oslib=semihost --crt0=semihost -Wl,--gc-sections \
	-Wl,--defsym=__flash=$(call board_map,$(1),1),--defsym=__flash_size=$(call board_map,$(1),2) \
	-Wl,--defsym=__ram=$(call board_map,$(1),3),--defsym=__ram_size=$(call board_map,$(1),4)
BOARD_RUN = timeout 120 $(BOARD_QEMU_$(1)) -nographic -monitor none -icount shift=0 \
	-semihosting-config enable=on,target=native -kernel
