/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* kernel_digest.c - see kernel_digest.h. */
#include "kernel_digest.h"

#include "fxrt.h"

#if FXRT_NUMBER == FXRT_NUMBER_FIXED

/* xorshift32: the same input sequence everywhere */
static uint32_t next(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return *state = x;
}

/* spreads the magnitude over all bit lengths, like the host tests do */
static fx_real any_value(uint32_t *state)
{
    uint32_t r = next(state), bits = r % 32u, m = next(state);
    m = bits == 0 ? 0 : m >> (32u - bits);
    if (m > (uint32_t)INT32_MAX)
        m = (uint32_t)INT32_MAX;
    return (r & 0x100u) ? -(fx_real)m : (fx_real)m;
}

static void mix(uint64_t *h, fx_real v) /* FNV-1a over the four bytes */
{
    uint32_t u = (uint32_t)v;
    int i;
    for (i = 0; i < 4; i++) {
        *h ^= (u >> (8 * i)) & 0xFFu;
        *h *= UINT64_C(0x100000001B3);
    }
}

enum { MUL, DIV, SQRT, RSQRT, EXP, LOG2, POW, SIN, COS, TAN, ATAN2, ACOS, DOT, CROSS, LENGTH,
       NORMALIZE, PARSE, KERNELS };
static const char *const names[KERNELS] = {
    "mul", "div", "sqrt", "rsqrt", "exp", "log2", "pow", "sin", "cos", "tan", "atan2",
    "acos", "vec3_dot", "vec3_cross", "vec3_length", "vec3_normalize", "parse"};

static void digest_one(int kernel, uint64_t *h, uint32_t *state)
{
    fx_real a = any_value(state), b = any_value(state);
    fx_vec3 u = fx_vec3_make(a, b, any_value(state)), v;
    switch (kernel) {
    case MUL: mix(h, fx_mul(a, b)); break;
    case DIV: mix(h, fx_div(a, b)); break;
    case SQRT: mix(h, fx_sqrt(a)); break;
    case RSQRT: mix(h, fx_rsqrt(a)); break;
    case EXP: mix(h, fx_exp(a % (24 << 16))); break;
    case LOG2: mix(h, fx_log2(a)); break;
    case POW: mix(h, fx_pow((fx_real)((uint32_t)a % 0x10001u), b % (1000 << 16))); break;
    case SIN: mix(h, fx_sin(a)); break;
    case COS: mix(h, fx_cos(a)); break;
    case TAN: mix(h, fx_tan(a)); break;
    case ATAN2: mix(h, fx_atan2(a, b)); break;
    case ACOS: mix(h, fx_acos(a % 0x12000)); break;
    case DOT:
        v = fx_vec3_make(b, any_value(state), a);
        mix(h, fx_vec3_dot(u, v));
        break;
    case CROSS:
        v = fx_vec3_cross(u, fx_vec3_make(b, a, any_value(state)));
        mix(h, v.x); mix(h, v.y); mix(h, v.z);
        break;
    case LENGTH: mix(h, fx_vec3_length(u)); break;
    case NORMALIZE:
        v = fx_vec3_normalize(u);
        mix(h, v.x); mix(h, v.y); mix(h, v.z);
        break;
    default: { /* a decimal number written from a, with the point in different places */
        char text[24];
        int n = 0, i;
        uint32_t digits = (uint32_t)a, point = next(state) % 12u;
        fx_real value = 0;
        if (a < 0) text[n++] = '-';
        for (i = 0; i < 10; i++) {
            if ((uint32_t)i == point) text[n++] = '.';
            text[n++] = (char)('0' + digits % 10u);
            digits /= 10u;
        }
        mix(h, fx_parse(text, (size_t)n, &value, NULL) == FXRT_OK ? value : -1);
        break;
    }
    }
}

size_t kernel_digests(kernel_digest *out, size_t capacity, uint32_t count)
{
    size_t k;
    for (k = 0; k < KERNELS && k < capacity; k++) {
        uint64_t h = UINT64_C(0xCBF29CE484222325);
        uint32_t state = 0x2545F491u + (uint32_t)k, i;
        for (i = 0; i < count; i++)
            digest_one((int)k, &h, &state);
        out[k].name = names[k];
        out[k].digest = h;
    }
    return k;
}

#else

size_t kernel_digests(kernel_digest *out, size_t capacity, uint32_t count)
{
    (void)out;
    (void)capacity;
    (void)count;
    return 0; /* the digests are of the fixed build's bits */
}

#endif
