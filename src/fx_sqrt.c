/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* fx_sqrt.c - correctly rounded square root and reciprocal square root.
 *
 * Both start from fx__rsqrt_q30, a reciprocal square root of the top 32 bits
 * from a table and two Newton steps, multiplies only (Cortex-M0 has no divide
 * instruction, and a 32/32 divide there is a ~40-instruction library call).
 * Its ~30 bits make an estimate within a few units of the integer result,
 * which is then settled exactly with 64-bit squares, so the result is the
 * rounded value, never one off.
 */
#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* 1/sqrt((i + 64.5) / 256) in Q14, i = 0..191: the first guess of fx__rsqrt_q30,
 * good to about 8 bits.  Derived by scripts/gen_constants.py. */
static const uint16_t FXRT_FLASH rsqrt_guess[192] = {
    32641, 32391, 32146, 31907, 31673, 31445, 31221, 31002, 30787, 30577, 30371, 30169,
    29972, 29778, 29587, 29401, 29217, 29038, 28861, 28688, 28518, 28350, 28186, 28024,
    27866, 27709, 27556, 27405, 27256, 27110, 26966, 26825, 26686, 26548, 26413, 26280,
    26149, 26020, 25893, 25767, 25644, 25522, 25402, 25283, 25167, 25051, 24938, 24826,
    24715, 24606, 24498, 24392, 24287, 24184, 24081, 23980, 23881, 23782, 23685, 23589,
    23494, 23400, 23307, 23216, 23125, 23036, 22947, 22860, 22774, 22688, 22604, 22520,
    22437, 22356, 22275, 22195, 22116, 22037, 21960, 21883, 21808, 21732, 21658, 21585,
    21512, 21440, 21368, 21298, 21228, 21159, 21090, 21022, 20955, 20888, 20822, 20757,
    20692, 20628, 20564, 20501, 20439, 20377, 20316, 20255, 20195, 20135, 20076, 20017,
    19959, 19902, 19845, 19788, 19732, 19676, 19621, 19566, 19512, 19458, 19405, 19352,
    19299, 19247, 19196, 19144, 19093, 19043, 18993, 18943, 18894, 18845, 18797, 18749,
    18701, 18653, 18606, 18560, 18513, 18467, 18422, 18376, 18331, 18287, 18242, 18198,
    18155, 18111, 18068, 18025, 17983, 17941, 17899, 17857, 17816, 17775, 17734, 17694,
    17654, 17614, 17574, 17535, 17496, 17457, 17418, 17380, 17342, 17304, 17267, 17229,
    17192, 17155, 17119, 17082, 17046, 17010, 16974, 16939, 16904, 16869, 16834, 16799,
    16765, 16731, 16697, 16663, 16629, 16596, 16563, 16530, 16497, 16465, 16432, 16400,
};

/* floor(g x / 2^s) for g < 2^16, 0 < s <= 16 and a result below 2^32: with
 * x = xh 2^16 + xl that is xh g 2^(16 - s) + floor(xl g / 2^s), two 16x16
 * products on Cortex-M0 instead of a 64-bit one. */
static uint32_t mul_small_shr(uint32_t g, uint32_t x, unsigned s)
{
#if FXRT_MUL_SPLIT
    return ((g * (x >> 16)) << (16 - s)) + ((g * (x & 0xFFFFu)) >> s);
#else
    return (uint32_t)(((uint64_t)g * x) >> s);
#endif
}

uint32_t fx__rsqrt_q30(uint32_t m)
{
    uint32_t g = FXRT_FLASH_U16(&rsqrt_guess[(m >> 24) - 64]); /* the first y is g 2^16 */
    uint32_t y, ty, ty2;

    /* Newton y = y (3 - t y^2) / 2, as t y = y m 2^-32, t y^2 = t y y 2^-30 and
     * y (3 - t y^2) 2^-31 in Q30.  With y = g 2^16 each product is by g alone. */
    ty = mul_small_shr(g, m, 16);
    ty2 = mul_small_shr(g, ty, 14);
    y = mul_small_shr(g, ((uint32_t)3 << 30) - ty2, 15);
    /* the same step at full width */
    ty = (uint32_t)(fx__mul_u64_hot(y, m) >> 32);
    ty2 = (uint32_t)(fx__mul_u64_hot(ty, y) >> 30);
    return (uint32_t)(fx__mul_u64_hot(y, ((uint32_t)3 << 30) - ty2) >> 31);
}

#if FXRT_DIVIDE_FREE
/* Cortex-M0: the estimate from fx__rsqrt_q30, multiplies only. */
uint32_t fx__sqrt_u64(uint64_t n)
{
    unsigned z;
    uint32_t m, root;
    uint64_t estimate, square;

    if (n == 0)
        return 0;
    z = fx__clz64(n) & ~1u; /* an even shift, so sqrt(n << z) = sqrt(n) << z/2 */
    m = fx__top_shl_u64(n, z); /* in [2^30, 2^32) */
    /* sqrt(m 2^32) = m / sqrt(m / 2^32) 2^-16 = m y 2^-30 with y = fx__rsqrt_q30(m),
     * to about 30 bits (a few units here), and sqrt(n) = that 2^(-z/2). */
    estimate = fx__mul_u64(m, fx__rsqrt_q30(m)) >> 30;
    root = (estimate > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)estimate) >> (z / 2);

    /* Settle floor(sqrt(n)) exactly, stepping the square with (r +- 1)^2 =
     * r^2 +- 2r + 1, then round: n - root^2 > root means the root is nearer to
     * root + 1 (n is an integer, (root + 1/2)^2 = root^2 + root + 1/4). */
    square = fx__mul_u64(root, root);
    while (square > n) {
        square -= 2 * (uint64_t)root - 1;
        root--;
    }
    while (root != 0xFFFFFFFFu && n - square >= 2 * (uint64_t)root + 1) {
        square += 2 * (uint64_t)root + 1;
        root++;
    }
    if (root != 0xFFFFFFFFu && n - square > root)
        root++;
    return root;
}
#else
/* Cores with a 32/32 divide instruction: two Newton steps on the top 32 bits
 * after a linear first guess, and one more at full width, take fewer
 * instructions than the reciprocal. */
uint32_t fx__sqrt_u64(uint64_t n)
{
    unsigned z;
    uint64_t nn, estimate;
    uint32_t m, s, r, q, root;

    if (n == 0)
        return 0;
    z = fx__clz64(n) & ~1u; /* an even shift, so sqrt(n << z) = sqrt(n) << z/2 */
    nn = n << z;
    m = (uint32_t)(nn >> 32); /* in [2^30, 2^32) */

    /* sqrt(m) to 16 bits: a line through [1/4, 1) within 4.5%, two Newton steps
     * (0.1% then 5e-7), and a final step down to the floor. */
    s = (m >> 17) + (m >> 19) + (m >> 21) + 0x5BC7u;
    s = (s + m / s) >> 1;
    s = (s + m / s) >> 1;
    if (s > 0xFFFFu)
        s = 0xFFFFu;
    while (s * s > m)
        s--;
    r = m - s * s; /* <= 2s < 2^17 */

    /* One Newton step at full width from s * 2^16, whose error is at most 2^16:
     * sqrt(nn) ~ s*2^16 + (nn - s^2 2^32) / (2 s 2^16), high by at most 1. */
    q = ((r << 15) | ((uint32_t)nn >> 17)) / s;
    estimate = (((uint64_t)s << 16) + q) >> (z / 2);

    /* Settle floor(sqrt(n)) exactly, then round: n - root^2 > root means the root
     * is nearer to root + 1 (n is an integer, (root + 1/2)^2 = root^2 + root + 1/4). */
    root = estimate > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)estimate;
    while ((uint64_t)root * root > n)
        root--;
    while (root != 0xFFFFFFFFu && (uint64_t)(root + 1) * (root + 1) <= n)
        root++;
    if (n - (uint64_t)root * root > root && root != 0xFFFFFFFFu)
        root++;
    return root;
}
#endif

fx_real fx_sqrt(fx_real a)
{
    if (a <= 0)
        return 0;
    return (fx_real)fx__sqrt_u64((uint64_t)a << 16); /* < 2^23.5 */
}

/* odd^2 x > 2^50, exactly, for odd^2 x < 2^64 (fx_rsqrt calls it with odd = 2y +- 1
 * for y within a few units of the result, so odd^2 x is near 2^50): the test that
 * settles fx_rsqrt.  On Cortex-M0 from 32x32->64 products (odd^2 = sh 2^32 + sl). */
static int exceeds_2_50(uint32_t odd, uint32_t x)
{
#if FXRT_MUL_SPLIT
    uint64_t square = fx__mul_u64(odd, odd);
    uint64_t low = fx__mul_u64((uint32_t)square, x);
    uint64_t high = fx__mul_u64((uint32_t)(square >> 32), x) + (low >> 32); /* the product / 2^32 */
    return high > ((uint64_t)1 << 18) || (high == ((uint64_t)1 << 18) && (uint32_t)low != 0);
#else
    return (uint64_t)odd * odd * x > ((uint64_t)1 << 50);
#endif
}

fx_real fx_rsqrt(fx_real a)
{
    uint32_t x, y;
    unsigned z;

    if (a <= 0)
        return FX_MAX;
    /* y = round(2^24 / sqrt(x)).  With m = x 2^z in [2^30, 2^32) (z even),
     * 2^24 / sqrt(x) = fx__rsqrt_q30(m) 2^(z/2 - 22) to about 30 bits; then
     * settle the rounding exactly: y is the rounded value when
     * (2y - 1)^2 x <= 2^50 < (2y + 1)^2 x. */
    x = (uint32_t)a;
    z = fx__clz32(x) & ~1u;
    y = (fx__rsqrt_q30(x << z) + (1u << (21 - z / 2))) >> (22 - z / 2);
    while (y > 1 && exceeds_2_50(2 * y - 1, x))
        y--;
    while (!exceeds_2_50(2 * y + 1, x))
        y++;
    return (fx_real)y;
}

#endif
