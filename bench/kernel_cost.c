/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* kernel_cost.c - executed instructions per call of each fixed-point kernel, on a
 * board under QEMU with -icount shift=0 (one instruction per nanosecond).
 *
 * The port's counter (ports/arm/counter.c: SysTick, a fixed number of
 * instructions a tick; ports/riscv/counter.c: minstret, exact).  Each kernel runs over the same 256
 * inputs 40 times; the same loop with the call replaced by a plain add is
 * subtracted.  Prints one line per kernel: name, instructions per call.
 */
#include <stdint.h>
#include <stdio.h>

#include "board.h"
#include "fxrt.h"

#define ROUNDS 40
#define INPUTS 256

static fx_real in_a[INPUTS], in_b[INPUTS];
static volatile fx_real sink;

static uint32_t random_state = 12345u;
static uint32_t next_random(void)
{
    random_state ^= random_state << 13;
    random_state ^= random_state >> 17;
    random_state ^= random_state << 5;
    return random_state;
}

typedef fx_real (*kernel2)(fx_real, fx_real);


static fx_real k_add(fx_real a, fx_real b) { return a + b; }
static fx_real k_mul(fx_real a, fx_real b) { return fx_mul(a, b); }
static fx_real k_div(fx_real a, fx_real b) { return fx_div(a, b); }
static fx_real k_sqrt(fx_real a, fx_real b) { (void)b; return fx_sqrt(a); }
static fx_real k_rsqrt(fx_real a, fx_real b) { (void)b; return fx_rsqrt(a); }
static fx_real k_expneg(fx_real a, fx_real b) { (void)b; return fx_exp(-a); }
static fx_real k_pow(fx_real a, fx_real b) { return fx_pow(a, b); }
static fx_real k_sin(fx_real a, fx_real b) { (void)b; return fx_sin(a); }
static fx_real k_tan(fx_real a, fx_real b) { (void)b; return fx_tan(a); }
static fx_real k_atan2(fx_real a, fx_real b) { return fx_atan2(a, b); }

static uint32_t run(kernel2 k)
{
    uint32_t t0, t1;
    int r, i;
    fx_real acc = 0;
    t0 = board_counter();
    for (r = 0; r < ROUNDS; r++)
        for (i = 0; i < INPUTS; i++)
            acc += k(in_a[i], in_b[i]);
    t1 = board_counter();
    sink = acc;
    return board_counter_elapsed(t0, t1);
}

struct kernel_case {
    const char *name;
    kernel2 fn;
    fx_real a_lo, a_hi, b_lo, b_hi; /* input ranges */
};

int main(void)
{
    static const struct kernel_case cases[] = {
        {"mul", k_mul, -(100 << 16), 100 << 16, -(100 << 16), 100 << 16},
        {"div", k_div, -(100 << 16), 100 << 16, 1 << 12, 100 << 16},
        {"sqrt", k_sqrt, 0, 1000 << 16, 0, 0},
        {"rsqrt", k_rsqrt, 1, 1000 << 16, 0, 0},
        {"exp(-x)", k_expneg, 0, 12 << 16, 0, 0},
        {"pow", k_pow, 0, 1 << 16, 1 << 16, 200 << 16},
        {"sin", k_sin, -205887, 205887, 0, 0},
        {"tan", k_tan, -97223, 97223, 0, 0},
        {"atan2", k_atan2, -(100 << 16), 100 << 16, -(100 << 16), 100 << 16},
    };
    unsigned c;
    int i;
    uint32_t base;

    board_counter_start();
    {
        /* calibration: a loop of exactly 2 instructions per turn, 100000 turns */
        uint32_t t0, t1, n = 100000u;
        t0 = board_counter();
#if !defined(__riscv)
        __asm__ volatile(".syntax unified\n1: subs %0, #1\n bne 1b" : "+l"(n) : : "cc");
#else
        __asm__ volatile("1: addi %0, %0, -1\n bnez %0, 1b" : "+r"(n));
#endif
        t1 = board_counter();
        printf("%-8s %6lu (expect 200000)\n", "calib",
               (unsigned long)((uint64_t)board_counter_elapsed(t0, t1) * BOARD_NS_PER_TICK_X1000 / 1000u));
    }
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const struct kernel_case *k = &cases[c];
        uint32_t ticks;
        for (i = 0; i < INPUTS; i++) {
            in_a[i] = k->a_lo + (fx_real)(next_random() % (uint32_t)(k->a_hi - k->a_lo + 1));
            in_b[i] = k->b_hi > k->b_lo
                          ? k->b_lo + (fx_real)(next_random() % (uint32_t)(k->b_hi - k->b_lo + 1))
                          : 0;
        }
        base = run(k_add);
        ticks = run(k->fn);
        printf("%-8s %6lu\n", k->name,
               (unsigned long)(((uint64_t)(ticks - base) * BOARD_NS_PER_TICK_X1000 / 1000u +
                                ROUNDS * INPUTS / 2) /
                               (ROUNDS * INPUTS)));
    }
    return 0;
}
