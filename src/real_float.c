/* real_float.c - sqrt, pow, sin and cos for the float build, without libm.
 *
 * The core must link on bare metal with nothing but memcpy/memset, so it
 * brings its own transcendental functions. Where the target has a hardware
 * square root, the compiler builtin becomes one instruction (the Makefile
 * passes -fno-math-errno, so no errno path and no libm call is emitted).
 */
#include "scanray/sr_real.h"

#if !SR_FIXED

typedef union { float f; uint32_t u; } sr_f32_bits;

#ifndef SR_HW_SQRT
/* Newton on 1/sqrt(a) from the classic bit-level first guess; three steps
 * reach float precision, the last multiply gives sqrt(a). */
sr_real sr_sqrt(sr_real a)
{
    sr_f32_bits b;
    float x, half = a * 0.5f;
    int i;
    if (!(a > 0))
        return 0;
    b.f = a;
    b.u = 0x5f3759dfu - (b.u >> 1);
    x = b.f;
    for (i = 0; i < 3; i++)
        x = x * (1.5f - half * x * x);
    x = a * x;                      /* sqrt(a), nearly */
    return 0.5f * (x + a / x);      /* one Heron step rounds it off */
}
#endif

/* log2(x) for x > 0: split off the exponent, then a series of
 * atanh in s = (m-1)/(m+1), m in [sqrt(1/2), sqrt(2)). */
static float sr_log2f(float x)
{
    sr_f32_bits b;
    int e;
    float m, s, s2, r;
    b.f = x;
    e = (int)((b.u >> 23) & 0xffu) - 127;
    b.u = (b.u & 0x007fffffu) | 0x3f800000u;  /* m in [1, 2) */
    m = b.f;
    if (m > 1.41421356f) {
        m *= 0.5f;
        e += 1;
    }
    s = (m - 1.0f) / (m + 1.0f);
    s2 = s * s;
    /* ln(m) = 2 s (1 + s^2/3 + s^4/5 + ...), |s| < 0.172 */
    r = 2.0f * s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9)))));
    return (float)e + r * 1.44269504f;
}

/* 2^x: integer part into the exponent bits, fraction by a Taylor series
 * of e^(f ln 2) for f in [-0.5, 0.5]. */
static float sr_exp2f(float x)
{
    sr_f32_bits b;
    int i;
    float f, t, r;
    if (x > 127.0f)
        return 3.0e38f;
    if (x < -126.0f)
        return 0.0f;
    i = (int)(x < 0 ? x - 0.5f : x + 0.5f);
    f = (x - (float)i) * 0.693147181f;
    t = f;
    r = 1.0f + t;
    t *= f * 0.5f;   r += t;
    t *= f / 3.0f;   r += t;
    t *= f * 0.25f;  r += t;
    t *= f * 0.2f;   r += t;
    t *= f / 6.0f;   r += t;
    t *= f / 7.0f;   r += t;
    b.u = (uint32_t)(i + 127) << 23;
    return r * b.f;
}

sr_real sr_pow(sr_real base, sr_real e)
{
    int n;
    if (e == 0)
        return 1;
    if (!(base > 0))
        return 0;
    if (base == 1)
        return 1;
    /* Small integer exponents (brilliance 2, roughness 0.25 ...) by
     * repeated squaring: each squaring doubles the relative error, so only
     * up to 2^3; larger ones (phong_size 40) go through exp2/log2, whose
     * error does not grow with the exponent. The range check comes first:
     * converting a float beyond int to int is undefined. */
    if (!(e >= -1024 && e <= 1024))
        return sr_exp2f(e * sr_log2f(base));
    n = (int)e;
    if ((float)n == e && n > 0 && n <= 8) {
        float r = 1.0f, p = base;
        while (n) {
            if (n & 1)
                r *= p;
            p *= p;
            n >>= 1;
        }
        return r;
    }
    return sr_exp2f(e * sr_log2f(base));
}

/* sin on [-pi/4, pi/4] and cos likewise: Taylor to x^9 / x^8, error < 1e-7. */
static float sr_sin_kernel(float x)
{
    float x2 = x * x;
    return x * (1.0f - x2 / 6 * (1.0f - x2 / 20 * (1.0f - x2 / 42 * (1.0f - x2 / 72))));
}
static float sr_cos_kernel(float x)
{
    float x2 = x * x;
    return 1.0f - x2 / 2 * (1.0f - x2 / 12 * (1.0f - x2 / 30 * (1.0f - x2 / 56)));
}

sr_real sr_sin(sr_real a)
{
    /* reduce to quadrant q and r in [-pi/4, pi/4] */
    float q = a * 0.636619772f;            /* 2/pi */
    int k = (int)(q < 0 ? q - 0.5f : q + 0.5f);
    float r = a - (float)k * 1.57079633f;
    switch (k & 3) {
    case 0: return sr_sin_kernel(r);
    case 1: return sr_cos_kernel(r);
    case 2: return -sr_sin_kernel(r);
    default: return -sr_cos_kernel(r);
    }
}

sr_real sr_cos(sr_real a)
{
    return sr_sin(a + 1.57079633f);
}

#endif

#if !SR_FIXED
#include "real.h"

int sr_real_op_lossy(char op, sr_real a, sr_real b)
{
    (void)op;
    (void)a;
    (void)b;
    return 0;                         /* float keeps its relative precision */
}

int sr_real_op_within(char op, sr_real a, sr_real b, sr_real limit, sr_real *out)
{
    sr_real r;
    switch (op) {
    case '+': r = a + b; break;
    case '-': r = a - b; break;
    case '*': r = a * b; break;
    default: r = a / b; break;
    }
    if (!(r <= limit && r >= -limit))
        return -1;
    *out = r;
    return 0;
}

/* mant * 10^exp10 in double, from exact powers of ten (10^0..10^22 are exact
 * doubles), then rounded once more to float. Only range matters here: the
 * double step keeps the float result within half an ulp but for rare
 * double-rounding ties. */
int sr_real_from_decimal(uint64_t mant, int32_t exp10, sr_real *out)
{
    static const double pow10[23] = {
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
    };
    double v = (double)mant;
    if (mant == 0) {
        *out = 0;
        return 0;
    }
    if (exp10 > 60)
        return -1;
    if (exp10 < -80) {
        *out = 0;
        return 0;
    }
    while (exp10 > 22) {
        v *= 1e22;
        exp10 -= 22;
    }
    while (exp10 < -22) {
        v /= 1e22;
        exp10 += 22;
    }
    v = exp10 >= 0 ? v * pow10[exp10] : v / pow10[-exp10];
    if (v > 1.0e30)          /* well inside float; larger means a broken scene */
        return -1;
    *out = (sr_real)v;
    return 0;
}
#endif
