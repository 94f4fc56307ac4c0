/* vec.c - length and normalisation of fixed-point 3-vectors. */
#include "fx_internal.h"
#include "fxrt_vec.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* x^2 + y^2 + z^2 in Q32: each square is at most 2^62, so the sum fits 64 bits. */
static uint64_t squared_length(fx_vec3 v)
{
    return (uint64_t)((int64_t)v.x * v.x) + (uint64_t)((int64_t)v.y * v.y) +
           (uint64_t)((int64_t)v.z * v.z);
}

fx_real fx_vec3_length(fx_vec3 v)
{
    uint32_t length = fx__sqrt_u64(squared_length(v)); /* sqrt of Q32 is Q16 */
    return length > (uint32_t)INT32_MAX ? FX_MAX : (fx_real)length;
}

/* c * inverse / 2^shift, rounded to nearest (ties away from zero). */
static fx_real scale_component(fx_real c, uint32_t inverse, unsigned shift)
{
    uint64_t m = ((uint64_t)fx__magnitude(c) * inverse + ((uint64_t)1 << (shift - 1))) >> shift;
    return c < 0 ? -(fx_real)m : (fx_real)m;
}

fx_vec3 fx_vec3_normalize(fx_vec3 v)
{
    uint64_t s = squared_length(v);
    unsigned z;
    uint32_t root, inverse, rem;

    if (s == 0)
        return v;
    /* |v| = sqrt(s) in Q16, and n = v 2^16 / sqrt(s).  Shift s up by an even z to
     * take a 32-bit-precise root: root ~ sqrt(s) 2^(z/2), in [2^31, 2^32).  Then
     * inverse = (2^63 - 1) / root and n = v inverse 2^(16 + z/2 - 63). */
    z = fx__clz64(s) & ~1u;
    root = fx__sqrt_u64(s << z);
    inverse = fx__udiv64(UINT64_C(0x7FFFFFFFFFFFFFFF), root, &rem);
    return fx_vec3_make(scale_component(v.x, inverse, 47 - z / 2),
                        scale_component(v.y, inverse, 47 - z / 2),
                        scale_component(v.z, inverse, 47 - z / 2));
}

#endif
