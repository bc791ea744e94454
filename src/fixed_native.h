/* fixed_native.h - fixed point only, on 64-bit hosts with a hardware FPU
 * (x86-64, AArch64): Q16.16's square root and division from the FPU's
 * double square root and divide, each corrected in integers, so they
 * return exactly the bits of the portable forms (real_fixed.c,
 * fixed_arith.h) that every other target runs:
 *
 *   sr_fxn_sqrt_round  round(sqrt(x)) for 0 < x < 2^62
 *   sr_fxn_udiv_round  n / d rounded half up, n < 2^53
 *
 * IEEE 754 makes sqrt and / correctly rounded, and the conversions of
 * integers below 2^53 exact, on both architectures (SSE2, AArch64 FP), so
 * the estimate is a pure function of the inputs; the integer check after
 * it turns "within one" into "exact", whatever the estimate was. Where the
 * portable forms cost two or three chained integer divisions with
 * data-dependent branches, these are one FPU operation and a few compares.
 * SR_FX_NATIVE=0 (e.g. in SR_CONFIG_FLAGS) forces the portable forms on
 * such a host too. Private to the core. */
#ifndef SR_FIXED_NATIVE_H
#define SR_FIXED_NATIVE_H

#include <stdint.h>
#include "scanray/sr_real.h"

#ifndef SR_FX_NATIVE
#if (defined(__x86_64__) && defined(__SSE2_MATH__)) || (defined(__aarch64__) && defined(__ARM_FP))
#define SR_FX_NATIVE 1
#else
#define SR_FX_NATIVE 0
#endif
#endif

#if SR_FX_NATIVE

/* round(sqrt(x)) for 0 < x < 2^62 (ties cannot occur for a whole x), the
 * root R <= 2^31: the one with R^2 - R < x <= R^2 + R. (double)x is within
 * 2^-53 of x (relative) and the double root within 2^-53 of that one's,
 * so sqrt(x) + 1/2 is found within 2^-21, and its integer part E is R or
 * one either side of it (near a half-way point). E^2 - E >= x says E is
 * one too large, E^2 + E < x one too small; one product serves both, so
 * the correction is a single multiply after the root. */
static inline uint32_t sr_fxn_sqrt_round(uint64_t x)
{
    int64_t e = (int64_t)(__builtin_sqrt((double)(int64_t)x) + 0.5);
    uint64_t ee = (uint64_t)e * (uint64_t)e;
    return (uint32_t)(e - (ee - (uint64_t)e >= x) + (ee + (uint64_t)e < x));
}

/* n / d rounded to nearest, ties up (2r >= d), for n < 2^53 and d >= 1:
 * both are exact doubles and their quotient is correctly rounded, so it
 * is at least floor(n / d) (a whole number, representable) and at most
 * floor(n / d) + 1 (when n / d lies within half an ulp below the next
 * whole number); the remainder's sign decides. */
static inline uint64_t sr_fxn_udiv_round(uint64_t n, uint32_t d)
{
    uint64_t q = (uint64_t)((double)(int64_t)n / (double)d);
    int64_t r = (int64_t)(n - q * d);
    uint64_t low = r < 0;                 /* q was floor + 1 */
    q -= low;
    r += (int64_t)(d & (0 - low));
    return q + ((uint64_t)r >= d - (uint64_t)r);
}

/* sr_fx_div3 for den != 0: q[i] = sr_fx_div(a[i], den), each magnitude
 * |a| 2^16 / |den| (< 2^48) rounded half away from zero, then checked
 * against the int32 range of its sign (-2^31 is exact). The three divides
 * are independent, so the FPU overlaps them. */
static inline void sr_fxn_div3(sr_real q[3], const sr_real a[3], sr_real den)
{
    uint32_t d = den < 0 ? 0u - (uint32_t)den : (uint32_t)den;
    int i;
    for (i = 0; i < 3; i++) {
        uint32_t m = a[i] < 0 ? 0u - (uint32_t)a[i] : (uint32_t)a[i];
        int neg = (a[i] < 0) != (den < 0);
        uint64_t lim = neg ? 0x80000000u : 0x7FFFFFFFu;
        uint64_t qm = sr_fxn_udiv_round((uint64_t)m << SR_FX_FRAC_BITS, d);
        if (qm > lim) {
#if SR_FIXED_TRAP
            __builtin_trap();
#endif
            q[i] = neg ? INT32_MIN : INT32_MAX;
        } else {
            q[i] = neg ? (sr_real)(0u - (uint32_t)qm) : (sr_real)qm;
        }
    }
}

#endif
#endif
