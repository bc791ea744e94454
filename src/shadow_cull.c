/* shadow_cull.c - which casters can meet a full grid's shadow rays.
 *
 * Every ray of the grid runs from p to a sample inside the parallelogram
 * of the four corners, so each lies in the pyramid from p over it. Its
 * side faces come from the exact cross product of the corners' offsets
 * from p (Q32.32 in fixed point, so a thin face's direction is as good as
 * a wide one's, and no division), its base from the samples' plane; a side
 * is kept only when the other two corners lie on its inner side to within
 * 1/1024 of the pyramid's size. A sphere whose centre is r + m outside one
 * face, or a plane with p and all four corners on one side of it by m,
 * meets no ray; m is 1/256 of the distances involved (|p - centre| + r +
 * the pyramid's size), far beyond the rounding of the scalar test in
 * either math. Q16.16 rounds a ray's direction to ~2^-16 of its length and
 * the discriminant b^2 - c to ~2^-15 |f|^2, under r^2 / 500 where it is
 * used (|f| < 8 r, see shadow.c): a line whose closest approach lies on
 * the segment passes r + m from the centre, m >= 2 r |f| / 512 >= the
 * error's |f|^2 / 2^15 over 2 r, so the true discriminant, below -2 r m,
 * stays negative; one whose closest approach lies off the segment reaches
 * the sphere sqrt(2 r m) >= r / 8 beyond an end, where a root off by the
 * square root of the discriminant's error (r / 22) stays outside
 * (tmin, tmax). Boxes are always kept. tests/unit/test_shadow_cull.c
 * checks every verdict against every sample on random scenes.
 *
 * Blocked (ALL_BLOCKED): the rays from p (outside the sphere by mb) that
 * pass within r - mb of the centre, forward, form a convex cone, so the
 * four corner rays doing so means every ray of the parallelogram does;
 * with the sphere on p's side of the samples' plane by r + mb, each enters
 * it well after tmin and well before its sample. mb = r / 32 + 1/256 of
 * the distances (|p - centre| < 12 r) leaves a true discriminant above
 * r^2 / 20, so no rounding brings the scalar test near a decision.
 *
 * The point's own object (sr_self_blocks in shadow.c) decides a ray by the
 * sign of n.d and whether the sample is inside it: n.(s - p) is linear in
 * s, so its sign over the parallelogram is the corners' when all four
 * agree by the margin; then |n.d| >= 1/256 everywhere, far above the
 * rounding of d. An absolute 1/20 in the margin keeps every sample 1/20
 * away, so d's rounding stays small where the scene is tiny near p.
 */
#include "shadow_cull.h"

#if SR_ENABLE_GRID_CULL

#define SR_CULL_FRAC SR_R(1.0 / 256)
/* Tiles of up to 4x4 samples; their corners are the grid points at
 * multiples of the tile size (and the last), at most SR_CULL_GRID of them
 * along an axis (a larger grid gets larger tiles): a tile's parallelogram
 * then runs to the next tile's first samples, which only loosens it. */
#define SR_CULL_TILE 4
#define SR_CULL_GRID 5

/* The samples' plane: normal n of length len (any scale; len 0: none) */
typedef struct sr_cull_base {
    sr_vec3 n;
    sr_real len;
} sr_cull_base;

/* The parallelogram's corners seen from p: unit directions and the
 * largest distance */
typedef struct sr_cull_quad {
    sr_vec3 corner[4];
    sr_real len[4], emax;
} sr_cull_quad;

/* The normal a x b of the side through p and two corners a, b (relative
 * to p), in a scale of its own: fixed point forms it exactly in Q32.32 and
 * keeps its top 24 bits, so its direction is good to 2^-23 however thin
 * the face (a normal from rounded unit vectors would carry their rounding,
 * 2^-15 / |sin|, into every test). Only its direction is used. */
static sr_vec3 sr_cull_normal(sr_vec3 a, sr_vec3 b)
{
#if SR_FIXED
    int64_t c[3];
    uint64_t m = 0;
    int i, sh = 0;
    c[0] = sr_wmul(a.y, b.z) - sr_wmul(a.z, b.y);
    c[1] = sr_wmul(a.z, b.x) - sr_wmul(a.x, b.z);
    c[2] = sr_wmul(a.x, b.y) - sr_wmul(a.y, b.x);
    for (i = 0; i < 3; i++) {
        uint64_t v = c[i] < 0 ? 0 - (uint64_t)c[i] : (uint64_t)c[i];
        m = v > m ? v : m;
    }
    if (m == 0)
        return sr_v3(0, 0, 0);
    while ((m >> sh) >= ((uint64_t)1 << 24))
        sh++;
    while (sh <= 0 && sh > -8 && (m << (1 - sh)) < ((uint64_t)1 << 24))
        sh--;                             /* m < 2^24 here: scale up, exactly */
    for (i = 0; i < 3; i++)
        /* c / 2^sh truncated toward zero: a shift of |c|, not a division */
        c[i] = sh >= 0 ? (c[i] < 0 ? -(int64_t)((0 - (uint64_t)c[i]) >> sh) : (int64_t)((uint64_t)c[i] >> sh))
                       : c[i] * ((int64_t)1 << -sh);
    return sr_v3((sr_real)c[0], (sr_real)c[1], (sr_real)c[2]);
#else
    /* float: good to 2^-24 |a| |b|, so a face thinner than 1e-4 is dropped */
    sr_vec3 c = sr_v3_cross(a, b);
    return sr_v3_dot(c, c) > sr_v3_dot(a, a) * sr_v3_dot(b, b) * SR_R(1e-8) ? c : sr_v3(0, 0, 0);
#endif
}

/* The pyramid's faces as outward normals n[] of length l[] (any scale:
 * the tests scale by it) through points q[]: the pyramid lies in
 * n.(x - q) <= l emax / 1024. A side face (through p and corners i, i + 1)
 * is kept when the other two corners lie inside it. The base is the
 * samples' plane, nl (zero: none), when p lies off it. Comparisons in the
 * wide type: n may be long. */
static int sr_cull_faces(sr_vec3 p, const sr_cull_quad *qd, const sr_cull_base *nl, sr_vec3 *n, sr_real *l,
                         sr_vec3 *q)
{
    sr_real tol = sr_smul(qd->emax, SR_R(1.0 / 1024));
    int i, nf = 0;
    for (i = 0; i < 4; i++) {
        sr_vec3 c = sr_cull_normal(sr_v3_sub(qd->corner[i], p), sr_v3_sub(qd->corner[(i + 1) & 3], p));
        sr_real len = sr_v3_len(c);
        sr_wide lt = sr_wmul(tol, len);
        sr_wide v2 = sr_v3_dotw(c, sr_v3_sub(qd->corner[(i + 2) & 3], p));
        sr_wide v3 = sr_v3_dotw(c, sr_v3_sub(qd->corner[(i + 3) & 3], p));
        if (!(len > 0))
            continue;
        if (v2 >= -lt && v3 >= -lt)       /* the others on the positive side: turn it */
            c = sr_v3_neg(c);
        else if (!(v2 <= lt && v3 <= lt))
            continue;                     /* corners on both sides: not a face */
        n[nf] = c;
        l[nf] = len;
        q[nf] = p;
        nf++;
    }
    if (nl->len > 0) {
        sr_wide vp = sr_v3_dotw(nl->n, sr_v3_sub(p, qd->corner[0])), lim = sr_wmul(sr_smul(tol, SR_R(16)), nl->len);
        if (vp > lim || vp < -lim) {
            n[nf] = vp > 0 ? sr_v3_neg(nl->n) : nl->n;
            l[nf] = nl->len;
            q[nf] = qd->corner[0];
            nf++;
        }
    }
    return nf;
}

static int sr_cull_sphere(const sr_object *o, sr_real fl, sr_real emax, int nf, const sr_vec3 *fn,
                          const sr_real *fl_n, const sr_vec3 *fq)
{
    sr_real r = o->g.sphere.radius;
    sr_real m = sr_smul(fl + r + emax, SR_CULL_FRAC);
    int j;
    for (j = 0; j < nf; j++)
        if (sr_v3_dotw(fn[j], sr_v3_sub(o->g.sphere.centre, fq[j])) >= sr_wmul(r + m, fl_n[j]))
            return 1;
    return 0;
}

static int sr_cull_plane(const sr_caster *c, const sr_object *o, sr_real emax, const sr_vec3 *corner)
{
    sr_vec3 pn = o->g.plane.normal;
    sr_real m = sr_smul(emax + sr_abs(c->num) + sr_abs(o->g.plane.dist), SR_CULL_FRAC);
    int above = -c->num > m, below = -c->num < -m, j;
    for (j = 0; j < 4; j++) {
        sr_real v = sr_v3_dot(pn, corner[j]) - o->g.plane.dist;
        above += v > m;
        below += v < -m;
    }
    return above == 5 || below == 5;
}

/* sp's own object: 0 never blocks a ray of the parallelogram, 1 blocks
 * every ray, -1 undecided */
static int sr_cull_self(const sr_shadow_point *sp, const sr_context *ctx, const sr_cull_quad *qd,
                        const sr_cull_base *nl)
{
    const sr_vec3 *corner = qd->corner;
    const sr_object *o;
    sr_real m = sr_smul(qd->emax, SR_CULL_FRAC) + SR_R(0.05), lo = 0, hi = 0;
    int j, k;
    if (sp->self.obj < 0)
        return 0;
    o = &ctx->objects[sp->self.obj];
    if (o->no_shadow)
        return 0;
    if (!sr_object_convex_solid(o))   /* flat ones never block; an open cone may (sr_self_blocks) */
        return o->type == SR_OBJ_CONE ? -1 : 0;
    for (j = 0; j < 4; j++) {
        sr_real v = sr_v3_dot(sp->self.n, sr_v3_sub(corner[j], sp->p));
        lo = j ? sr_min(lo, v) : v;
        hi = j ? sr_max(hi, v) : v;
    }
    /* heading into O: n.d < 0 seen from outside, > 0 from inside */
    if (sp->self.inside ? hi < -m : lo > m)
        return 0;
    if (!(sp->self.inside ? lo > m : hi < -m))
        return -1;
    /* every ray heads in: it blocks unless its sample is inside O */
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: {
        /* the samples' plane passes r + m from the centre */
        sr_wide cs, lim;
        if (!(nl->len > 0))
            return -1;
        cs = sr_v3_dotw(nl->n, sr_v3_sub(o->g.sphere.centre, corner[0]));
        lim = sr_wmul(o->g.sphere.radius + m, nl->len);
        return cs > lim || cs < -lim ? 1 : -1;
    }
    case SR_OBJ_BOX:
        /* all four corners beyond one face of the box */
        for (k = 0; k < 3; k++) {
            int below = 0, above = 0;
            for (j = 0; j < 4; j++) {
                sr_real s = k == 0 ? corner[j].x : k == 1 ? corner[j].y : corner[j].z;
                sr_real blo = k == 0 ? o->g.box.lo.x : k == 1 ? o->g.box.lo.y : o->g.box.lo.z;
                sr_real bhi = k == 0 ? o->g.box.hi.x : k == 1 ? o->g.box.hi.y : o->g.box.hi.z;
                below += s < blo - m;
                above += s > bhi + m;
            }
            if (below == 4 || above == 4)
                return 1;
        }
        return -1;
    case SR_OBJ_CONE:        /* a closed cone: left to the rays */
    case SR_OBJ_TRANSFORMED: /* left to the rays (sr_self_blocks moves them to its space) */
        break;
    case SR_OBJ_PLANE:       /* not convex solids: returned above */
    case SR_OBJ_DISC:
    case SR_OBJ_TRIANGLE:
        break;
    }
    return -1;
}

/* the one sphere kept blocks every ray toward the parallelogram, which
 * lies in the samples' plane nl (see the top) */
static int sr_cull_blocks_all(const sr_shadow_point *sp, const sr_caster *c, const sr_object *o, sr_real fl,
                              const sr_cull_quad *qd, const sr_cull_base *nl)
{
    sr_real r = o->g.sphere.radius;
    sr_real mb = sr_smul(r, SR_R(1.0 / 32)) + sr_smul(fl + qd->emax, SR_CULL_FRAC), rin = r - mb;
    sr_wide ps, cs, lim, ff, rin2;
    int j;
    if (c->type != SR_OBJ_SPHERE || !(rin > 0) || !(fl > r + mb) || fl > sr_smul(r, SR_R(12)))
        return 0;
    /* the centre r + mb inside the samples' plane, on p's side */
    ps = sr_v3_dotw(nl->n, sr_v3_sub(sp->p, qd->corner[0]));
    cs = sr_v3_dotw(nl->n, sr_v3_sub(o->g.sphere.centre, qd->corner[0]));
    lim = sr_wmul(r + mb, nl->len);
    if (!(ps > 0 ? cs > lim && ps > cs : cs < -lim && ps < cs))
        return 0;
    ff = sr_v3_dotw(c->f, c->f);
    rin2 = sr_wmul(rin, rin);
    for (j = 0; j < 4; j++) {
        /* b = f.d for the unit direction toward the corner */
        sr_real b = sr_wdiv(sr_v3_dotw(c->f, sr_v3_sub(qd->corner[j], sp->p)), qd->len[j]);
        if (!(b < 0) || !(ff - sr_wmul(b, b) < rin2))
            return 0;
    }
    return 1;
}

/* sr_shadow_cull on a prepared parallelogram; nl: the samples' plane's
 * unit normal, or zero; flen[i]: |sp->casters[i].f| for the spheres */
static sr_cull_verdict sr_cull_quad_run(const sr_shadow_point *sp, const sr_context *ctx, const sr_cull_quad *qd,
                                        const sr_cull_base *nl, const sr_real *flen, const sr_cull_set *in,
                                        sr_cull_set *out)
{
    sr_vec3 fn[5], fq[5];
    sr_real fl[5];
    int i, n = 0, nf, self;
    out->n = 0;
    self = sr_cull_self(sp, ctx, qd, nl);
    if (self == 1)
        return SR_CULL_ALL_DARK;
    if (!sp->flat)
        return SR_CULL_TRACE;
    nf = sr_cull_faces(sp->p, qd, nl, fn, fl, fq);
    for (i = 0; i < in->n; i++) {
        const sr_caster *c = &sp->casters[in->idx[i]];
        const sr_object *o = &ctx->objects[c->index];
        int drop = 0;
        switch ((sr_obj_type)c->type) {
        case SR_OBJ_SPHERE: drop = sr_cull_sphere(o, flen[in->idx[i]], qd->emax, nf, fn, fl, fq); break;
        case SR_OBJ_PLANE: drop = sr_cull_plane(c, o, qd->emax, qd->corner); break;
        case SR_OBJ_BOX:
        case SR_OBJ_DISC:
        case SR_OBJ_CONE:
        case SR_OBJ_TRIANGLE:
        case SR_OBJ_TRANSFORMED:
            break;
        }
        if (!drop)
            out->idx[n++] = in->idx[i];
    }
    out->n = n;
    if (n == 0)
        return self == 0 ? SR_CULL_ALL_LIT : SR_CULL_TRACE;
    if (n == 1 && self == 0 && nl->len > 0) {
        const sr_caster *c = &sp->casters[out->idx[0]];
        if (sr_cull_blocks_all(sp, c, &ctx->objects[c->index], flen[out->idx[0]], qd, nl))
            return SR_CULL_ALL_BLOCKED;
    }
    return SR_CULL_TRACE;
}

/* the plane of corners 0, 1, 3 (exact in fixed point: sr_cull_normal) */
static sr_cull_base sr_cull_plane_normal(const sr_vec3 *corner)
{
    sr_cull_base b;
    b.n = sr_cull_normal(sr_v3_sub(corner[1], corner[0]), sr_v3_sub(corner[3], corner[0]));
    b.len = sr_v3_len(b.n);
    return b;
}

sr_cull_verdict sr_shadow_cull(const sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner,
                               const sr_cull_set *in, sr_cull_set *out)
{
    sr_cull_quad qd;
    sr_cull_base nl;
    sr_real flen[SR_SHADOW_FLAT_MAX];
    int i;
    for (i = 0; i < in->n; i++)
        flen[in->idx[i]] = sr_v3_len(sp->casters[in->idx[i]].f);
    qd.emax = 0;
    for (i = 0; i < 4; i++) {
        qd.corner[i] = corner[i];
        qd.len[i] = sr_v3_len(sr_v3_sub(corner[i], sp->p));
        qd.emax = sr_max(qd.emax, qd.len[i]);
    }
    nl = sr_cull_plane_normal(corner);
    return sr_cull_quad_run(sp, ctx, &qd, &nl, flen, in, out);
}

/* grid point (u, v), as light.c's sr_sample_pos computes a plain grid's */
static sr_vec3 sr_cull_sample(const sr_light *l, int u, int v)
{
    return sr_v3_add(l->grid_origin, sr_v3_add(sr_v3_scale(l->step1, sr_from_int(u)),
                                               sr_v3_scale(l->step2, sr_from_int(v))));
}

/* light.c's sr_trace_to over the casters of `set`: 1 if the ray reaches s,
 * from d = s - p, its length and (when dist > 2 SR_SHADOW_TMIN) its unit
 * direction u = d / dist (sr_cull_trace_row forms them) */
static int sr_cull_trace(const sr_shadow_point *sp, const sr_context *ctx, const sr_cull_set *set, sr_vec3 s,
                         sr_vec3 u, sr_real dist, uint32_t *last, uint64_t *cache_hits)
{
    sr_ray r;
    int hit;
    if (!(dist > SR_SHADOW_TMIN * 2))
        return 1;
    r.o = sp->p;
    r.d = u;
    if (ctx->needs_inv_d)
        sr_ray_init(&r, r.o, r.d);
    hit = sr_shadow_blocked_some(sp, ctx, &r, s, dist, last, set->idx, set->n);
    if (hit == 2)
        (*cache_hits)++;
    return !hit;
}

/* The rays toward the samples [u0, u1] x [v0, v1], in rows of u: the
 * square roots and divisions of up to SR_CULL_BATCH rays go first, then
 * their tests in order. The roots and quotients of different rays do not
 * depend on each other, so they overlap in the pipeline (in one ray's
 * chain each waits for the last); the tests, and the last-occluder cache
 * they update, run in the order of the scalar loop. The weights' sum of
 * the rays that reach, as that loop sums it (row by row). */
/* 64-bit hosts (out-of-order cores) batch; small boards, in order and
 * short of stack, trace one ray at a time as before */
#if UINTPTR_MAX > 0xffffffffu
#define SR_CULL_BATCH 16
#else
#define SR_CULL_BATCH 1
#endif
static uint32_t sr_cull_trace_tile(const sr_shadow_point *sp, const sr_context *ctx, const sr_cull_set *set,
                                   const sr_light *l, int u0, int u1, int v0, int v1, uint32_t *last,
                                   uint64_t *cache_hits)
{
    uint32_t sum = 0, row = 0;
    int u = u0, v = v0, k, n;
    while (u <= u1) {
        sr_vec3 s[SR_CULL_BATCH], d[SR_CULL_BATCH];
        sr_real dist[SR_CULL_BATCH];
        int bu = u, bv = v;               /* where this batch starts */
        for (n = 0; n < SR_CULL_BATCH && u <= u1; n++) {
            s[n] = sr_v3_add(l->grid_origin, sr_v3_add(sr_v3_scale(l->step1, sr_from_int(u)),
                                                       sr_v3_scale(l->step2, sr_from_int(v))));
            d[n] = sr_v3_sub(s[n], sp->p);
            dist[n] = sr_v3_len(d[n]);
            if (++v > v1) {
                v = v0;
                u++;
            }
        }
        for (k = 0; k < n; k++)
            if (dist[k] > SR_SHADOW_TMIN * 2)
                d[k] = sr_v3_div(d[k], dist[k]);
        for (k = 0; k < n; k++) {
            if (sr_cull_trace(sp, ctx, set, s[k], d[k], dist[k], last, cache_hits))
                row += l->wv[bv];
            if (++bv > v1) {              /* a row of u done */
                sum += row * l->wu[bu];
                row = 0;
                bv = v0;
                bu++;
            }
        }
    }
    return sum;
}

/* The weights' sum over [u0, u1] x [v0, v1] for a decided verdict k (1:
 * decided, the sum in *sum), and the last-occluder cache as the scalar
 * loop leaves it: the first blocked ray makes the caster the last
 * occluder, the others find it there. */
static int sr_cull_decided(const sr_shadow_point *sp, const sr_light *l, sr_cull_verdict k,
                           const sr_cull_set *set, int u0, int u1, int v0, int v1, uint32_t *last,
                           uint64_t *cache_hits, uint32_t *sum)
{
    uint32_t su = 0, sv = 0, id;
    uint64_t n;
    int u, v;
    *sum = 0;
    switch (k) {
    case SR_CULL_ALL_LIT:
        for (u = u0; u <= u1; u++)
            su += l->wu[u];
        for (v = v0; v <= v1; v++)
            sv += l->wv[v];
        *sum = su * sv;
        return 1;
    case SR_CULL_ALL_DARK:
        return 1;
    case SR_CULL_ALL_BLOCKED:
        id = (uint32_t)sp->casters[set->idx[0]].index + 1u;
        n = (uint64_t)(u1 - u0 + 1) * (uint64_t)(v1 - v0 + 1);
        if (*last != id) {
            *last = id;
            n--;
        }
        *cache_hits += n;
        return 1;
    case SR_CULL_TRACE:
        break;
    }
    return 0;
}

/* the tile corners' grid coordinates along an axis of n samples: 0, t,
 * 2t, ..., n - 1 */
static int sr_cull_axis(int n, int *at)
{
    int t = SR_CULL_TILE, k = 0, i;
    while ((n - 2) / t + 2 > SR_CULL_GRID)
        t *= 2;
    for (i = 0; i < n - 1; i += t)
        at[k++] = i;
    at[k++] = n - 1;
    return k;
}

uint32_t sr_shadow_cull_grid(const sr_shadow_point *sp, const sr_context *ctx, const sr_light *l,
                             uint32_t *last, uint64_t *rays, uint64_t *cache_hits)
{
    sr_cull_set all, set;
    sr_cull_quad qd;
    sr_cull_base nl;
    sr_vec3 pos[SR_CULL_GRID][SR_CULL_GRID];
    sr_real len[SR_CULL_GRID][SR_CULL_GRID], flen[SR_SHADOW_FLAT_MAX];
    uint32_t sum = 0;
    int au[SR_CULL_GRID], av[SR_CULL_GRID], nu, nv, i, j;
    *rays += (uint64_t)l->n1 * (uint64_t)l->n2;
    all.n = sp->flat ? sp->n : 0;
    for (i = 0; i < all.n; i++) {
        all.idx[i] = (uint8_t)i;
        flen[i] = sp->casters[i].type == SR_OBJ_SPHERE ? sr_v3_len(sp->casters[i].f) : 0;
    }
    nu = sr_cull_axis(l->n1, au);
    nv = sr_cull_axis(l->n2, av);
    /* the whole light first (its corners only): most points are decided there */
    for (i = 0; i < nu; i += nu - 1)
        for (j = 0; j < nv; j += nv - 1) {
            pos[i][j] = sr_cull_sample(l, au[i], av[j]);
            len[i][j] = sr_v3_len(sr_v3_sub(pos[i][j], sp->p));
        }
    {
        const int ci[4] = { 0, nu - 1, nu - 1, 0 }, cj[4] = { 0, 0, nv - 1, nv - 1 };
        qd.emax = 0;
        for (i = 0; i < 4; i++) {
            qd.corner[i] = pos[ci[i]][cj[i]];
            qd.len[i] = len[ci[i]][cj[i]];
            qd.emax = sr_max(qd.emax, qd.len[i]);
        }
        nl = sr_cull_plane_normal(qd.corner);
        if (sr_cull_decided(sp, l, sr_cull_quad_run(sp, ctx, &qd, &nl, flen, &all, &set), &set, 0, l->n1 - 1, 0,
                            l->n2 - 1, last, cache_hits, &sum))
            return sum;
        all = set;
    }
    for (i = 0; i < nu; i++)
        for (j = 0; j < nv; j++)
            if ((i != 0 && i != nu - 1) || (j != 0 && j != nv - 1)) {
                pos[i][j] = sr_cull_sample(l, au[i], av[j]);
                len[i][j] = sr_v3_len(sr_v3_sub(pos[i][j], sp->p));
            }
    for (i = 0; i + 1 < nu; i++)
        for (j = 0; j + 1 < nv; j++) {
            /* samples [u0, u1] x [v0, v1]; the last tile of an axis takes its last line */
            int u0 = au[i], u1 = i + 2 < nu ? au[i + 1] - 1 : au[i + 1];
            int v0 = av[j], v1 = j + 2 < nv ? av[j + 1] - 1 : av[j + 1], k;
            const int ci[4] = { i, i + 1, i + 1, i }, cj[4] = { j, j, j + 1, j + 1 };
            uint32_t part = 0;
            qd.emax = 0;
            for (k = 0; k < 4; k++) {
                qd.corner[k] = pos[ci[k]][cj[k]];
                qd.len[k] = len[ci[k]][cj[k]];
                qd.emax = sr_max(qd.emax, qd.len[k]);
            }
            if (sr_cull_decided(sp, l, sr_cull_quad_run(sp, ctx, &qd, &nl, flen, &all, &set), &set, u0, u1, v0, v1,
                                last, cache_hits, &part)) {
                sum += part;
                continue;
            }
            sum += sr_cull_trace_tile(sp, ctx, &set, l, u0, u1, v0, v1, last, cache_hits);
        }
    return sum;
}

#endif
