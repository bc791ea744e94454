/* blur.c - POV-Ray's adaptive stop of a pixel's focal-blur samples.
 *
 * POV-Ray 3.7 (TracePixel::TraceRayWithFocalBlur) takes a pixel's samples
 * in batches: 7, 6, 6, 4, 4, 4, 4, 2 for blur_samples >= 37 (its hex grids;
 * 7, 6, 6 for >= 19; 7 for >= 7), then 4 at a time. After each batch, with
 * n samples so far and S1, S2 the per-channel sums of the colours and of
 * their squares, it estimates the variance of the mean
 *     V = (S2/n - (S1/n)^2) / n
 * and stops once n >= the blur_samples minimum and every channel has
 * |V| < T(n), where
 *     T(n) = variance * chi2inv(n) / chi2inv(blur_samples - 1)
 * and chi2inv(k) is the chi-square quantile with k degrees of freedom
 * whose upper tail is `confidence` (POV-Ray's chdtri(k, confidence)).
 * variance 0 never stops early.
 *
 * scanray makes the same test on its own samples, in integers:
 *     V < T(n)  <=>  D = n S2 - S1^2 < T(n) n^3
 * with the colours quantised to 2^-12 (the sums' bounds are in blur.h), so
 * the decision is exact and the same on every architecture. chi2inv is the
 * Wilson-Hilferty approximation k (1 - 2/(9k) + z sqrt(2/(9k)))^3 with z
 * the normal quantile of 1 - confidence (Abramowitz-Stegun 26.2.23): within
 * 0.5% of the exact quantile for k >= 4, and tests only happen from n = 4
 * (the first batch) with n < blur_samples, so k >= 4 on both sides.
 * In fixed point `variance` is read in Q16.16 like every number (1/10000
 * becomes 7/65536, 7% more), so the fixed build may stop a pixel a batch
 * earlier than the float one: deterministic all the same (dof_near at
 * 320x240: 11.18 vs 11.24 rays a pixel, fixed vs float 65.6 dB).
 */
#include "blur.h"

#define SR_BLUR_Q_SHIFT 12                 /* colours in 2^-12 */
#define SR_BLUR_Q_LIMIT 16                 /* ... clamped to [-16, 16] */
#define SR_BLUR_BOUND_CAP ((uint64_t)1 << 62)   /* above any D (< 2^60) */

/* ln p for 0 < p <= 1: p = m 2^-e with m in [1/2, 1), then
 * ln m = 2 atanh(s), s = (m - 1)/(m + 1) in [-1/3, 0): five odd terms
 * (the next is below 6e-7). */
static sr_real sr_blur_ln(sr_real p)
{
    sr_real m = p, s, s2, sum;
    int e = 0;
    if (!(p > 0))
        return SR_R(-20);
    while (m < SR_R(0.5) && e < 64) {  /* p >= 2^-16 in fixed, 2^-126 in float: bounded */
        m = m * 2;
        e++;
    }
    s = sr_div(m - SR_R(1), m + SR_R(1));
    s2 = sr_mul(s, s);
    sum = SR_R(1) / 9;
    sum = SR_R(1) / 7 + sr_mul(s2, sum);
    sum = SR_R(1) / 5 + sr_mul(s2, sum);
    sum = SR_R(1) / 3 + sr_mul(s2, sum);
    sum = SR_R(1) + sr_mul(s2, sum);
    return 2 * sr_mul(s, sum) - SR_R(0.69314718) * e;
}

/* The upper-tail normal quantile for 0 < q <= 1/2 (error < 4.5e-4). */
static sr_real sr_blur_normal_upper(sr_real q)
{
    sr_real t = sr_sqrt(-2 * sr_blur_ln(q));
    sr_real num = SR_R(2.515517) + sr_mul(t, SR_R(0.802853) + sr_mul(t, SR_R(0.010328)));
    sr_real den = SR_R(1) + sr_mul(t, SR_R(1.432788) + sr_mul(t, SR_R(0.189269) + sr_mul(t, SR_R(0.001308))));
    return t - sr_div(num, den);
}

/* chi2inv(k) from z (Wilson-Hilferty); 0 where the cube's base is negative */
static sr_real sr_blur_chi2inv(int k, sr_real z)
{
    /* 2/(9k) as (2/9)/k: 9k leaves Q16.16's integer range from k = 3641 */
    sr_real u = sr_div(SR_R(2.0 / 9.0), sr_from_int(k));
    sr_real b = SR_R(1) - u + sr_mul(z, sr_sqrt(u));
    if (b <= 0)
        return SR_R(0);
    return sr_mul(b, sr_mul(b, b)) * k;
}

void sr_blur_prepare(sr_camera *cam)
{
    /* the quantile's lower tail is p = 1 - confidence */
    sr_real p = SR_R(1) - cam->confidence;
    cam->blur_z = p <= SR_R(0.5) ? -sr_blur_normal_upper(p) : sr_blur_normal_upper(cam->confidence);
    cam->blur_chi_last = cam->blur_samples > 1 ? sr_blur_chi2inv(cam->blur_samples - 1, cam->blur_z) : 0;
}

int sr_blur_batch(const sr_camera *cam, int level)
{
    static const unsigned char hex37[8] = { 7, 6, 6, 4, 4, 4, 4, 2 };
    int len = cam->blur_samples >= 37 ? 8 : cam->blur_samples >= 19 ? 3 : cam->blur_samples >= 7 ? 1 : 0;
    return level < len ? hex37[level] : 4;
}

static int32_t sr_blur_quantise(sr_real c)
{
#if SR_FIXED
    /* Q16.16 -> 2^-12 by flooring (the offset keeps the shift on a
     * non-negative value) */
    const int32_t lim = (int32_t)SR_BLUR_Q_LIMIT << 16;
    if (c > lim) c = lim;
    if (c < -lim) c = -lim;
    return ((c + lim) >> (16 - SR_BLUR_Q_SHIFT)) - (lim >> (16 - SR_BLUR_Q_SHIFT));
#else
    if (!(c > -SR_BLUR_Q_LIMIT)) c = -SR_BLUR_Q_LIMIT;   /* NaN too */
    if (c > SR_BLUR_Q_LIMIT) c = SR_BLUR_Q_LIMIT;
    return sr_floor_int(c * (sr_real)(1 << SR_BLUR_Q_SHIFT));
#endif
}

void sr_blur_stat_add(sr_blur_stat *s, sr_rgb c)
{
    int32_t q[3];
    int i;
    q[0] = sr_blur_quantise(c.r);
    q[1] = sr_blur_quantise(c.g);
    q[2] = sr_blur_quantise(c.b);
    for (i = 0; i < 3; i++) {
        s->s1[i] += q[i];
        s->s2[i] += (uint64_t)((int64_t)q[i] * q[i]);
    }
}

/* T(n) n^3 in the units of D (2^-24 per colour^2), saturated at 2^62. */
static uint64_t sr_blur_bound(const sr_camera *cam, int n)
{
    sr_real ratio;
    uint64_t n3 = (uint64_t)n * (uint64_t)n * (uint64_t)n;   /* < 2^42 */
    if (!(cam->variance > 0) || !(cam->blur_chi_last > 0))
        return 0;
    ratio = sr_div(sr_blur_chi2inv(n, cam->blur_z), cam->blur_chi_last);
    if (ratio > SR_R(4))
        ratio = SR_R(4);
#if SR_FIXED
    {
        /* Q16 x Q16 = Q32, at most 2^16 x 2^18; Q32 n^3 >> 8 = Q24 */
        uint64_t t = (uint64_t)cam->variance * (uint64_t)(ratio > 0 ? ratio : 0), b;
        if (t > UINT64_MAX / n3)
            return SR_BLUR_BOUND_CAP;
        b = (t * n3) >> 8;
        return b < SR_BLUR_BOUND_CAP ? b : SR_BLUR_BOUND_CAP;
    }
#else
    {
        /* float to integer through 32-bit halves only (no 64-bit
         * conversion helper on 32-bit targets); b >= 2^32 is a multiple
         * of 2^8, so both halves are exact */
        sr_real fn = (sr_real)n, b, hi;
        (void)n3;
        b = sr_mul(cam->variance, ratio) * SR_R(16777216.0) * fn * fn * fn;
        if (!(b > 0))
            return 0;
        if (!(b < SR_R(4.0e18)))
            return SR_BLUR_BOUND_CAP;
        if (b < SR_R(4294967296.0))
            return (uint64_t)(uint32_t)b;
        hi = (sr_real)(uint32_t)(b * SR_R(2.3283064e-10));   /* floor(b / 2^32) */
        return ((uint64_t)(uint32_t)hi << 32) + (uint32_t)(b - hi * SR_R(4294967296.0));
    }
#endif
}

int sr_blur_done(const sr_camera *cam, const sr_blur_stat *s, int nr)
{
    uint64_t bound;
    int i;
    if (nr >= cam->blur_samples)
        return 1;
    if (nr < cam->blur_min || nr < 2)
        return 0;
    bound = sr_blur_bound(cam, nr);
    for (i = 0; i < 3; i++) {
        uint64_t a = (uint64_t)(s->s1[i] < 0 ? -s->s1[i] : s->s1[i]);
        /* n S2 >= S1^2 (Cauchy-Schwarz, exact in integers) */
        uint64_t d = (uint64_t)nr * s->s2[i] - a * a;
        if (!(d < bound))
            return 0;
    }
    return 1;
}

uint32_t sr_blur_radical(uint32_t k, uint32_t base)
{
    /* digits of k in `base`, mirrored after the point, scaled to 2^32
     * (scale stays below 2^32: at most 13 digits of base 5, fewer of 7) */
    uint64_t r = 0, scale = 1;
    int d;
    for (d = 0; d < 32 && k && scale * base < ((uint64_t)1 << 32); d++) {
        r = r * base + k % base;
        k /= base;
        scale *= base;
    }
    return scale > 1 ? (uint32_t)((r << 32) / scale) : 0u;
}
