/* noise.c - POV-Ray 3.7's noise (see noise.h), rewritten from its rules:
 *
 *   lattice  cell i = (floor(x) + 10000) & 4095 per axis, fraction f = x - floor(x),
 *            weights s = f^2 (3 - 2f) (the Hermite curve) and 1 - s
 *   hash     H2(a, b) = hash[hash[a] ^ b], H1(a, b) = hash[a ^ b] & 255 (indices & 4095:
 *            POV-Ray's doubled table repeats the first half)
 *   noise    the sum over the cell's 8 corners of weight x (v[h]/2 + v[h+1] dx
 *            + v[h+2] dy + v[h+3] dz), h = H1(H2(ix, iy), iz) of the corner and
 *            d the offset from the corner; generator 1 adds 0.5, generator 2
 *            maps POV-Ray's measured range [-1.05242, 0.988997] onto [0, 1];
 *            both clamp to [0, 1]
 *   dnoise   the same sum three times, from h, h + 4 and h + 8
 *   turbulence  value(p) + sum over octaves 2..n of omega^(k-1) value(lambda^(k-1) p),
 *            where value is noise (generator 1) or 2 noise - 1/2 (clamped to
 *            [0, 1] for the first octave only, as POV-Ray)
 *
 * Fixed point: the cell and the fraction come exactly from the 64-bit point;
 * weights and sums are Q16.16 (|terms| < 4), the same bits everywhere. */
#include "noise.h"
#include "noise_table.h"

#if SR_ENABLE_NOISE

#define SR_NOISE_MASK (SR_NOISE_HASH_SIZE - 1)

void sr_noise_hash_build(uint16_t hash[SR_NOISE_HASH_SIZE])
{
    /* POV-Ray's generator: r = r * 1812433253 + 12345 (mod 2^32), seed 0,
     * the value bits 16..30; a shuffle from the top down */
    uint32_t r = 0;
    int i;
    for (i = 0; i < SR_NOISE_HASH_SIZE; i++)
        hash[i] = (uint16_t)i;
    for (i = SR_NOISE_HASH_SIZE - 1; i >= 0; i--) {
        int j;
        uint16_t t;
        r = r * 1812433253u + 12345u;
        j = (int)((r >> 16) & 0x7FFFu) % SR_NOISE_HASH_SIZE;
        t = hash[i];
        hash[i] = hash[j];
        hash[j] = t;
    }
}

/* ---- the lattice cell and fraction of one coordinate ------------------ */

typedef struct sr_cell {
    int i;          /* (floor + 10000) & 4095 */
    sr_real f;      /* in [0, 1) */
} sr_cell;

#if SR_FIXED
static sr_cell sr_cell_of(sr_pq q)
{
    sr_cell c;
    int64_t whole = q >> SR_FX_FRAC_BITS;    /* arithmetic: floor */
    c.i = (int)((whole + 10000) & SR_NOISE_MASK);
    c.f = (sr_real)(q & (SR_FX_ONE - 1));
    return c;
}

sr_pq sr_pq_mul(sr_pq q, sr_real s)
{
    /* (w + f/2^16) s = w s + f s / 2^16, each in 64 bits */
    int64_t w = q >> SR_FX_FRAC_BITS, f = q & (SR_FX_ONE - 1);
    return w * (int64_t)s + ((f * (int64_t)s) >> SR_FX_FRAC_BITS);
}
#else
static sr_cell sr_cell_of(sr_pq q)
{
    sr_cell c;
    int64_t whole;
    if (!(q > -9.0e18f && q < 9.0e18f))
        q = 0;                               /* not a number or beyond int64: a fixed cell */
    whole = (int64_t)q;
    if (q < (sr_pq)whole)
        whole--;
    c.i = (int)((whole + 10000) & SR_NOISE_MASK);
    c.f = q - (sr_pq)whole;
    if (!(c.f < SR_R(1)))
        c.f = 0;
    if (c.f < 0)
        c.f = 0;
    return c;
}

sr_pq sr_pq_mul(sr_pq q, sr_real s)
{
    return q * s;
}
#endif

static sr_real sr_scurve(sr_real f)
{
    return sr_mul(sr_mul(f, f), SR_R(3) - 2 * f);
}

/* The 8 corners: their hash and the point's offset from each. */
typedef struct sr_corners {
    int h[8];                 /* H1(H2(x, y), z) */
    sr_real w[8];             /* trilinear weights of the S-curves */
    sr_real dx[2], dy[2], dz[2];
} sr_corners;

static void sr_corners_of(const uint16_t *hash, const sr_pq3 *p, sr_corners *c)
{
    sr_cell cx = sr_cell_of(p->x), cy = sr_cell_of(p->y), cz = sr_cell_of(p->z);
    sr_real s[3], t[3];
    int k;
    s[0] = sr_scurve(cx.f);
    s[1] = sr_scurve(cy.f);
    s[2] = sr_scurve(cz.f);
    for (k = 0; k < 3; k++)
        t[k] = SR_R(1) - s[k];
    c->dx[0] = cx.f;
    c->dx[1] = cx.f - SR_R(1);
    c->dy[0] = cy.f;
    c->dy[1] = cy.f - SR_R(1);
    c->dz[0] = cz.f;
    c->dz[1] = cz.f - SR_R(1);
    /* corner k: bit 0 x + 1, bit 1 y + 1, bit 2 z + 1 */
    for (k = 0; k < 8; k++) {
        int ax = k & 1, ay = (k >> 1) & 1, az = k >> 2;
        int h2 = hash[(hash[(cx.i + ax) & SR_NOISE_MASK] ^ (cy.i + ay)) & SR_NOISE_MASK];
        c->h[k] = hash[(h2 ^ (cz.i + az)) & SR_NOISE_MASK] & 0xFF;
        c->w[k] = sr_mul(sr_mul(ax ? s[0] : t[0], ay ? s[1] : t[1]), az ? s[2] : t[2]);
    }
}

/* v[h]/2 + v[h+1] dx + v[h+2] dy + v[h+3] dz at corner k, from value base */
static sr_real sr_corner_term(const sr_corners *c, int k, int base)
{
    const sr_real *v = &sr_noise_values[c->h[k] + base];
    sr_real s = v[0] / 2 + sr_mul(v[1], c->dx[k & 1]) + sr_mul(v[2], c->dy[(k >> 1) & 1]) +
                sr_mul(v[3], c->dz[k >> 2]);
    return sr_mul(c->w[k], s);
}

sr_real sr_noise(const uint16_t *hash, const sr_pq3 *p, int gen)
{
    sr_corners c;
    sr_real sum = 0;
    int k;
    sr_corners_of(hash, p, &c);
    for (k = 0; k < 8; k++)
        sum += sr_corner_term(&c, k, 0);
    if (gen == 1)
        sum += SR_R(0.5);
    else
        sum = sr_mul(sum + SR_R(1.05242), SR_R(0.48985582));
    return sr_clamp01(sum);
}

sr_vec3 sr_dnoise(const uint16_t *hash, const sr_pq3 *p)
{
    sr_corners c;
    sr_vec3 d = sr_v3(0, 0, 0);
    int k;
    sr_corners_of(hash, p, &c);
    for (k = 0; k < 8; k++) {
        d.x += sr_corner_term(&c, k, 0);
        d.y += sr_corner_term(&c, k, 4);
        d.z += sr_corner_term(&c, k, 8);
    }
    return d;
}

static sr_pq3 sr_pq3_scale(const sr_pq3 *p, sr_real s)
{
    sr_pq3 r;
    r.x = sr_pq_mul(p->x, s);
    r.y = sr_pq_mul(p->y, s);
    r.z = sr_pq_mul(p->z, s);
    return r;
}

/* one octave's value: noise, or 2 noise - 1/2 for generator 2 */
static sr_real sr_octave(const uint16_t *hash, const sr_pq3 *p, int gen)
{
    sr_real n = sr_noise(hash, p, gen);
    return gen == 1 ? n : 2 * n - SR_R(0.5);
}

sr_real sr_turbulence(const uint16_t *hash, const sr_pq3 *p, const sr_turb *t, int gen)
{
    sr_real value = sr_octave(hash, p, gen), l = t->lambda, o = t->omega;
    int i;
    if (gen != 1)
        value = sr_clamp01(value);
    for (i = 2; i <= (int)t->octaves; i++) {
        sr_pq3 q = sr_pq3_scale(p, l);
        value += sr_mul(o, sr_octave(hash, &q, gen));
        if (i < (int)t->octaves) {
            l = sr_mul(l, t->lambda);
            o = sr_mul(o, t->omega);
        }
    }
    return value;
}

sr_vec3 sr_dturbulence(const uint16_t *hash, const sr_pq3 *p, const sr_turb *t)
{
    sr_vec3 d = sr_dnoise(hash, p);
    sr_real l = t->lambda, o = t->omega;
    int i;
    for (i = 2; i <= (int)t->octaves; i++) {
        sr_pq3 q = sr_pq3_scale(p, l);
        d = sr_v3_madd(d, sr_dnoise(hash, &q), o);
        if (i < (int)t->octaves) {
            l = sr_mul(l, t->lambda);
            o = sr_mul(o, t->omega);
        }
    }
    return d;
}

/* sin(2 pi v), from v's fraction (exact in fixed point for any v): POV-Ray
 * 3.7 computes it with sin (a 1000-step table instead: 60 dB on agate) */
sr_real sr_cycloidal(sr_pq v)
{
    sr_pq a = v < 0 ? -v : v;
    sr_real s;
#if SR_FIXED
    s = sr_sin((sr_real)(((a & (SR_FX_ONE - 1)) * (int64_t)SR_R(6.283185307179586)) >> SR_FX_FRAC_BITS));
#else
    sr_real f;
    if (!(a < 8388608.0f))
        a = 0;                               /* every float there is whole */
    f = a - (sr_pq)(int64_t)a;
    s = sr_sin(SR_R(6.283185307179586) * f);
#endif
    return v < 0 ? -s : s;
}

#else
typedef int sr_noise_compiled_out;   /* ISO C: no empty translation unit */
#endif
