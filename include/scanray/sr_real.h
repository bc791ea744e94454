/* sr_real.h - the scalar type of the core and its operations, one interface
 * for float and fixed point (selected by SR_FIXED in sr_config.h).
 *
 * Code in src/ writes arithmetic only through this header: + - and
 * comparisons are native on both representations, and so are multiplying or
 * dividing by a plain int; everything else goes through sr_mul, sr_div,
 * sr_sqrt, ... Literals are written SR_R(1.5). The float build is compiled
 * with -Wdouble-promotion, the fixed build with -Wfloat-conversion, so a
 * stray double constant fails the build instead of going unnoticed.
 */
#ifndef SR_REAL_H
#define SR_REAL_H

#include <stdint.h>
#include "sr_config.h"

/* For the few functions on the shadow-ray path (run ~10^8 times a frame)
 * whose inlining must not depend on the compiler's size heuristics. */
#if defined(__GNUC__)
#define SR_HOT_INLINE inline __attribute__((always_inline))
#else
#define SR_HOT_INLINE inline
#endif

#if SR_FIXED
#include "sr_fixed.h"
#else

typedef float sr_real;

#define SR_R(x)          ((sr_real)(x))
#define SR_REAL_MAX      SR_R(3.0e38)
#define SR_REAL_EPS      SR_R(1.1920929e-7)   /* FLT_EPSILON */
#define SR_REAL_NAME     "float"

static inline sr_real sr_mul(sr_real a, sr_real b) { return a * b; }
static inline sr_real sr_mul_hot(sr_real a, sr_real b) { return a * b; }
static inline sr_real sr_div(sr_real a, sr_real b) { return a / b; }
static inline sr_real sr_from_int(int32_t i)       { return (sr_real)i; }
/* sr_mul(a, sr_from_int(i)), |i| < 32768 (exact in fixed point: no rounding) */
static inline sr_real sr_mul_int(sr_real a, int32_t i) { return a * (sr_real)i; }
/* Round toward negative infinity. */
static inline int32_t sr_floor_int(sr_real a)
{
    int32_t i = (int32_t)a;
    return (a < (sr_real)i) ? i - 1 : i;
}
/* A uniform value in [0, 1) from the top 24 bits of a 32-bit hash. */
static inline sr_real sr_from_u32_unit(uint32_t h)
{
    return (sr_real)(h >> 8) * SR_R(5.9604645e-8); /* 2^-24 */
}
static inline sr_real sr_abs(sr_real a) { return a < 0 ? -a : a; }
/* Saturating forms: the same as the plain ones in float (IEEE saturates to
 * infinity by itself); in fixed point they clamp instead of trapping. */
static inline sr_real sr_smul(sr_real a, sr_real b) { return a * b; }
static inline sr_real sr_sdiv(sr_real a, sr_real b) { return a / b; }

/* Wide intermediates: a product of two scalars kept at full precision
 * (squared lengths, discriminants). float here; Q32.32 in fixed point. */
typedef float sr_wide;
static inline sr_wide sr_wmul(sr_real a, sr_real b) { return a * b; }
static inline sr_wide sr_wfrom(sr_real a) { return a; }
static inline sr_real sr_wto(sr_wide w) { return w; }
static inline sr_real sr_wdiv(sr_wide num, sr_real den) { return num / den; }
/* num / den for 0 <= num <= den (see sr_fixed.h) */
static inline sr_real sr_wratio(sr_wide num, sr_wide den) { return den > 0 ? num / den : (num > 0 ? 1 : 0); }

/* A sum of many values and its mean (the focal-blur samples of a pixel). */
typedef float sr_acc;
static inline sr_acc sr_acc_add(sr_acc acc, sr_real a) { return acc + a; }
static inline sr_real sr_acc_mean(sr_acc acc, int n) { return acc / (sr_real)n; }

/* A fraction q / 2^30, q <= 2^30 (area-light weights). */
static inline sr_real sr_from_q30(uint32_t q)
{
    return (sr_real)q * SR_R(9.3132257e-10);   /* 2^-30 */
}

/* sqrt; of a negative or NaN, 0. One instruction where the FPU has it
 * (the Makefile passes -fno-math-errno, so no libm call is emitted). */
#if defined(__SSE__) || defined(__aarch64__) || (defined(__ARM_FP) && (__ARM_FP & 4))
#define SR_HW_SQRT 1
static inline sr_real sr_sqrt(sr_real a) { return a > 0 ? __builtin_sqrtf(a) : 0; }
#else
sr_real sr_sqrt(sr_real a);
#endif
sr_real sr_pow(sr_real base, sr_real e);    /* base >= 0; pow(0, e>0) = 0 */
sr_real sr_sin(sr_real a);
sr_real sr_cos(sr_real a);

#endif /* SR_FIXED */

#if !SR_FIXED
static inline sr_real sr_wsqrt(sr_wide w) { return sr_sqrt(w); }
#endif

static inline sr_real sr_min(sr_real a, sr_real b) { return a < b ? a : b; }
static inline sr_real sr_max(sr_real a, sr_real b) { return a > b ? a : b; }
static inline sr_real sr_clamp01(sr_real a)
{
    return a < 0 ? SR_R(0) : (a > SR_R(1) ? SR_R(1) : a);
}

#define SR_PI SR_R(3.14159265358979)

#endif
