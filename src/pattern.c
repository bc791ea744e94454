/* pattern.c - pattern pigments: their transforms, POV-Ray 3.7's pattern
 * functions and colour lookup (see pattern.h).
 *
 * The functions follow POV-Ray's source/core/material/pattern.cpp, each
 * rewritten on the folded coordinates q (pattern.h):
 *   checker   floor(x + 0.001) + floor(y + 0.001) + floor(z + 0.001), odd: colour 2
 *   gradient  v = g.p; v > 0: v mod 1, else 1 + (v mod 1) (so 0 maps to 1);
 *             then frequency f and phase h: (v f + h) mod 1.00001, wrapped to >= 0
 *   hexagon   |x| / 0.5 and z / (sqrt(3)/2) reduced mod 6: a 6 x 6 grid of
 *             cells, half of them split by a diagonal, gives colour 1, 2 or 3
 *   brick     (p + 0.001 + mortar) / brick_size: a mortar layer under each
 *             course, and vertical joints offset by half a brick every
 *             other course, in x (ends) and z (faces)
 * Fixed point keeps q in 64 bits (a hit point far along a plane times a
 * pattern scale exceeds Q16.16) and takes floors and fractions of it
 * exactly, so patterns are bit-identical on every architecture.
 */
#include "pattern.h"
#include "real.h"

#if SR_ENABLE_PATTERNS

#if SR_FIXED
#define SR_PAT_M_MAX SR_R(256)      /* |folded matrix entry|: 2^24 steps, so 3 products stay < 2^57 */
#define SR_PAT_T_MAX SR_R(16383)    /* |translation| in pattern space */
#else
#define SR_PAT_M_MAX SR_R(1.0e15)
#define SR_PAT_T_MAX SR_R(1.0e15)
#endif

#if SR_ENABLE_NOISE
/* POV-Ray 3.7's default colour maps (pattern.cpp); the other noise
 * patterns use its gray map, black at 0 to white at 1 (nmap 0) */
static const sr_map_entry sr_map_bozo[6] = {
    { SR_R(0.4), { SR_R(1), SR_R(1), SR_R(1) } }, { SR_R(0.4), { 0, SR_R(1), 0 } },
    { SR_R(0.6), { 0, SR_R(1), 0 } }, { SR_R(0.6), { 0, 0, SR_R(1) } },
    { SR_R(0.8), { 0, 0, SR_R(1) } }, { SR_R(0.8), { SR_R(1), 0, 0 } },
};
static const sr_map_entry sr_map_marble[3] = {
    { 0, { SR_R(0.9), SR_R(0.8), SR_R(0.8) } }, { SR_R(0.9), { SR_R(0.9), SR_R(0.08), SR_R(0.08) } },
    { SR_R(0.9), { 0, 0, 0 } },
};
static const sr_map_entry sr_map_wood[2] = {
    { SR_R(0.6), { SR_R(0.666), SR_R(0.312), SR_R(0.2) } },
    { SR_R(0.6), { SR_R(0.4), SR_R(0.1333), SR_R(0.066) } },
};
static const sr_map_entry sr_map_agate[6] = {
    { 0, { SR_R(1), SR_R(1), SR_R(1) } }, { SR_R(0.5), { SR_R(0.95), SR_R(0.75), SR_R(0.5) } },
    { SR_R(0.5), { SR_R(0.9), SR_R(0.7), SR_R(0.5) } }, { SR_R(0.6), { SR_R(0.9), SR_R(0.7), SR_R(0.4) } },
    { SR_R(0.6), { SR_R(1), SR_R(0.7), SR_R(0.4) } }, { SR_R(1), { SR_R(0.6), SR_R(0.3), 0 } },
};

static void sr_noise_pattern_init(sr_pattern *pt)
{
    sr_noise_params *np = &pt->u.noise;
    np->hash = 0;
    np->turb.amount = sr_v3(0, 0, 0);
    np->turb.octaves = 6;
    np->turb.omega = SR_R(0.5);
    np->turb.lambda = SR_R(2);
    np->agate_turb = SR_R(1);
    np->gen = 0;
    np->has_turb = 0;
    np->wave_type = SR_WAVE_RAMP;
    switch (pt->kind) {
    case SR_PAT_BOZO: pt->map = sr_map_bozo; pt->nmap = 6; break;
    case SR_PAT_MARBLE: pt->map = sr_map_marble; pt->nmap = 3; np->wave_type = SR_WAVE_TRIANGLE; break;
    case SR_PAT_WOOD: pt->map = sr_map_wood; pt->nmap = 2; np->wave_type = SR_WAVE_TRIANGLE; break;
    case SR_PAT_AGATE: pt->map = sr_map_agate; pt->nmap = 6; break;
    default: break;
    }
}
#endif

void sr_pattern_init(sr_pattern *pt, sr_pattern_kind kind)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            pt->m[i][j] = i == j ? SR_R(1) : 0;
    pt->t = sr_v3(0, 0, 0);
    pt->kind = (uint8_t)kind;
    pt->wave = 0;
    pt->nmap = 0;
    pt->map = 0;
    pt->frequency = SR_R(1);
    pt->phase = 0;
    pt->u.brick.mortar = SR_R(0.5);
    pt->u.brick.size = sr_v3(SR_R(8), SR_R(3), SR_R(4.5));
    pt->gradient = sr_v3(0, 0, 0);
    /* POV-Ray's default colours: checker blue, green; hexagon blue,
     * green, red; brick: mortar gray 0.5, brick <0.6, 0.15, 0.15> */
    switch ((int)kind) {
    case SR_PAT_BRICK:
        pt->colour[0] = sr_rgb3(SR_R(0.5), SR_R(0.5), SR_R(0.5));
        pt->colour[1] = sr_rgb3(SR_R(0.6), SR_R(0.15), SR_R(0.15));
        pt->colour[2] = sr_rgb3(0, 0, 0);
        break;
    default:
        pt->colour[0] = sr_rgb3(0, 0, SR_R(1));
        pt->colour[1] = sr_rgb3(0, SR_R(1), 0);
        pt->colour[2] = sr_rgb3(SR_R(1), 0, 0);
        break;
    }
#if SR_ENABLE_NOISE
    if (SR_PAT_IS_NOISE(kind))
        sr_noise_pattern_init(pt);
#endif
}

/* out = a * b + c, range-checked */
static int sr_madd_checked(sr_real a, sr_real b, sr_real c, sr_real lim, sr_real *out)
{
    sr_real prod;
    if (sr_real_op_within('*', a, b, lim, &prod) < 0)
        return -1;
    return sr_real_op_within('+', prod, c, lim, out);
}

/* M = M A (A row-major) */
static int sr_mat_mul_right(sr_pattern *pt, sr_real a[3][3])
{
    sr_real r[3][3];
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            sr_real s = 0;
            for (k = 0; k < 3; k++)
                if (sr_madd_checked(pt->m[i][k], a[k][j], s, SR_PAT_M_MAX, &s) < 0)
                    return -1;
            r[i][j] = s;
        }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            pt->m[i][j] = r[i][j];
    return 0;
}

/* p' = p + v: q = M (p' - v) + t, so t -= M v */
int sr_pattern_translate(sr_pattern *pt, sr_vec3 v)
{
    sr_real *t = &pt->t.x;
    int i;
    for (i = 0; i < 3; i++) {
        sr_real s = t[i];
        if (sr_madd_checked(-pt->m[i][0], v.x, s, SR_PAT_T_MAX, &s) < 0 ||
            sr_madd_checked(-pt->m[i][1], v.y, s, SR_PAT_T_MAX, &s) < 0 ||
            sr_madd_checked(-pt->m[i][2], v.z, s, SR_PAT_T_MAX, &s) < 0)
            return -1;
        t[i] = s;
    }
    return 0;
}

/* p' = S p: M = M S^-1 (each column over its scale) */
int sr_pattern_scale(sr_pattern *pt, sr_vec3 s)
{
    const sr_real *sv = &s.x;
    int i, j;
    for (j = 0; j < 3; j++)
        if (sv[j] == 0)
            return -1;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            if (sr_real_op_within('/', pt->m[i][j], sv[j], SR_PAT_M_MAX, &pt->m[i][j]) < 0)
                return -1;
    return 0;
}

/* p' = Rz Ry Rx p: M = M Rx^T Ry^T Rz^T */
int sr_pattern_rotate(sr_pattern *pt, sr_vec3 degrees)
{
    const sr_real *d = &degrees.x;
    int axis;
    for (axis = 0; axis < 3; axis++) {
        sr_real rad, c, s;
        sr_real a[3][3] = { { SR_R(1), 0, 0 }, { 0, SR_R(1), 0 }, { 0, 0, SR_R(1) } };
        int u = (axis + 1) % 3, w = (axis + 2) % 3;   /* the plane turned: u -> w */
        if (d[axis] == 0)
            continue;
        rad = sr_mul(d[axis], SR_R(0.017453292519943295));
        c = sr_cos(rad);
        s = sr_sin(rad);
        /* R^T about the axis: rows and columns u, w of [[c, s], [-s, c]] */
        a[u][u] = c;
        a[u][w] = s;
        a[w][u] = -s;
        a[w][w] = c;
        if (sr_mat_mul_right(pt, a) < 0)
            return -1;
    }
    return 0;
}

/* row i of e = row i of M times k, et_i = (t_i + add) times k */
static int sr_fold_row(sr_pattern *pt, int i, sr_real k, sr_real add, int divide)
{
    const char op = divide ? '/' : '*';
    sr_real *et = &pt->et.x, tt;
    int j;
    for (j = 0; j < 3; j++)
        if (sr_real_op_within(op, pt->m[i][j], k, SR_PAT_M_MAX, &pt->e[i][j]) < 0)
            return -1;
    if (sr_real_op_within('+', (&pt->t.x)[i], add, SR_PAT_T_MAX, &tt) < 0 ||
        sr_real_op_within(op, tt, k, SR_PAT_T_MAX, &et[i]) < 0)
        return -1;
    return 0;
}

/* checker's floor(x + tol) and brick's (p + tol + mortar): POV-Ray 3.7's
 * tolerance, measured (0.001, its older SMALL_TOLERANCE, gives 41 dB on
 * tests/parity/patterns/checker.pov and 43 on brick.pov; 1e-6 gives 62 and
 * 102): it keeps a face at a pattern boundary (a floor at y = 0) on one
 * side. Fixed point: 4 steps, more than a hit point's rounding on it. */
#if SR_FIXED
#define SR_PAT_TOL ((sr_real)4)
#else
#define SR_PAT_TOL SR_R(1e-6)
#endif
#define SR_HEX_ZSTEP SR_R(0.866025404)       /* sqrt(3)/2, as POV-Ray writes it */
#define SR_TRY_PAT(e) do { if ((e) < 0) return -1; } while (0)

int sr_pattern_finish(sr_pattern *pt)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            pt->e[i][j] = 0;
    pt->et = sr_v3(0, 0, 0);
    switch (pt->kind) {
    case SR_PAT_CHECKER:
    default:                         /* the noise patterns: the point itself */
        for (i = 0; i < 3; i++)
            SR_TRY_PAT(sr_fold_row(pt, i, SR_R(1), 0, 0));
        break;
    case SR_PAT_GRADIENT: {
        /* one row: g^T M, and g . t */
        const sr_real *g = &pt->gradient.x;
        sr_real tt = 0;
        for (j = 0; j < 3; j++) {
            sr_real s = 0;
            for (i = 0; i < 3; i++)
                SR_TRY_PAT(sr_madd_checked(g[i], pt->m[i][j], s, SR_PAT_M_MAX, &s));
            pt->e[0][j] = s;
        }
        for (i = 0; i < 3; i++)
            SR_TRY_PAT(sr_madd_checked(g[i], (&pt->t.x)[i], tt, SR_PAT_T_MAX, &tt));
        pt->et.x = tt;
        break;
    }
    case SR_PAT_HEXAGON:
        SR_TRY_PAT(sr_fold_row(pt, 0, SR_R(2), 0, 0));
        SR_TRY_PAT(sr_fold_row(pt, 2, SR_HEX_ZSTEP, 0, 1));
        break;
    case SR_PAT_BRICK: {
        const sr_real *size = &pt->u.brick.size.x;
        sr_real fudge = SR_PAT_TOL + pt->u.brick.mortar;
        for (i = 0; i < 3; i++) {
            SR_TRY_PAT(sr_fold_row(pt, i, size[i], fudge, 1));
            if (sr_real_op_within('/', pt->u.brick.mortar, size[i], SR_PAT_T_MAX, &(&pt->u.brick.mortar_frac.x)[i]) < 0)
                return -1;
        }
        break;
    }
    }
    return 0;
}

sr_rgb sr_pattern_bound(const sr_pattern *pt)
{
    sr_rgb b = sr_rgb3(0, 0, 0);
    int i, n;
    if ((sr_pattern_kind)pt->kind == SR_PAT_GRADIENT || SR_PAT_IS_NOISE(pt->kind)) {
        if (!pt->nmap)
            return sr_rgb3(SR_R(1), SR_R(1), SR_R(1));
        for (i = 0; i < (int)pt->nmap; i++) {
            b.r = sr_max(b.r, sr_abs(pt->map[i].colour.r));
            b.g = sr_max(b.g, sr_abs(pt->map[i].colour.g));
            b.b = sr_max(b.b, sr_abs(pt->map[i].colour.b));
        }
        return b;
    }
    n = (sr_pattern_kind)pt->kind == SR_PAT_HEXAGON ? 3 : 2;
    for (i = 0; i < n; i++) {
        b.r = sr_max(b.r, sr_abs(pt->colour[i].r));
        b.g = sr_max(b.g, sr_abs(pt->colour[i].g));
        b.b = sr_max(b.b, sr_abs(pt->colour[i].b));
    }
    return b;
}

/* ---- the coordinates q, and exact floors and fractions of them ---------- */

#if SR_FIXED
static sr_pq sr_pq_row(const sr_real e[3], sr_real et, sr_vec3 p, int k)
{
    /* |e| <= 2^24 and |p| < 2^31: each product < 2^55, the sum < 2^57.
     * p is 2^k times the written point: shift by 16 + k (k > -16 always:
     * normalize.c scales a scene down at most 2^-11) */
    int64_t s = (int64_t)e[0] * p.x + (int64_t)e[1] * p.y + (int64_t)e[2] * p.z;
    int sh = SR_FX_FRAC_BITS + k;
    s = sh >= 0 ? s >> sh : s * ((int64_t)1 << -sh);
    return s + et;
}
static sr_pq sr_pq_of(sr_real a) { return a; }
static int64_t sr_pq_floor(sr_pq q) { return q >> SR_FX_FRAC_BITS; }   /* arithmetic: floor */
static sr_real sr_pq_frac(sr_pq q) { return (sr_real)(q & (SR_FX_ONE - 1)); }
/* q mod n (n a whole number), in [0, n) */
static sr_real sr_pq_mod(sr_pq q, int n)
{
    int64_t p = (int64_t)n * SR_FX_ONE, r = q % p;
    return (sr_real)(r < 0 ? r + p : r);
}
static sr_pq sr_pq_abs(sr_pq q) { return q < 0 ? -q : q; }
#else
static sr_pq sr_pq_row(const sr_real e[3], sr_real et, sr_vec3 p, int k)
{
    (void)k;
    return e[0] * p.x + e[1] * p.y + e[2] * p.z + et;
}
static sr_pq sr_pq_of(sr_real a) { return a; }
/* beyond 2^23 every float is a whole number */
static int64_t sr_pq_floor(sr_pq q)
{
    int64_t i;
    if (!(q > -8388608.0f && q < 8388608.0f))
        return (q > -9.2e18f && q < 9.2e18f) ? (int64_t)q : 0;
    i = (int64_t)q;
    return (q < (sr_pq)i) ? i - 1 : i;
}
static sr_real sr_pq_frac(sr_pq q)
{
    sr_real f;
    if (!(q > -8388608.0f && q < 8388608.0f))
        return 0;
    f = q - (sr_pq)sr_pq_floor(q);
    return f < 1.0f ? f : 0;
}
static sr_real sr_pq_mod(sr_pq q, int n)
{
    sr_real r = sr_pq_frac(q / (sr_pq)n) * (sr_real)n;
    return r < (sr_real)n ? r : 0;
}
static sr_pq sr_pq_abs(sr_pq q) { return q < 0 ? -q : q; }
#endif

static int sr_checker(const sr_pattern *pt, sr_vec3 p, int k)
{
    int64_t s = 0;
    int i;
    for (i = 0; i < 3; i++)
        s += sr_pq_floor(sr_pq_row(pt->e[i], (&pt->et.x)[i], p, k) + sr_pq_of(SR_PAT_TOL));
    return (int)(s & 1);
}

/* POV-Ray's 6 x 6 grid: cells that depend on (xm, zm) alone, and the
 * cells a hexagon's slanted edge crosses */
static int sr_hexagon(const sr_pattern *pt, sr_vec3 p, int k)
{
    static const unsigned char plain05[6] = { 0, 1, 1, 2, 2, 0 };
    static const unsigned char plain23[6] = { 2, 2, 0, 0, 1, 1 };
    static const unsigned char below[6] = { 0, 2, 1, 0, 2, 1 };   /* zl < xl */
    static const unsigned char above[6] = { 2, 1, 0, 2, 1, 0 };
    sr_real xs = sr_pq_mod(sr_pq_abs(sr_pq_row(pt->e[0], pt->et.x, p, k)), 6);
    sr_real zs = sr_pq_mod(sr_pq_row(pt->e[2], pt->et.z, p, k), 6);
    int xm = sr_floor_int(xs), zm = sr_floor_int(zs);
    sr_real xl, zl;
    if (xm > 5)                      /* float rounding at the top of the range */
        xm = 5;
    if (zm > 5)
        zm = 5;
    if (xm == 0 || xm == 5)
        return plain05[zm];
    if (xm == 2 || xm == 3)
        return plain23[zm];
    xl = xs - sr_from_int(xm);
    zl = zs - sr_from_int(zm);
    if ((xm + zm) % 2 == 1)
        xl = SR_R(1) - xl;
    if (xl == 0)
        xl = SR_R(0.0001);
    return zl < xl ? below[zm] : above[zm];
}

static int sr_brick(const sr_pattern *pt, sr_vec3 p, int k)
{
    sr_pq qy = sr_pq_row(pt->e[1], pt->et.y, p, k), qx, qz;
    sr_real by = sr_pq_frac(qy), half;
    int upper;
    if (by <= pt->u.brick.mortar_frac.y)
        return 0;
    /* which course: (y / height) / 2's fraction above or below 1/2 */
    half = sr_pq_mod(qy, 2);
    upper = half > SR_R(1);
    qx = sr_pq_row(pt->e[0], pt->et.x, p, k);
    if (sr_pq_frac(upper ? qx + sr_pq_of(SR_R(0.5)) : qx) <= pt->u.brick.mortar_frac.x)
        return 0;
    qz = sr_pq_row(pt->e[2], pt->et.z, p, k);
    if (sr_pq_frac(upper ? qz : qz + sr_pq_of(SR_R(0.5))) <= pt->u.brick.mortar_frac.z)
        return 0;
    return 1;
}

static sr_real sr_gradient_value(const sr_pattern *pt, sr_vec3 p, int k)
{
    sr_pq q = sr_pq_row(pt->e[0], pt->et.x, p, k);
    sr_real v = sr_pq_frac(q);
    if (!(q > 0) && v == 0)
        v = SR_R(1);                 /* POV-Ray: 1 + fmod(v, 1) for v <= 0 */
    if (pt->wave) {
        /* fmod(v f + h, 1.00001), then negative values wrapped */
        const sr_real period = SR_R(1.00001);
        sr_real x = sr_mul(v, pt->frequency) + pt->phase;
#if SR_FIXED
        int32_t n = (int32_t)(((int64_t)x * SR_FX_ONE / period) / SR_FX_ONE);   /* toward zero, as fmod */
#else
        int32_t n = (int32_t)(x / period);
#endif
        x = x - sr_mul(sr_from_int(n), period);
        if (x < 0)
            x = x - sr_from_int(sr_floor_int(x));
        v = x;
    }
    return v;
}

static sr_rgb sr_map_lookup(const sr_pattern *pt, sr_real v)
{
    const sr_map_entry *m = pt->map;
    int n = pt->nmap, i;
    sr_real f;
    if (!n) {                        /* POV-Ray's default: black at 0 to white at 1 */
        sr_real g = sr_clamp01(v);
        return sr_rgb3(g, g, g);
    }
    if (v >= m[n - 1].value)
        return m[n - 1].colour;
    if (v <= m[0].value)
        return m[0].colour;
    for (i = 1; i < n - 1 && v > m[i].value; i++)
        ;
    f = sr_div(v - m[i - 1].value, m[i].value - m[i - 1].value);
    return sr_rgb3(m[i - 1].colour.r + sr_mul(f, m[i].colour.r - m[i - 1].colour.r),
                   m[i - 1].colour.g + sr_mul(f, m[i].colour.g - m[i - 1].colour.g),
                   m[i - 1].colour.b + sr_mul(f, m[i].colour.b - m[i - 1].colour.b));
}

#if SR_ENABLE_NOISE
/* the noise patterns' value (pattern_noise.c) at the point in their space */
static sr_real sr_noise_pattern_value(const sr_pattern *pt, sr_vec3 p, int k)
{
    sr_pq3 q;
    q.x = sr_pq_row(pt->e[0], pt->et.x, p, k);
    q.y = sr_pq_row(pt->e[1], pt->et.y, p, k);
    q.z = sr_pq_row(pt->e[2], pt->et.z, p, k);
    return sr_noise_pattern_eval(pt, &q);
}
#endif

sr_rgb sr_pattern_colour(const sr_pattern *pt, sr_vec3 p, int scale_log2)
{
    switch (pt->kind) {
    case SR_PAT_CHECKER: return pt->colour[sr_checker(pt, p, scale_log2)];
    case SR_PAT_HEXAGON: return pt->colour[sr_hexagon(pt, p, scale_log2)];
    case SR_PAT_BRICK: return pt->colour[sr_brick(pt, p, scale_log2)];
    case SR_PAT_GRADIENT: return sr_map_lookup(pt, sr_gradient_value(pt, p, scale_log2));
    default:
#if SR_ENABLE_NOISE
        return sr_map_lookup(pt, sr_noise_pattern_value(pt, p, scale_log2));
#else
        break;
#endif
    }
    return pt->colour[0];
}

#else
typedef int sr_pattern_compiled_out;   /* ISO C: no empty translation unit */
#endif
