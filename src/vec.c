/* vec.c - length and normalisation of fixed-point 3-vectors. */
#include "fx_internal.h"
#include "fxrt_vec.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* x^2 + y^2 + z^2 in Q32: each square is at most 2^62, so the sum fits 64 bits. */
static uint64_t squared_length(fx_vec3 v)
{
    return fx__sqr_u64(v.x) + fx__sqr_u64(v.y) + fx__sqr_u64(v.z);
}

fx_real fx_vec3_length(fx_vec3 v)
{
    uint32_t length = fx__sqrt_u64(squared_length(v)); /* sqrt of Q32 is Q16 */
    return length > (uint32_t)INT32_MAX ? FX_MAX : (fx_real)length;
}

/* 1/sqrt((i + 64.5) / 256) in Q14, i = 0..191: the first guess of rsqrt_q30,
 * good to about 8 bits.  Derived by scripts/gen_constants.py. */
static const uint16_t rsqrt_guess[192] = {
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

/* 1/sqrt(m / 2^32) in Q30 for m in [2^30, 2^32): a value in (1, 2], to about 30
 * bits, from the table and two Newton steps y = y (3 - t y^2) / 2, each three
 * 32x32->64 products. */
static uint32_t rsqrt_q30(uint32_t m)
{
    uint32_t y = (uint32_t)rsqrt_guess[(m >> 24) - 64] << 16;
    int i;
    for (i = 0; i < 2; i++) {
        uint32_t ty = (uint32_t)(fx__mul_u64(y, m) >> 32);          /* t y, Q30 */
        uint32_t ty2 = (uint32_t)(fx__mul_u64(ty, y) >> 30);        /* t y^2, Q30, ~1 */
        y = (uint32_t)(fx__mul_u64(y, (3u << 30) - ty2) >> 31);     /* Q30 */
    }
    return y;
}

/* c * y / 2^shift, rounded to nearest (ties away from zero). */
static fx_real scale_component(fx_real c, uint32_t y, unsigned shift)
{
    uint64_t m = (fx__mul_u64(fx__magnitude(c), y) + ((uint64_t)1 << (shift - 1))) >> shift;
    return c < 0 ? -(fx_real)m : (fx_real)m;
}

/* The unit vector of v, and its length when `length` is not NULL. */
static fx_vec3 unit_and_length(fx_vec3 v, fx_real *length)
{
    uint64_t s = squared_length(v), root;
    unsigned z, shift;
    uint32_t y, m;

    if (length)
        *length = 0;
    if (s == 0)
        return v;
    /* |v| = sqrt(s) in Q16, and n = v 2^16 / sqrt(s).  With an even z that puts
     * the top of s << z in [2^62, 2^64), m = its top 32 bits: sqrt(s) is
     * sqrt(m) 2^(16 - z/2) to 30 bits, and 1/sqrt(m) = y 2^-46, so
     * n = v y 2^(z/2 - 46). */
    z = fx__clz64(s) & ~1u;
    m = (uint32_t)((s << z) >> 32);
    y = rsqrt_q30(m);
    shift = 46 - z / 2;
    if (length) { /* sqrt(s) = m y 2^-(30 + z/2), to about 30 bits */
        root = (fx__mul_u64(m, y) + ((uint64_t)1 << (29 + z / 2))) >> (30 + z / 2);
        *length = root > (uint64_t)INT32_MAX ? FX_MAX : (fx_real)root;
    }
    return fx_vec3_make(scale_component(v.x, y, shift), scale_component(v.y, y, shift),
                        scale_component(v.z, y, shift));
}

fx_vec3 fx_vec3_normalize(fx_vec3 v) { return unit_and_length(v, NULL); }

fx_vec3 fx_vec3_normalize_length(fx_vec3 v, fx_real *length) { return unit_and_length(v, length); }

#endif
