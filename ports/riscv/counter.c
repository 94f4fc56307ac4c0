/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* counter.c (RISC-V) - minstret, the exact count of retired instructions
 * (low 32 bits; callers read it every row, so it never wraps twice between two
 * reads).  Zicsr is enabled for this one instruction only: -march=rv32imac_zicsr
 * would make gcc pick the rv64 libraries. */
#include "board.h"

void board_counter_start(void) {}

uint32_t board_counter(void)
{
    uint32_t n;
    __asm__ volatile(".option push\n.option arch, +zicsr\ncsrr %0, minstret\n.option pop" : "=r"(n));
    return n;
}

uint32_t board_counter_elapsed(uint32_t from, uint32_t to) { return to - from; }
