/* real_fixed.c - sqrt, pow, sin, cos and decimal conversion in Q16.16,
 * integer arithmetic only: the same bits on every architecture. */
#include "scanray/sr_real.h"

#if SR_FIXED
#include "real.h"
#include "fixed_arith.h"
#include "fixed_native.h"

#define SR_FX_HALF_PI SR_R(1.5707963267948966)   /* 102944 in Q16.16 */

/* round(sqrt(w)) of a Q32.32 value, a Q16.16 root: w is shifted left by
 * an even 2m bits into [2^60, 2^62), where t = floor(sqrt(w 4^m)) is exact
 * (fixed_arith.h); then floor(sqrt(w)) = floor(t / 2^m) and
 * floor(2 sqrt(w)) = floor(t / 2^(m-1)), and round(sqrt(w)) is
 * (floor(2 sqrt(w)) + 1) / 2: the nearest root, ties (never reached by an
 * integer w) up. With m = 0 the remainder w - t^2 decides instead. */
sr_real sr_fx_wsqrt(int64_t w)
{
    uint64_t v = (uint64_t)w;
    uint32_t t;
    int m;
    if (w <= 0)
        return 0;
    if (v >> 62)                          /* sqrt >= 2^31: beyond Q16.16 */
        return INT32_MAX;
#if SR_FX_NATIVE
    t = sr_fxn_sqrt_round(v);             /* x86-64, AArch64: the same root */
    return t > (uint32_t)INT32_MAX ? INT32_MAX : (sr_real)t;
#endif
    m = (__builtin_clzll(v) - 2) >> 1;
    t = sr_fxa_isqrt_norm(v << (2 * m));
    if (m == 0)
        t += v - sr_fxa_umul(t, t) > t;   /* round up past t + 1/2 */
    else
        t = ((t >> (m - 1)) + 1) >> 1;
    return t > (uint32_t)INT32_MAX ? INT32_MAX : (sr_real)t;
}

/* n / d rounded to nearest (ties up) for n < d 2^32: one 32-bit divide
 * when n < 2^32, else the 64/32 one. A Q16.16 num (a 2^16) over a whole
 * number (b = k 2^16) drops the 16 zero bits of both first: the same
 * quotient, the remainder and d scaled alike, so the rounding is too. */
static uint64_t sr_fx_udiv_round(uint64_t n, uint32_t d)
{
    uint32_t q, r;
    if (((uint32_t)n & 0xFFFFu) == 0 && (d & 0xFFFFu) == 0) {
        n >>= 16;
        d >>= 16;
    }
    if ((n >> 32) == 0) {
        q = (uint32_t)n / d;
        r = (uint32_t)n - q * d;
    } else {
        q = sr_fxa_udiv64_32(n, d, &r);
    }
    return (uint64_t)q + (r >= d - r);    /* 2r >= d, without overflow */
}

/* a / b rounded to nearest, ties away from zero, from the magnitudes: the
 * 64/32 division when |den| < 2^32 and the quotient fits in 32 bits (every
 * Q16.16 division of a representable result), the 64/64 one otherwise. */
int64_t sr_fx_div64(int64_t num, int64_t den)
{
    uint64_t n, d, q, r;
    if (den == 0)
        return num > 0 ? INT64_MAX / 4 : num < 0 ? -INT64_MAX / 4 : 0;
    n = num < 0 ? 0 - (uint64_t)num : (uint64_t)num;
    d = den < 0 ? 0 - (uint64_t)den : (uint64_t)den;
    if ((d >> 32) == 0 && (n >> 32) < d) {
        q = sr_fx_udiv_round(n, (uint32_t)d);
    } else {
        q = n / d;
        r = n - q * d;
        q += r >= d - r;
    }
    return (num < 0) != (den < 0) ? -(int64_t)q : (int64_t)q;
}

int64_t sr_fx_div_to32(int64_t num, int32_t den)
{
    uint64_t n;
    uint32_t d;
    int64_t q;
    if (den == 0)
        return num > 0 ? INT64_MAX / 4 : num < 0 ? -INT64_MAX / 4 : 0;
    n = num < 0 ? 0 - (uint64_t)num : (uint64_t)num;
    d = den < 0 ? 0u - (uint32_t)den : (uint32_t)den;
    /* a quotient of 2^32 or more saturates whatever its value */
    q = (n >> 32) < d ? (int64_t)sr_fx_udiv_round(n, d) : (int64_t)1 << 32;
    return (num < 0) != (den < 0) ? -q : q;
}

/* |a| / d rounded half away from zero, saturated to the sign's int32 range
 * (sr_fx_div's bits), from v = floor((2^64 - 1) / dn) - 2^32, dn = d 2^sh
 * normalised (Moller and Granlund, "Improved division by invariant
 * integers", 2011, algorithm 4): the quotient estimate from v u1 + (u1, u0)
 * is at most one too small or too large and the two adjustments make it
 * floor(N / dn) with the remainder exactly. */
static sr_real sr_fx_div_by_recip(uint32_t m, int neg, uint32_t d, uint32_t dn, int sh, uint32_t v)
{
    uint32_t u1, u0, q1, q0, r, rb, lim;
    int k = SR_FX_FRAC_BITS + sh;             /* 16 .. 47 */
    uint64_t p;
    /* |q| <= lim: the int32 range of the sign (-2^31 is exact) */
    lim = neg ? 0x80000000u : 0x7FFFFFFFu;
    if ((m >> (32 - SR_FX_FRAC_BITS)) >= d) {
        q1 = 0xFFFFFFFFu;                     /* the quotient is 2^32 or more: */
        rb = 1;                               /* saturates (or traps) below */
    } else {
        uint64_t nn = (uint64_t)m << k;       /* N = m 2^16 normalised: < dn 2^32 */
        u1 = (uint32_t)(nn >> 32);
        u0 = (uint32_t)nn;
        p = sr_fxa_umul(v, u1) + nn;          /* mod 2^64 */
        q1 = (uint32_t)(p >> 32) + 1u;
        q0 = (uint32_t)p;
        r = u0 - q1 * dn;
        if (r > q0) {
            q1--;
            r += dn;
        }
        if (r >= dn) {
            q1++;
            r -= dn;
        }
        r >>= sh;
        rb = r >= d - r;                      /* round half away from zero */
    }
    if (q1 > lim - rb) {                      /* |q| = q1 + rb beyond the range */
#if SR_FIXED_TRAP
        __builtin_trap();
#endif
        return neg ? INT32_MIN : INT32_MAX;
    }
    q1 += rb;
    return neg ? (sr_real)(0u - q1) : (sr_real)q1;
}

/* q[i] = sr_fx_div(a[i], den) for three numerators over one den (a vector
 * over its length). The common case, |a| <= 2 |den| < 2^32 (a unit vector
 * and its rounding; every normalisation), takes the quotient
 * Q = floor(|a| 2^16 / d), d = |den|, from V = sr_fxa_recip63_div(d 2^sh)
 * (just below 2^63 / (d 2^sh), sh = clz(d) >= 1): with mm = |a| 2^(sh-1)
 * (< 2^32), mm V / 2^46 is |a| 2^16 / d times (1 - 2^-28) at worst, less
 * than Q's bound 2^17 times 2^-28 under it, so its floor is Q or Q - 1.
 * The remainder |a| 2^16 - Q d is then below 2d < 2^32: exact in 32-bit
 * words, one step corrects the estimate and the rounding follows, as
 * sr_fx_div's. Q + 1 <= 2^17 + 1 never saturates. Other quotients (a long
 * numerator, den = -2^31) go through the exact reciprocal of
 * sr_fx_div_by_recip. */
void sr_fx_div3(sr_real q[3], sr_real x, sr_real y, sr_real z, sr_real den)
{
    const sr_real a[3] = { x, y, z };
    uint32_t d, dn, v = 0, rr, vfast = 0;
    int sh, i, have_v = 0;
    if (den == 0) {
        for (i = 0; i < 3; i++)
            q[i] = sr_fx_div(a[i], den);
        return;
    }
#if SR_FX_NATIVE
    sr_fxn_div3(q, a, den);               /* x86-64, AArch64: the same bits */
    return;
#endif
    d = den < 0 ? 0u - (uint32_t)den : (uint32_t)den;
    sh = SR_FXA_CLZ32(d);
    dn = d << sh;
    if (sh >= 1)
        vfast = sr_fxa_recip63_div(dn);
    for (i = 0; i < 3; i++) {
        uint32_t m = a[i] < 0 ? 0u - (uint32_t)a[i] : (uint32_t)a[i];
        int neg = (a[i] < 0) != (den < 0);
        if (sh >= 1 && m <= 2u * d) {
            uint32_t qe = (uint32_t)(sr_fxa_umul(m << (sh - 1), vfast) >> (62 - SR_FX_FRAC_BITS));
            uint32_t r = (m << SR_FX_FRAC_BITS) - qe * d;   /* mod 2^32: < 2d */
            if (r >= d) {
                qe++;
                r -= d;
            }
            qe += r >= d - r;                 /* round half away from zero */
            q[i] = neg ? (sr_real)(0u - qe) : (sr_real)qe;
            continue;
        }
        if (!have_v) {
            v = sr_fxa_udiv64_32(((uint64_t)~dn << 32) | 0xFFFFFFFFu, dn, &rr);
            have_v = 1;
        }
        q[i] = sr_fx_div_by_recip(m, neg, d, dn, sh, v);
    }
}

sr_real sr_fx_sqrt(sr_real a)
{
    return a <= 0 ? 0 : sr_fx_wsqrt((int64_t)a * SR_FX_ONE);
}

/* log2(x) in Q16.16 for x > 0: the exponent from the top bit, then 16
 * fraction bits by repeated squaring of the mantissa in Q2.30. */
static int32_t sr_fx_log2(sr_real x)
{
    int m = 30, i;
    int32_t result;
    uint64_t y;
    while (!((uint32_t)x >> m))
        m--;
    result = (int32_t)(m - SR_FX_FRAC_BITS) * SR_FX_ONE;
    /* y = x / 2^m in [1, 2) as Q2.30 */
    y = m >= 30 ? (uint64_t)(uint32_t)x : (uint64_t)(uint32_t)x << (30 - m);
    for (i = SR_FX_FRAC_BITS - 1; i >= 0; i--) {
        y = sr_fxa_umul((uint32_t)y, (uint32_t)y) >> 30;   /* y < 2^31 */
        if (y >= ((uint64_t)2 << 30)) {
            y >>= 1;
            result += (int32_t)1 << i;
        }
    }
    return result;
}

/* 2^(2^-k) for k = 1..16 in Q2.30: one per fraction bit */
#if SR_FX_FRAC_BITS > 16
#error "sr_exp2_frac holds 16 fraction bits"
#endif
static const uint32_t sr_exp2_frac[16] = {
    1518500250u, 1276901417u, 1170923762u, 1121280436u, 1097253708u, 1085434106u,
    1079572136u, 1076653033u, 1075196443u, 1074468888u, 1074105294u, 1073923544u,
    1073832680u, 1073787251u, 1073764537u, 1073753181u
};

/* 2^z for z in Q16.16: the integer part shifts, each fraction bit k
 * multiplies by 2^(2^-k). */
static sr_real sr_fx_exp2(int32_t z)
{
    int32_t n = z >> SR_FX_FRAC_BITS;  /* floor */
    uint32_t f = (uint32_t)z & (uint32_t)(SR_FX_ONE - 1);
    uint64_t r = (uint64_t)1 << 30;    /* Q2.30 */
    int k;
    if (n >= 31 - SR_FX_FRAC_BITS)     /* 2^n reaches the format's limit */
        return INT32_MAX;
    if (n < -(SR_FX_FRAC_BITS + 1))    /* below half a step */
        return 0;
    for (k = 0; k < SR_FX_FRAC_BITS; k++)
        if (f & ((uint32_t)SR_FX_HALF >> k))
            r = sr_fxa_umul((uint32_t)r, sr_exp2_frac[k]) >> 30;   /* r < 2^31 */
    /* r in [1, 2) Q2.30 -> Q16.16, times 2^n */
    if (n + SR_FX_FRAC_BITS - 30 >= 0)
        r <<= (n + SR_FX_FRAC_BITS - 30);
    else
        r = (r + ((uint64_t)1 << (30 - SR_FX_FRAC_BITS - n - 1))) >> (30 - SR_FX_FRAC_BITS - n);
    return r > (uint64_t)INT32_MAX ? INT32_MAX : (sr_real)r;
}

sr_real sr_fx_pow(sr_real base, sr_real e)
{
    int64_t z;
    int32_t n;
    if (e == 0)
        return SR_FX_ONE;
    if (base <= 0)
        return 0;
    if (base == SR_FX_ONE)
        return SR_FX_ONE;
    /* small integer exponents by repeated squaring (phong_size 40 ...) */
    n = e >> SR_FX_FRAC_BITS;
    if ((e & (SR_FX_ONE - 1)) == 0 && n > 0 && n <= 1024) {
        int64_t r = SR_FX_ONE, p = base;
        while (n) {
            if (n & 1)
                r = sr_fx_saturate(sr_fx_round16(sr_fx_lmul((int32_t)r, (int32_t)p)));
            n >>= 1;
            if (n)
                p = sr_fx_saturate(sr_fx_round16(sr_fx_lmul((int32_t)p, (int32_t)p)));
        }
        return (sr_real)r;
    }
    z = sr_fx_round16(sr_fx_lmul(sr_fx_log2(base), e));
    if (z > 32 * SR_FX_ONE)
        return INT32_MAX;
    if (z < -32 * SR_FX_ONE)
        return 0;
    return sr_fx_exp2((int32_t)z);
}

/* sin on [-pi/4, pi/4] by its Taylor series to x^9 in Q16.16 */
static sr_real sr_fx_sin_kernel(sr_real x)
{
    sr_real x2 = sr_mul(x, x);
    sr_real t = SR_FX_ONE - sr_mul(x2, SR_R(1.0 / 72));
    t = SR_FX_ONE - sr_mul(sr_mul(x2, SR_R(1.0 / 42)), t);
    t = SR_FX_ONE - sr_mul(sr_mul(x2, SR_R(1.0 / 20)), t);
    t = SR_FX_ONE - sr_mul(sr_mul(x2, SR_R(1.0 / 6)), t);
    return sr_mul(x, t);
}
static sr_real sr_fx_cos_kernel(sr_real x)
{
    sr_real x2 = sr_mul(x, x);
    sr_real t = SR_FX_ONE - sr_mul(x2, SR_R(1.0 / 56));
    t = SR_FX_ONE - sr_mul(sr_mul(x2, SR_R(1.0 / 30)), t);
    t = SR_FX_ONE - sr_mul(sr_mul(x2, SR_R(1.0 / 12)), t);
    return SR_FX_ONE - sr_mul(x2 / 2, t);
}

sr_real sr_fx_sin(sr_real a)
{
    /* k = round(a / (pi/2)); r = a - k pi/2 with pi/2 in Q(32 - F).(2F),
     * F = SR_FX_FRAC_BITS (Q32.32 for Q16.16): pi/2 * 2^(2F), rounded, from
     * pi/2 * 2^62 in integers (a double is a 32-bit float on AVR: too few
     * bits for pi/2 * 2^32) */
    const int64_t half_pi_q62 = INT64_C(7244019458077122842);
    const int64_t half_pi_q32 = (half_pi_q62 + ((int64_t)1 << (61 - 2 * SR_FX_FRAC_BITS)))
                                >> (62 - 2 * SR_FX_FRAC_BITS);
    int64_t k = sr_fx_div64(a, SR_FX_HALF_PI);
    int64_t r = ((int64_t)a * SR_FX_ONE - k * half_pi_q32) / SR_FX_ONE;
    sr_real x = (sr_real)r;
    switch ((int)(k & 3)) {
    case 0: return sr_fx_sin_kernel(x);
    case 1: return sr_fx_cos_kernel(x);
    case 2: return -sr_fx_sin_kernel(x);
    default: return -sr_fx_cos_kernel(x);
    }
}

sr_real sr_fx_cos(sr_real a)
{
    return sr_fx_sin(sr_fx_saturate((int64_t)a + SR_FX_HALF_PI));
}

int sr_real_op_within(char op, sr_real a, sr_real b, sr_real limit, sr_real *out)
{
    int64_t r;
    switch (op) {
    case '+': r = (int64_t)a + b; break;
    case '-': r = (int64_t)a - b; break;
    case '*': r = sr_fx_round16((int64_t)a * b); break;
    default: r = sr_fx_div64((int64_t)a * SR_FX_ONE, b); break;
    }
    if (r > limit || r < -(int64_t)limit)
        return -1;
    *out = (sr_real)r;
    return 0;
}

int sr_real_op_lossy(char op, sr_real a, sr_real b)
{
    int64_t num, den;
    if (op == '*') {
        num = (int64_t)a * b;
        den = SR_FX_ONE;
    } else if (op == '/' && b != 0) {
        num = (int64_t)a * SR_FX_ONE;
        den = b;
    } else {
        return 0;
    }
    if (num % den == 0)
        return 0;                     /* exact */
    num = num / den;                  /* |result| in steps, truncated */
    return num < SR_FX_SMALL && num > -SR_FX_SMALL;
}

/* mant * 10^exp10 to Q16.16, rounded to nearest, in integers only: exact
 * and the same on every architecture. -1 when |value| >= 32768. */
int sr_real_from_decimal(uint64_t mant, int32_t exp10, sr_real *out)
{
    static const uint64_t pow10[19] = {
        1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull,
        100000000ull, 1000000000ull, 10000000000ull, 100000000000ull,
        1000000000000ull, 10000000000000ull, 100000000000000ull,
        1000000000000000ull, 10000000000000000ull, 100000000000000000ull,
        1000000000000000000ull
    };
    uint64_t q, r, p, frac = 0;
    int i, k;
    if (mant == 0) {
        *out = 0;
        return 0;
    }
    if (exp10 >= 0) {
        if (exp10 > 4)              /* 10^5 is beyond the integer range */
            return -1;
        q = mant;
        for (i = 0; i < exp10; i++) {
            if (q >= SR_FX_INT_LIMIT)
                return -1;
            q *= 10u;
        }
        if (q >= SR_FX_INT_LIMIT)
            return -1;
        *out = (sr_real)(q << SR_FX_FRAC_BITS);
        return 0;
    }
    k = -exp10;
    /* more than 18 fraction digits: they cannot move a value across the
     * rounding point of 16 fraction bits unless it sits exactly on it */
    while (k > 18) {
        mant /= 10u;
        k--;
    }
    p = pow10[k];
    q = mant / p;
    r = mant % p;
    if (q >= SR_FX_INT_LIMIT)
        return -1;
    /* the fraction bits by long division of r / p (r < p < 2^60) */
    for (i = 0; i < SR_FX_FRAC_BITS; i++) {
        r <<= 1;
        frac <<= 1;
        if (r >= p) {
            r -= p;
            frac |= 1u;
        }
    }
    /* round half up on the 17th bit */
    r <<= 1;
    if (r >= p)
        frac++;
    q = (q << SR_FX_FRAC_BITS) + frac;
    if (q > (uint64_t)INT32_MAX)
        return -1;
    *out = (sr_real)q;
    return 0;
}

#endif
