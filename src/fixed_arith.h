/* fixed_arith.h - fixed point only: the integer primitives under Q16.16's
 * division and square root (real_fixed.c), in exact integer arithmetic, so
 * every variant returns the same bits on every architecture:
 *
 *   sr_fxa_udiv64_32     64/32 -> 32 division whose quotient fits in 32 bits
 *   sr_fxa_isqrt_norm    floor(sqrt(x)) for x in [2^60, 2^62)
 *
 * On a 64-bit target the division is the hardware's; on a 32-bit one it is
 * Knuth's algorithm D in base 2^16 (Hacker's Delight, divlu), which needs
 * only two 32/32 divisions: one UDIV (Cortex-M3) or DIVU (RV32M) each,
 * instead of libgcc's 64/64 loop. Both are kept visible (the _d16 form is
 * always compiled) so tests/unit/test_fixed_prims.c can compare each with a
 * reference on any host. Private to the core. */
#ifndef SR_FIXED_ARITH_H
#define SR_FIXED_ARITH_H

#include <stdint.h>
#include "scanray/sr_real.h"

/* leading zeros of a non-zero uint32_t: __builtin_clz takes an unsigned
 * int, which is 16 bits on AVR (there a long is 32) */
#if __SIZEOF_INT__ >= 4
#define SR_FXA_CLZ32(d) __builtin_clz(d)
#else
#define SR_FXA_CLZ32(d) __builtin_clzl(d)
#endif

#if UINTPTR_MAX > 0xffffffffu
#define SR_FXA_NATIVE_DIV64 1
#else
#define SR_FXA_NATIVE_DIV64 0
#endif

/* n / d and n % d for d != 0, n < d * 2^32 (the quotient fits in 32 bits),
 * by two digits of base 2^16. d is shifted until its top bit is set, so each
 * digit's estimate q^ = (top two digits of the remainder) / (top digit of d)
 * is at most 2 too large (Knuth's theorem B); each correction step checks
 * it against the next digit of d. */
static inline uint32_t sr_fxa_udiv64_32_d16(uint64_t n, uint32_t d, uint32_t *rem)
{
    const uint32_t b = 65536u;
    uint32_t u1 = (uint32_t)(n >> 32), u0 = (uint32_t)n;
    uint32_t vn1, vn0, un32, un21, un10, un1, un0, q1, q0, rhat;
    int s = SR_FXA_CLZ32(d), i;
    d <<= s;
    vn1 = d >> 16;
    vn0 = d & 0xFFFFu;
    /* u1 < d before the shift, so un32 loses no bits */
    un32 = s ? (u1 << s) | (u0 >> (32 - s)) : u1;
    un10 = u0 << s;
    un1 = un10 >> 16;
    un0 = un10 & 0xFFFFu;

    q1 = un32 / vn1;
    rhat = un32 - q1 * vn1;
    for (i = 0; i < 2 && (q1 >= b || q1 * vn0 > b * rhat + un1); i++) {
        q1--;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    un21 = un32 * b + un1 - q1 * d;     /* mod 2^32: the true value is < d */

    q0 = un21 / vn1;
    rhat = un21 - q0 * vn1;
    for (i = 0; i < 2 && (q0 >= b || q0 * vn0 > b * rhat + un0); i++) {
        q0--;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    *rem = (un21 * b + un0 - q0 * d) >> s;
    return q1 * b + q0;
}

static inline uint32_t sr_fxa_udiv64_32(uint64_t n, uint32_t d, uint32_t *rem)
{
#if SR_FXA_NATIVE_DIV64
    uint64_t q = n / d;
    *rem = (uint32_t)(n - q * d);
    return (uint32_t)q;
#else
    return sr_fxa_udiv64_32_d16(n, d, rem);
#endif
}

/* a * b of two unsigned 32-bit values in 64 bits: sr_fx_lmul's unsigned
 * twin (sr_fixed.h), from 16-bit halves on ARMv6-M */
static SR_HOT_INLINE uint64_t sr_fxa_umul_h16(uint32_t a, uint32_t b)
{
    uint32_t ah = a >> 16, bh = b >> 16, al = a & 0xFFFFu, bl = b & 0xFFFFu;
    uint64_t mid = (uint64_t)(ah * bl) + (al * bh);
    return ((uint64_t)(ah * bh) << 32) + (mid << 16) + al * bl;
}

static SR_HOT_INLINE uint64_t sr_fxa_umul(uint32_t a, uint32_t b)
{
#if SR_FX_MUL_H16
    return sr_fxa_umul_h16(a, b);
#else
    return (uint64_t)a * b;
#endif
}

/* V <= 2^63 / dn, within 2^-28 of it (relative), for dn in [2^31, 2^32):
 * the reciprocal sr_fx_div3 estimates its quotients from (real_fixed.c).
 * v0 = 2^47 / (the top 16 bits of dn, plus one), by one 32-bit division,
 * lies below 2^63 / dn by at most 1.5 2^-15 of it; one Newton step
 * v1 = v0 (2 - dn v0 / 2^63) = V (1 - e^2) for v0 = V (1 - e) stays
 * below V, and its truncations (e's low word, the shift) lower it by at
 * most 3 more: V - v1 < 3.75 2^-30 V. Only 32-bit divisions and products:
 * on a Cortex-M3 one UDIV and two UMULLs, instead of a 64/32 division. */
static inline uint32_t sr_fxa_recip63_div(uint32_t dn)
{
    uint32_t v0 = (0xFFFFFFFFu / ((dn >> 16) + 1u)) << 15;   /* < 2^32 */
    uint64_t e = ((uint64_t)1 << 63) - sr_fxa_umul(dn, v0);   /* < 2^49 */
    return v0 + (uint32_t)(sr_fxa_umul(v0, (uint32_t)(e >> 32)) >> 31);
}

/* Square-root seeds: sr_fxa_sqrt_seed[i] = round(sqrt((i + 64.5) 2^24)),
 * the root of the middle of the interval of h (in [2^30, 2^32)) whose top
 * 8 bits are i + 64: within 2^-8 of sqrt(h) over the interval. */
static const uint16_t sr_fxa_sqrt_seed[192] = {
    32896, 33150, 33402, 33652, 33900, 34147, 34392, 34635, 34876, 35116, 35354, 35590,
    35825, 36059, 36291, 36521, 36750, 36978, 37204, 37429, 37652, 37874, 38095, 38315,
    38533, 38750, 38966, 39181, 39394, 39606, 39818, 40028, 40237, 40445, 40652, 40857,
    41062, 41266, 41469, 41671, 41871, 42071, 42270, 42468, 42665, 42861, 43057, 43251,
    43445, 43637, 43829, 44020, 44210, 44400, 44588, 44776, 44963, 45149, 45334, 45519,
    45703, 45886, 46069, 46250, 46431, 46612, 46791, 46970, 47149, 47326, 47503, 47679,
    47855, 48030, 48204, 48378, 48551, 48723, 48895, 49067, 49237, 49407, 49577, 49746,
    49914, 50082, 50249, 50416, 50582, 50747, 50912, 51077, 51241, 51404, 51567, 51730,
    51892, 52053, 52214, 52374, 52534, 52694, 52853, 53011, 53169, 53327, 53484, 53640,
    53797, 53952, 54108, 54262, 54417, 54571, 54724, 54877, 55030, 55182, 55334, 55485,
    55636, 55787, 55937, 56087, 56236, 56385, 56534, 56682, 56830, 56977, 57124, 57271,
    57417, 57563, 57709, 57854, 57999, 58143, 58287, 58431, 58574, 58717, 58860, 59002,
    59144, 59286, 59427, 59568, 59709, 59849, 59989, 60129, 60268, 60407, 60546, 60684,
    60822, 60960, 61098, 61235, 61372, 61508, 61644, 61780, 61916, 62051, 62186, 62321,
    62456, 62590, 62724, 62857, 62991, 63124, 63256, 63389, 63521, 63653, 63785, 63916,
    64047, 64178, 64309, 64439, 64569, 64699, 64828, 64957, 65086, 65215, 65344, 65472,
};

/* floor(x / (y 2^15)) for x < 2^62, 2^15 <= y <= 2^16 (the quotient is
 * below 2^32): floor(floor(x / 2^15) / y), by two base-2^16 digits, each a
 * 32-bit division as the running remainder stays below y <= 2^16. */
static inline uint32_t sr_fxa_div_by_shifted(uint64_t x, uint32_t y)
{
    uint64_t n = x >> 15;                       /* < 2^47 */
    uint32_t a = (uint32_t)(n >> 16), qa, b;    /* a < 2^31 */
    qa = a / y;
    b = ((a - qa * y) << 16) | ((uint32_t)n & 0xFFFFu);
    return (qa << 16) + b / y;
}

/* floor(sqrt(x)) for x in [2^60, 2^62), so the root is in [2^30, 2^31).
 * The seed y0 (8 bits good) gives, after one Newton step on h = x >> 30
 * (y = (y0 + h/y0) / 2: isqrt(h) or one above, as y0's error is under
 * 2^-8), t = y 2^15 within 2^-15 of sqrt(x) (relative). One Newton step on x
 * itself (t' = (t + x/t) / 2, a 64/32 division: t >= 2^30, x < 2^62) is
 * then below sqrt(x) + sqrt(x) (2^-15)^2 / 2 <= sqrt(x) + 1, and integer
 * Newton never falls below floor(sqrt(x)), as (t + x/t) / 2 >= sqrt(x) for
 * any t > 0: t' is the root or one above, which one square tells. */
static inline uint32_t sr_fxa_isqrt_norm(uint64_t x)
{
    uint32_t h = (uint32_t)(x >> 30), y, t;
    y = sr_fxa_sqrt_seed[(h >> 24) - 64];
    y = (y + h / y) >> 1;                       /* [2^15, 2^16] */
    t = y << 15;                                /* <= 2^31 */
    t = (uint32_t)(((uint64_t)t + sr_fxa_div_by_shifted(x, y)) >> 1);
    return t - (sr_fxa_umul(t, t) > x);
}

#endif
