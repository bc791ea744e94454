/* sr_fixed.h - the fixed-point scalar of the core (SR_FIXED=1), in the
 * style of libfixmath: Q16.16 in an int32_t, 64-bit intermediates.
 *
 * Range and precision: -32768 .. 32767.99998 in steps of 1/65536
 * (1.5e-5). A product of two Q16.16 values is formed in 64 bits and
 * rounded back; squared lengths, discriminants and dot products used for
 * lengths are kept in Q32.32 (sr_wide), so a length up to ~2^29 / 65536
 * never overflows on its way to the square root. The renderer scales each
 * scene at load so that its finite geometry spans about 16 units (see
 * src/normalize.c): coordinates of 800 or of 0.01 are then equally well
 * represented, and squares of positions stay far below the Q16.16 limit
 * (181^2 = 32761).
 *
 * sr_mul, sr_div and sr_wto are checked: with SR_FIXED_TRAP=1 (the debug
 * build the tests run once) an overflow traps; otherwise it saturates.
 * sr_smul and sr_sdiv saturate on purpose and never trap: they mark the few
 * places where a huge value is expected (1/d of an axis-parallel ray).
 */
#ifndef SR_FIXED_H
#define SR_FIXED_H

#include <stdint.h>

typedef int32_t sr_real;
typedef int64_t sr_wide;            /* Q32.32 */

/* The format: every constant that depends on it derives from these. */
#define SR_FX_FRAC_BITS 16
/* int32_t, not int: int is 16 bits on AVR (the same type on 32-bit targets) */
#define SR_FX_ONE ((int32_t)1 << SR_FX_FRAC_BITS)
#define SR_FX_HALF ((int32_t)1 << (SR_FX_FRAC_BITS - 1))      /* 1/2: the rounding bias */
#define SR_FX_INT_LIMIT ((int32_t)1 << (31 - SR_FX_FRAC_BITS))  /* 32768: |x| < it */
#define SR_FX_SMALL ((int32_t)1 << (SR_FX_FRAC_BITS - 6))      /* 2^-6 in steps: a value under it keeps < 10 bits */
/* The range a scene's values may take: half the format's, so the sum or
 * difference of two of them never overflows (the parser refuses larger
 * numbers; normalize.c then scales the scene to about 16 units). */
#define SR_FX_SCENE_MAX 16383      /* a literal: messages quote it */
#if SR_FX_SCENE_MAX != (1 << (30 - SR_FX_FRAC_BITS)) - 1
#error "SR_FX_SCENE_MAX must be half the integer range of the format, minus 1"
#endif
#define SR_REAL_MAX ((sr_real)2147483647)
#define SR_REAL_EPS ((sr_real)1)
#define SR_REAL_NAME "fixed"

/* A Q16.16 constant from a decimal literal, rounded to nearest, saturated
 * (a constant expression: no floating point reaches the object code). */
#define SR_R(x) ((sr_real)((x) >= (double)SR_FX_INT_LIMIT - 0.5 / SR_FX_ONE ? 2147483647.0 \
                         : (x) <= -(double)SR_FX_INT_LIMIT ? -2147483648.0 \
                         : (x) * (double)SR_FX_ONE + ((x) >= 0 ? 0.5 : -0.5)))

#ifndef SR_FIXED_TRAP
#define SR_FIXED_TRAP 0
#endif

static inline sr_real sr_fx_saturate(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (sr_real)v;
}

static inline sr_real sr_fx_checked(int64_t v)
{
#if SR_FIXED_TRAP
    if (v > INT32_MAX || v < INT32_MIN)
        __builtin_trap();
#endif
    return sr_fx_saturate(v);
}

/* round-to-nearest (ties up) shift of a Q32.32 product back to Q16.16;
 * GCC and Clang shift signed values arithmetically on every target */
static inline int64_t sr_fx_round16(int64_t p) { return (p + SR_FX_HALF) >> SR_FX_FRAC_BITS; }

/* a * b in 64 bits. ARMv6-M (Cortex-M0/M0+) has only a 32x32->32 MUL, and
 * GCC calls libgcc's 64x64 __aeabi_lmul there; four 16x16 products do it
 * inline (the signed high halves keep each partial product within 32
 * bits: |ah bh| <= 2^30, |ah bl| < 2^31). The same value on every target. */
static SR_HOT_INLINE int64_t sr_fx_lmul_h16(int32_t a, int32_t b)
{
    int32_t ah = a >> 16, bh = b >> 16;        /* arithmetic: a = ah 2^16 + al */
    uint32_t al = (uint32_t)a & 0xFFFFu, bl = (uint32_t)b & 0xFFFFu;
    int64_t mid = (int64_t)(ah * (int32_t)bl) + (int64_t)((int32_t)al * bh);
    return (int64_t)(((uint64_t)(int64_t)(ah * bh) << 32) + ((uint64_t)mid << 16) + al * bl);
}
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define SR_FX_MUL_H16 1
static SR_HOT_INLINE int64_t sr_fx_lmul(int32_t a, int32_t b) { return sr_fx_lmul_h16(a, b); }
#else
#define SR_FX_MUL_H16 0
static inline int64_t sr_fx_lmul(int32_t a, int32_t b) { return (int64_t)a * b; }
#endif

/* sr_fx_saturate(sr_fx_round16(p)), trapping instead with trap (and
 * SR_FIXED_TRAP), from p's two 32-bit words: the rounded value fits in 32
 * bits iff bits 47..63 of p + 1/2 are all equal, i.e. the high word shifted
 * right 15 is 0 or -1 (one compare on a 32-bit target, not two 64-bit ones). */
static SR_HOT_INLINE sr_real sr_fx_round16_sat_hot(int64_t p, int trap)
{
    uint64_t u = (uint64_t)p + SR_FX_HALF;
    int32_t hi = (int32_t)(uint32_t)(u >> 32);
    uint32_t lo = (uint32_t)u;
    if ((uint32_t)(hi >> (SR_FX_FRAC_BITS - 1)) + 1u > 1u) {
#if SR_FIXED_TRAP
        if (trap)
            __builtin_trap();
#endif
        return hi < 0 ? INT32_MIN : INT32_MAX;
    }
    (void)trap;
    return (sr_real)((lo >> SR_FX_FRAC_BITS) | ((uint32_t)hi << (32 - SR_FX_FRAC_BITS)));
}
/* the same, inlined or not as the compiler sees fit (most call sites) */
static inline sr_real sr_fx_round16_sat(int64_t p, int trap) { return sr_fx_round16_sat_hot(p, trap); }

/* sr_fx_round16_sat(sr_fx_lmul_h16(a, b), trap) to the bit, without the
 * 64-bit product: with a = ah 2^16 + al (and b alike), floor((ab + 2^15) /
 * 2^16) = ah bh 2^16 + ah bl + al bh + floor((al bl + 2^15) / 2^16) exactly
 * (al bl + 2^15 < 2^32), a sum that fits in 48 bits; only its range is
 * checked in 64. For ARMv6-M, where the product is four 16x16 multiplies. */
static SR_HOT_INLINE sr_real sr_fx_mulr_h16(int32_t a, int32_t b, int trap)
{
    int32_t ah = a >> 16, bh = b >> 16;        /* arithmetic */
    uint32_t al = (uint32_t)a & 0xFFFFu, bl = (uint32_t)b & 0xFFFFu;
    int64_t r = (int64_t)(ah * (int32_t)bl) + (int32_t)al * bh + (int32_t)((al * bl + 0x8000u) >> 16) +
                (int64_t)((uint64_t)(int64_t)(ah * bh) << 16);
    if (r > INT32_MAX || r < INT32_MIN) {
#if SR_FIXED_TRAP
        if (trap)
            __builtin_trap();
#endif
        return r < 0 ? INT32_MIN : INT32_MAX;
    }
    (void)trap;
    return (sr_real)r;
}
#if SR_FX_MUL_H16
#define SR_FX_MULR(a, b, trap) sr_fx_mulr_h16(a, b, trap)
#else
#define SR_FX_MULR(a, b, trap) sr_fx_round16_sat(sr_fx_lmul(a, b), trap)
#endif

/* ---- the Q16.16 operations, libfixmath style ---------------------------- */
static inline sr_real sr_fx_mul(sr_real a, sr_real b) { return SR_FX_MULR(a, b, 1); }
static inline sr_real sr_fx_smul(sr_real a, sr_real b) { return SR_FX_MULR(a, b, 0); }

/* num / den rounded to nearest (ties away from zero); den = 0 saturates
 * by the sign of num. Out of line (real_fixed.c): a 64/32 division from
 * the hardware's 32-bit divide where the quotient fits in 32 bits. */
int64_t sr_fx_div64(int64_t num, int64_t den);
/* The same for a 32-bit den and a result that is saturated to 32 bits:
 * exact while |num / den| < 2^32, beyond the int32 range (of the sign of
 * the quotient) otherwise; never a 64-bit division. */
int64_t sr_fx_div_to32(int64_t num, int32_t den);
static inline sr_real sr_fx_div(sr_real a, sr_real b)
{
#if SR_FIXED_TRAP
    if (b == 0)
        __builtin_trap();
#endif
    return sr_fx_checked(sr_fx_div_to32((int64_t)a * SR_FX_ONE, b));
}
/* q[i] = sr_fx_div(a_i, den) for x, y, z: one reciprocal, three multiplies */
void sr_fx_div3(sr_real q[3], sr_real x, sr_real y, sr_real z, sr_real den);
static inline sr_real sr_fx_sdiv(sr_real a, sr_real b) { return sr_fx_saturate(sr_fx_div_to32((int64_t)a * SR_FX_ONE, b)); }
static inline sr_real sr_fx_from_int(int32_t i) { return sr_fx_checked((int64_t)i * SR_FX_ONE); }
/* a times a whole number i (|i| < 32768): sr_fx_mul(a, sr_fx_from_int(i))
 * to the bit (the product of a and i 2^16 is a whole number of steps, so
 * rounding it back is exact), without the rounding */
static inline sr_real sr_fx_mul_int(sr_real a, int32_t i) { return sr_fx_checked(sr_fx_lmul(a, i)); }

sr_real sr_fx_wsqrt(int64_t w);            /* w >= 0, Q32.32 -> Q16.16, rounded */
sr_real sr_fx_sqrt(sr_real a);
sr_real sr_fx_pow(sr_real base, sr_real e);
sr_real sr_fx_sin(sr_real a);
sr_real sr_fx_cos(sr_real a);

/* ---- the scalar interface of sr_real.h, in Q16.16 ----------------------- */
static inline sr_real sr_mul(sr_real a, sr_real b) { return sr_fx_mul(a, b); }
/* sr_mul inlined whatever the size heuristics say, for the few vector
 * helpers of the per-ray path (src/vec.h): the same bits */
static SR_HOT_INLINE sr_real sr_mul_hot(sr_real a, sr_real b)
{
#if SR_FX_MUL_H16
    return sr_fx_mulr_h16(a, b, 1);
#else
    return sr_fx_round16_sat_hot(sr_fx_lmul(a, b), 1);
#endif
}
static inline sr_real sr_smul(sr_real a, sr_real b) { return sr_fx_smul(a, b); }
static inline sr_real sr_div(sr_real a, sr_real b) { return sr_fx_div(a, b); }
static inline sr_real sr_sdiv(sr_real a, sr_real b) { return sr_fx_sdiv(a, b); }
static inline sr_real sr_from_int(int32_t i) { return sr_fx_from_int(i); }
static inline sr_real sr_mul_int(sr_real a, int32_t i) { return sr_fx_mul_int(a, i); }
static inline sr_real sr_sqrt(sr_real a) { return sr_fx_sqrt(a); }
static inline sr_real sr_pow(sr_real base, sr_real e) { return sr_fx_pow(base, e); }
static inline sr_real sr_sin(sr_real a) { return sr_fx_sin(a); }
static inline sr_real sr_cos(sr_real a) { return sr_fx_cos(a); }
static inline int32_t sr_floor_int(sr_real a) { return a >> SR_FX_FRAC_BITS; }
static inline sr_real sr_from_u32_unit(uint32_t h) { return (sr_real)(h >> (32 - SR_FX_FRAC_BITS)); }
static inline sr_real sr_abs(sr_real a) { return a < 0 ? (a == INT32_MIN ? INT32_MAX : -a) : a; }
static inline sr_real sr_from_q30(uint32_t q)
{
    return (sr_real)((q + (1u << (30 - SR_FX_FRAC_BITS - 1))) >> (30 - SR_FX_FRAC_BITS));
}

#if SR_FX_MUL_H16
/* inlined on ARMv6-M: a call costs a third of its four multiplies */
static SR_HOT_INLINE sr_wide sr_wmul(sr_real a, sr_real b) { return sr_fx_lmul(a, b); }
#else
static inline sr_wide sr_wmul(sr_real a, sr_real b) { return sr_fx_lmul(a, b); }
#endif
static inline sr_wide sr_wfrom(sr_real a) { return (int64_t)a * SR_FX_ONE; }
static inline sr_real sr_wto(sr_wide w) { return sr_fx_round16_sat(w, 1); }
static inline sr_real sr_wdiv(sr_wide num, sr_real den) { return sr_fx_saturate(sr_fx_div_to32(num, den)); }
static inline sr_real sr_wsqrt(sr_wide w) { return sr_fx_wsqrt(w); }

/* num / den for 0 <= num <= den, den > 0, any two Q32.32 values: a result in
 * [0, 1] that cannot overflow (ratios of distances, e.g. the fade). Both are
 * shifted right together until den < 2^46, so num * 2^16 fits in 64 bits
 * (2^(62 - SR_FX_FRAC_BITS) in general);
 * the bits dropped are below 2^-30 of den, far under one Q16.16 step. */
static inline sr_real sr_wratio(sr_wide num, sr_wide den)
{
    while (den >= ((int64_t)1 << (62 - SR_FX_FRAC_BITS))) {
        num >>= 1;
        den >>= 1;
    }
    if (den <= 0)
        return num > 0 ? SR_FX_ONE : 0;
    return (sr_real)sr_fx_div64(num * SR_FX_ONE, den);
}

/* An accumulator for a sum of many Q16.16 values (the focal-blur samples of
 * a pixel): the raw sum in 64 bits holds 2^32 terms of any value, and their
 * mean is in range again (between the smallest and the largest term). */
typedef int64_t sr_acc;
static inline sr_acc sr_acc_add(sr_acc acc, sr_real a) { return acc + a; }
static inline sr_real sr_acc_mean(sr_acc acc, int n) { return (sr_real)(acc / n); }

#endif
