/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* board.h - what a port gives the board programs: an instruction counter. */
#ifndef FXRT_BOARD_H
#define FXRT_BOARD_H

#include <stdint.h>

/* Nanoseconds of virtual time per counter tick, times 1000; under -icount
 * shift=0 one instruction takes 1 ns.  Set by the port's board.mk. */
#ifndef BOARD_NS_PER_TICK_X1000
#error "BOARD_NS_PER_TICK_X1000 comes from the port's board.mk"
#endif

void board_counter_start(void);
uint32_t board_counter(void);
/* ticks from one reading to a later one, across at most one wrap */
uint32_t board_counter_elapsed(uint32_t from, uint32_t to);

#endif
