/* fx_sqrt.c - correctly rounded square root and reciprocal square root.
 *
 * sqrt of a Q16.16 value a is the integer square root of a * 2^16.  The integer
 * root is estimated by Newton steps on the top 32 bits (two 32/32 divides after a
 * linear first guess), widened to 32 bits with one more Newton step, and then
 * settled exactly with 64-bit squares, so the result is the rounded root, never
 * one off.
 */
#include "fx_internal.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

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

fx_real fx_sqrt(fx_real a)
{
    if (a <= 0)
        return 0;
    return (fx_real)fx__sqrt_u64((uint64_t)a << 16); /* < 2^23.5 */
}

fx_real fx_rsqrt(fx_real a)
{
    uint32_t x, root, y, rem;
    unsigned z;
    const uint64_t target = (uint64_t)1 << 50;

    if (a <= 0)
        return FX_MAX;
    /* y = round(2^24 / sqrt(x)).  Estimate it from a 32-bit-precise root of x,
     * shifted up to fill 64 bits, then settle the rounding exactly: y is the
     * rounded value when (2y - 1)^2 x <= 2^50 < (2y + 1)^2 x. */
    x = (uint32_t)a;
    z = fx__clz32(x) & ~1u;
    root = fx__sqrt_u64((uint64_t)x << (32 + z)); /* ~ sqrt(x) 2^(16 + z/2), >= 2^31 */
    y = fx__udiv64((uint64_t)1 << (40 + z / 2), root, &rem);
    while (y > 1 && (uint64_t)(2 * y - 1) * (2 * y - 1) * x > target)
        y--;
    while ((uint64_t)(2 * y + 1) * (2 * y + 1) * x <= target)
        y++;
    return (fx_real)y;
}

#endif
