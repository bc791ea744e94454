/* pattern_noise.c - POV-Ray 3.7's noise patterns on a point q in the
 * pattern's space (pattern.h), rewritten from its rules (pattern.cpp,
 * warp.cpp):
 *
 *   turbulence  (not marble, wood, agate: they use it themselves) q moves by
 *            dturbulence(q) times the turbulence vector, per axis
 *   bozo, spotted  noise(q)
 *   granite  sum over i = 0..5 of t / 2^i, t = |1 - 2 noise(2^(i+2) q)| capped at
 *            1/2 (generator 1: |1/2 - noise|)
 *   marble   q.x + turbulence.x * turbulence(q); triangle wave by default
 *   wood     |(x, y)| with x = q.x + cycloidal((q.x + d.x) turbulence.x), the
 *            same for y, d = dturbulence(q) (without turbulence: |(q.x, q.y)|);
 *            triangle wave by default
 *   agate    (1/2 (cycloidal(1.3 agate_turb turbulence(q) + 1.1 q.z) + 1))^0.77
 *   leopard  ((sin q.x + sin q.y + sin q.z) / 3)^2
 *   onion    |q|
 * then, as every continuous pattern in POV-Ray 3.7: v = fmod(v f + phase,
 * 1.00001) (f the frequency, 1 by default; none when f = 0), a negative v
 * wrapped by its floor, and the wave: ramp v, triangle, sine (1 + cycloidal v)/2,
 * scallop |cycloidal(v/2)|, cubic v^2 (3 - 2v).
 *
 * Fixed point keeps q and the values that grow with it (marble's x, the
 * distances) in 64 bits and reduces them exactly (fmod, the sine's period). */
#include "pattern.h"

#if SR_ENABLE_NOISE

#if SR_FIXED
static sr_pq sr_pq_of(sr_real a) { return (sr_pq)a; }
static sr_pq sr_pq_times(sr_real a, sr_real b) { return ((int64_t)a * b) >> SR_FX_FRAC_BITS; }
static sr_real sr_pq_real(sr_pq q)
{
    return q > INT32_MAX ? (sr_real)INT32_MAX : q < -INT32_MAX ? (sr_real)-INT32_MAX : (sr_real)q;
}
/* fmod(q, 1.00001) (as C's fmod: the sign of q), then a negative result
 * plus 1 - floor: its fraction */
static sr_real sr_pq_wave_mod(sr_pq q)
{
    int64_t r = q % (int64_t)SR_R(1.00001);
    if (r < 0)
        r &= SR_FX_ONE - 1;
    return (sr_real)r;
}
static sr_real sr_pq_wrap(sr_pq q) { return q < 0 ? (sr_real)(q & (SR_FX_ONE - 1)) : sr_pq_real(q); }
static sr_real sr_pq_sin(sr_pq q) { return sr_sin((sr_real)(q % (int64_t)SR_R(6.283185307179586))); }
static uint64_t sr_isqrt64(uint64_t n)
{
    uint64_t r = 0, bit = (uint64_t)1 << 62;
    while (bit > n)
        bit >>= 2;
    while (bit) {
        if (n >= r + bit) {
            n -= r + bit;
            r = (r >> 1) + bit;
        } else {
            r >>= 1;
        }
        bit >>= 2;
    }
    return r;
}
/* |(x, y, z)| in Q16.16, 64 bits: shifted down while a square could overflow */
static sr_pq sr_pq_len(sr_pq x, sr_pq y, sr_pq z)
{
    uint64_t ax = (uint64_t)(x < 0 ? -x : x), ay = (uint64_t)(y < 0 ? -y : y), az = (uint64_t)(z < 0 ? -z : z);
    uint64_t m = ax > ay ? ax : ay;
    int sh = 0;
    if (az > m)
        m = az;
    while ((m >> sh) >= ((uint64_t)1 << 30))
        sh++;
    ax >>= sh;
    ay >>= sh;
    az >>= sh;
    return (sr_pq)(sr_isqrt64(ax * ax + ay * ay + az * az) << sh);
}
#else
static sr_pq sr_pq_of(sr_real a) { return a; }
static sr_pq sr_pq_times(sr_real a, sr_real b) { return a * b; }
static sr_pq sr_pq_trunc(sr_pq q)
{
    if (!(q > -8388608.0f && q < 8388608.0f))
        return q == q ? q : 0;               /* every float there is whole */
    return (sr_pq)(int32_t)q;
}
static sr_real sr_pq_wave_mod(sr_pq q)
{
    const sr_pq period = 1.00001f;
    sr_pq r = q - sr_pq_trunc(q / period) * period;
    if (r < 0) {                             /* minus its floor */
        sr_pq t = sr_pq_trunc(r);
        r -= r < t ? t - 1.0f : t;
    }
    return r < 1.00001f && r >= 0 ? r : 0;
}
static sr_real sr_pq_wrap(sr_pq q)
{
    if (q < 0) {
        sr_pq t = sr_pq_trunc(q);
        q -= (q < t ? t - 1.0f : t);
    }
    return q;
}
static sr_real sr_pq_sin(sr_pq q)
{
    const sr_pq period = 6.283185307179586f;
    return sr_sin(q - sr_pq_trunc(q / period) * period);
}
static sr_pq sr_pq_len(sr_pq x, sr_pq y, sr_pq z) { return sr_sqrt(x * x + y * y + z * z); }
#endif

static int sr_noise_gen(const sr_noise_params *np)
{
    return np->gen == 1 ? 1 : 2;
}

static sr_real sr_granite(const sr_noise_params *np, const sr_pq3 *q)
{
    int gen = sr_noise_gen(np), i;
    sr_real sum = 0;
    for (i = 0; i < 6; i++) {
        sr_pq3 t;
        sr_real n, v;
#if SR_FIXED
        int64_t f = (int64_t)4 << i;     /* 4 q, then doubled: exact */
#else
        sr_pq f = (sr_pq)(4 << i);
#endif
        t.x = q->x * f;
        t.y = q->y * f;
        t.z = q->z * f;
        n = sr_noise(np->hash, &t, gen);
        if (gen == 1) {
            v = sr_abs(SR_R(0.5) - n);
        } else {
            v = sr_abs(SR_R(1) - 2 * n);
            if (v > SR_R(0.5))
                v = SR_R(0.5);
        }
        sum += v / (1 << i);
    }
    return sum;
}

static sr_pq sr_wood(const sr_noise_params *np, const sr_pq3 *q)
{
    sr_pq x = q->x, y = q->y;
    if (np->has_turb) {
        sr_vec3 d = sr_dturbulence(np->hash, q, &np->turb);
        x += sr_pq_of(sr_cycloidal(sr_pq_mul(q->x + sr_pq_of(d.x), np->turb.amount.x)));
        y += sr_pq_of(sr_cycloidal(sr_pq_mul(q->y + sr_pq_of(d.y), np->turb.amount.y)));
    }
    return sr_pq_len(x, y, 0);
}

static sr_real sr_agate(const sr_noise_params *np, const sr_pq3 *q)
{
    sr_real t = sr_mul(np->agate_turb, sr_turbulence(np->hash, q, &np->turb, sr_noise_gen(np)));
    sr_pq arg = sr_pq_of(sr_mul(SR_R(1.3), t)) + sr_pq_mul(q->z, SR_R(1.1));
    sr_real v = (sr_cycloidal(arg) + SR_R(1)) / 2;
    return sr_pow(sr_clamp01(v), SR_R(0.77));
}

static sr_real sr_leopard(const sr_pq3 *q)
{
    sr_real s = (sr_pq_sin(q->x) + sr_pq_sin(q->y) + sr_pq_sin(q->z)) / 3;
    return sr_mul(s, s);
}

/* the pattern's own value, before frequency, phase and wave */
static sr_pq sr_noise_raw(const sr_pattern *pt, const sr_noise_params *np, const sr_pq3 *q)
{
    switch (pt->kind) {
    case SR_PAT_BOZO:
    case SR_PAT_SPOTTED: return sr_pq_of(sr_noise(np->hash, q, sr_noise_gen(np)));
    case SR_PAT_GRANITE: return sr_pq_of(sr_granite(np, q));
    case SR_PAT_MARBLE: {
        sr_pq v = q->x;
        if (np->has_turb && np->turb.amount.x != 0)
            v += sr_pq_times(np->turb.amount.x, sr_turbulence(np->hash, q, &np->turb, sr_noise_gen(np)));
        return v;
    }
    case SR_PAT_WOOD: return sr_wood(np, q);
    case SR_PAT_AGATE: return sr_pq_of(sr_agate(np, q));
    case SR_PAT_LEOPARD: return sr_pq_of(sr_leopard(q));
    case SR_PAT_ONION: return sr_pq_len(q->x, q->y, q->z);
    default: return 0;
    }
}

static sr_real sr_apply_wave(int type, sr_real v)
{
    switch (type) {
    case SR_WAVE_TRIANGLE: {
        sr_real off = v - sr_from_int(sr_floor_int(v));
        return off >= SR_R(0.5) ? 2 * (SR_R(1) - off) : 2 * off;
    }
    case SR_WAVE_SINE: return (SR_R(1) + sr_cycloidal(sr_pq_of(v))) / 2;
    case SR_WAVE_SCALLOP: return sr_abs(sr_cycloidal(sr_pq_of(v / 2)));
    case SR_WAVE_CUBIC:
        /* without a frequency v is the raw value (an onion's radius): fixed
         * point keeps its cube in range, where POV-Ray's is far off anyway */
        if (v > SR_R(16))
            v = SR_R(16);
        return sr_mul(sr_mul(v, v), SR_R(3) - 2 * v);
    case SR_WAVE_RAMP:
    default: return v;
    }
}

sr_real sr_noise_pattern_eval(const sr_pattern *pt, const sr_pq3 *q)
{
    const sr_noise_params *np = &pt->u.noise;
    sr_pq3 w = *q;
    sr_pq raw;
    sr_real v;
    if (np->has_turb && pt->kind != SR_PAT_MARBLE && pt->kind != SR_PAT_WOOD && pt->kind != SR_PAT_AGATE) {
        /* POV-Ray's classic turbulence warp, in the pattern's space */
        sr_vec3 d = sr_dturbulence(np->hash, q, &np->turb);
        w.x += sr_pq_times(d.x, np->turb.amount.x);
        w.y += sr_pq_times(d.y, np->turb.amount.y);
        w.z += sr_pq_times(d.z, np->turb.amount.z);
    }
    raw = sr_noise_raw(pt, np, &w);
    if (pt->frequency != 0)
        v = sr_pq_wave_mod(sr_pq_mul(raw, pt->frequency) + sr_pq_of(pt->phase));
    else
        v = sr_pq_wrap(raw);
    return sr_apply_wave(np->wave_type, v);
}

#else
typedef int sr_pattern_noise_compiled_out;   /* ISO C: no empty translation unit */
#endif
