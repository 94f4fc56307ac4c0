/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* counter.c (Arm Cortex-M) - SysTick as a count of executed instructions.
 *
 * Under qemu -icount shift=0 every instruction takes 1 ns of virtual time, and
 * SysTick counts the board's clock (25 MHz on mps2, 16 MHz on microbit), so one
 * tick is a fixed number of instructions (BOARD_NS_PER_TICK_X1000 / 1000).  The
 * counter is 24 bits wide and counts down; callers read it often enough (every
 * row) that it never wraps twice between two reads. */
#include "board.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

void board_counter_start(void)
{
    SYST_RVR = 0x00FFFFFFu;
    SYST_CVR = 0;
    SYST_CSR = 5u; /* enabled, processor clock, no interrupt */
}

uint32_t board_counter(void) { return 0x00FFFFFFu - SYST_CVR; /* counting up */ }

uint32_t board_counter_elapsed(uint32_t from, uint32_t to) { return (to - from) & 0x00FFFFFFu; }
