/* light.c - shadow rays toward point lights and area-light grids.
 *
 * An n1 x n2 area light samples the rectangle's grid, edges included:
 *   s(u, v) = centre + axis1 (u/(n1-1) - 1/2) + axis2 (v/(n2-1) - 1/2).
 * Shading is computed once from the centre; the grid only gives the
 * fraction of the light that is not blocked. That fraction is POV-Ray's:
 * a recursive average over quadrants. Splitting [u1, u2] at floor/ceil of
 * its midpoint shares the middle line when the length is even, so for
 * n = 3 the weights are [1 2 1]/4 per axis, not uniform. The 2-D weight of a
 * grid point is the product of its two 1-D weights (the u and v splits are
 * independent and an interval of length <= 1 splits into its endpoints,
 * which leaves their weights unchanged), so a full grid is a flat loop over
 * precomputed weights. `adaptive N` follows POV-Ray's recursion itself.
 *
 * `circular` pushes each grid point radially out to the circle and `orient`
 * turns that circle to face the shaded point, both as POV-Ray does (see
 * sr_sample_pos and sr_orient_axes). `area_illumination` shades from every
 * sample (sr_light_area_illuminate).
 */
#include "light.h"
#include "rng.h"
#include "sample.h"
#include "shadow.h"
#include "shadow_cull.h"
#include "shadow_lanes.h"
#include "transparency.h"
#include "util.h"

#if SR_ENABLE_AREA_LIGHTS
/* 1-D weights of the quadrant recursion over [a, b] with total `weight`
 * (in 2^-15 units); depth is bounded by log2(n) + 2. */
static void sr_weights_1d(uint16_t *w, int a, int b, uint32_t weight)
{
    if (b - a <= 1) {
        w[a] = (uint16_t)(w[a] + weight / 2u);
        w[b] = (uint16_t)(w[b] + weight / 2u);
        return;
    }
    sr_weights_1d(w, a, (a + b) / 2, weight / 2u);
    sr_weights_1d(w, (a + b + 1) / 2, b, weight / 2u);
}

int sr_light_prepare(sr_context *ctx, sr_light *l)
{
    /* grid point (u, v) = grid_origin + u step1 + v step2: no division per
     * shadow ray (jitter, circular and orient take the general path) */
    l->plain_grid = !l->jitter && !l->circular && !l->orient;
    l->orient_len = sr_v3_len(l->axis1);
    l->grid_origin = l->pos;
    l->step1 = l->step2 = sr_v3(0, 0, 0);
    if (l->n1 > 1) {
        l->grid_origin = sr_v3_sub(l->grid_origin, sr_v3_scale(l->axis1, SR_R(0.5)));
        l->step1 = sr_v3_div(l->axis1, sr_from_int(l->n1 - 1));
    }
    if (l->n2 > 1) {
        l->grid_origin = sr_v3_sub(l->grid_origin, sr_v3_scale(l->axis2, SR_R(0.5)));
        l->step2 = sr_v3_div(l->axis2, sr_from_int(l->n2 - 1));
    }
    uint16_t *wu, *wv;
    wu = (uint16_t *)sr_arena_alloc(&ctx->arena, sizeof(uint16_t) * (size_t)l->n1);
    wv = (uint16_t *)sr_arena_alloc(&ctx->arena, sizeof(uint16_t) * (size_t)l->n2);
    if (!wu || !wv)
        return -1;
    sr_weights_1d(wu, 0, l->n1 - 1, 32768u);
    sr_weights_1d(wv, 0, l->n2 - 1, 32768u);
    l->wu = wu;
    l->wv = wv;
    return 0;
}

#endif

/* Offset of grid coordinate i of n from the centre, in axis units. */
static sr_real sr_grid_offset(int i, int n)
{
    return n > 1 ? sr_div(sr_from_int(i), sr_from_int(n - 1)) - SR_R(0.5) : 0;
}

typedef struct sr_area_ctx {
    const sr_context *ctx;
    sr_worker *w;
    uint32_t *last_occluder; /* this light's entry in the worker's area */
    uint8_t *done, *lit;     /* the adaptive memo (the worker's area) */
    const sr_light *l;
    int li;
    sr_vec3 p, a1, a2;       /* a1, a2: the axes, turned by `orient` */
    sr_shadow_point sp;      /* the occluders' constants at p */
    const sr_sample_key *key;
} sr_area_ctx;

/* One shadow ray toward grid point (u, v): 1 if it reaches the light. */
/* The shadow ray from the shading point toward s: 1 if it reaches s. */
static SR_HOT_INLINE int sr_trace_to(const sr_area_ctx *ac, sr_vec3 s)
{
    sr_vec3 d = sr_v3_sub(s, ac->p);
    sr_real dist = sr_v3_len(d);
    sr_ray r;
    int hit;
    ac->w->stats.shadow_rays++;
    if (!(dist > SR_SHADOW_TMIN * 2))
        return 1;                       /* the point is on the light sample */
    /* 1/d per axis (three divisions) only where a box or the BVH needs it */
    r.o = ac->p;
    r.d = sr_v3_div(d, dist);
    if (ac->ctx->needs_inv_d)
        sr_ray_init(&r, r.o, r.d);
    hit = sr_shadow_blocked(&ac->sp, ac->ctx, &r, s, dist, ac->last_occluder);
    if (hit == 2)
        ac->w->stats.occluder_cache_hits++;
    return !hit;
}

/* Plain grid point (u, v), with su = step1 u (the part a row of the grid
 * shares) */
static SR_HOT_INLINE sr_vec3 sr_grid_pos(const sr_light *l, sr_vec3 su, int v)
{
    return sr_v3_add(l->grid_origin, sr_v3_add(su, sr_v3_scale_int(l->step2, v)));
}

/* Where grid point (u, v) is for this shading point (jitter, circular and
 * orient move it). */
static SR_HOT_INLINE sr_vec3 sr_sample_pos(const sr_area_ctx *ac, int u, int v)
{
    const sr_light *l = ac->l;
    sr_real su, sv;
    if (l->plain_grid)   /* the common case: no jitter, circular or orient */
        return sr_grid_pos(l, sr_v3_scale_int(l->step1, u), v);
    su = sr_grid_offset(u, l->n1);
    sv = sr_grid_offset(v, l->n2);
    if (l->jitter) {
        /* up to half a spacing either way, keyed by pixel, sample and bounce
         * (which fix the shading point) and by light and grid point */
        uint32_t smp = ac->key->sample ^ (ac->key->level << 20);
        uint32_t tag = ((uint32_t)ac->li << 24) ^ ((uint32_t)u << 12) ^ (uint32_t)v;
        if (l->n1 > 1)
            su = su + sr_div(sr_rng_unit(ac->key->x, ac->key->y, smp, tag) - SR_R(0.5),
                             sr_from_int(l->n1 - 1));
        if (l->n2 > 1)
            sv = sv + sr_div(sr_rng_unit(ac->key->x, ac->key->y, smp ^ 0x80000000u, tag) - SR_R(0.5),
                             sr_from_int(l->n2 - 1));
    }
    if (l->circular) {
        /* POV-Ray nudges every grid point by +0.001 in u and v before the
         * push, so the centre sample is not 0/0 (the parser makes sure a
         * circular light has n1, n2 >= 2) */
        su = su + SR_R(0.001);
        sv = sv + SR_R(0.001);
        sr_square_to_circle(&su, &sv);
    }
    return sr_v3_add(l->pos, sr_v3_add(sr_v3_scale(ac->a1, su), sr_v3_scale(ac->a2, sv)));
}

#if SR_ENABLE_AREA_LIGHTS
/* grid point (u, v); su = step1 u (read by a plain grid only) */
static int sr_trace_sample(const sr_area_ctx *ac, sr_vec3 su, int u, int v)
{
    return sr_trace_to(ac, ac->l->plain_grid ? sr_grid_pos(ac->l, su, v) : sr_sample_pos(ac, u, v));
}

/* Adaptive: the grid point's result, traced at most once per point. */
static int sr_sample_memo(const sr_area_ctx *ac, int u, int v)
{
    int bit = u * ac->l->n2 + v;
    uint8_t m = (uint8_t)(1u << (bit & 7));
    if (!(ac->done[bit >> 3] & m)) {
        ac->done[bit >> 3] |= m;
        if (sr_trace_sample(ac, sr_v3_scale_int(ac->l->step1, u), u, v))
            ac->lit[bit >> 3] |= m;
    }
    return (ac->lit[bit >> 3] & m) != 0;
}

/* POV-Ray's block_area_light: trace the region's four corners; split into
 * quadrants while below the adaptive level, or where adjacent corners
 * differ (and the light is bright enough for it to matter: a colour
 * distance |dR|+|dG|+|dB| above 0.1). Returns the region's value in units
 * of 4^(14 - level), so the whole grid sums to 2^30 when fully lit. */
static uint32_t sr_block(const sr_area_ctx *ac, int u1, int v1, int u2, int v2, int level)
{
    int c0 = sr_sample_memo(ac, u1, v1);
    int c1 = sr_sample_memo(ac, u2, v1);
    int c2 = sr_sample_memo(ac, u1, v2);
    int c3 = sr_sample_memo(ac, u2, v2);
    uint32_t unit = (uint32_t)1 << (2 * (14 - level));   /* int may be 16 bits */
    if ((u2 - u1 > 1 || v2 - v1 > 1) && level < 14 &&
        (level < ac->l->adaptive ||
         (ac->l->colour_decides && (c0 != c1 || c1 != c3 || c3 != c2 || c2 != c0)))) {
        int um = (u1 + u2) / 2, um2 = (u1 + u2 + 1) / 2;
        int vm = (v1 + v2) / 2, vm2 = (v1 + v2 + 1) / 2;
        return sr_block(ac, u1, v1, um, vm, level + 1) +
               sr_block(ac, um2, v1, u2, vm, level + 1) +
               sr_block(ac, u1, vm2, um, v2, level + 1) +
               sr_block(ac, um2, vm2, u2, v2, level + 1);
    }
    return (uint32_t)(c0 + c1 + c2 + c3) * unit;   /* the mean of 4 corners */
}

/* `orient`, as POV-Ray builds it: a square frame perpendicular to the
 * direction d from p to the light's centre, axis1' = unit(d x z) (d x y when
 * d is within 0.01 of +-z in its z component), axis2' = unit(d x axis1'),
 * both as long as axis1. The parser has made the light circular. */
void sr_orient_axes(const sr_light *l, sr_vec3 p, sr_vec3 *a1, sr_vec3 *a2)
{
    sr_vec3 d = sr_v3_sub(l->pos, p);
    sr_real len = sr_v3_len(d);
    sr_vec3 b1, b2;
    if (!(len > 0)) {         /* p is the centre: any frame will do */
        *a1 = sr_v3_scale(sr_v3(SR_R(1), 0, 0), l->orient_len);
        *a2 = sr_v3_scale(sr_v3(0, SR_R(1), 0), l->orient_len);
        return;
    }
    d = sr_v3_div(d, len);
    if (sr_abs(sr_abs(d.z) - SR_R(1)) < SR_R(0.01))
        b1 = sr_v3(-d.z, 0, d.x);                     /* d x y */
    else
        b1 = sr_v3(d.y, -d.x, 0);                     /* d x z */
    b1 = sr_v3_norm(b1);
    b2 = sr_v3_norm(sr_v3_cross(d, b1));
    *a1 = sr_v3_scale(b1, l->orient_len);
    *a2 = sr_v3_scale(b2, l->orient_len);
}

#endif

static void sr_area_ctx_init(sr_area_ctx *ac, const sr_context *ctx, sr_worker *w, int li, sr_vec3 p,
                             const sr_shadow_self *self, const sr_sample_key *key)
{
    ac->ctx = ctx;
    ac->w = w;
    ac->last_occluder = sr_worker_occluders(ctx, w) + li;
    ac->done = sr_worker_memo(ctx, w);
    ac->lit = ac->done + ctx->memo_bytes;
    ac->l = &ctx->lights[li];
    ac->li = li;
    ac->p = p;
    ac->key = key;
    ac->a1 = ac->l->axis1;
    ac->a2 = ac->l->axis2;
    sr_shadow_point_init(&ac->sp, ctx, p, self);
}

#if SR_ENABLE_AREA_LIGHTS
/* area_illumination on, POV-Ray's ComputeFullAreaDiffuseLight: the light's
 * colour scaled by the grid's shadow fraction (full or adaptive, exactly as
 * without area_illumination), times the plain mean over all n1 x n2 samples
 * of shade() -- each sample shaded as a point light of the full colour, zero
 * where the surface faces away from it. No shadow ray per shaded sample. */
sr_rgb sr_light_area_illuminate(const sr_context *ctx, sr_worker *w, int li, sr_vec3 p,
                                const sr_shadow_self *self, const sr_sample_key *key, sr_sample_shader shade,
                                void *user)
{
    const sr_light *l = &ctx->lights[li];
    sr_area_ctx ac;
    sr_rgb sum = sr_rgb3(0, 0, 0);
    sr_real vis;
    int u, v;
#if SR_ENABLE_TRANSPARENCY
    /* through transparent objects the grid's fraction is a colour */
    sr_rgb tint = sr_rgb3(SR_R(1), SR_R(1), SR_R(1));
    if (ctx->nfilters && !l->shadowless) {
        tint = sr_light_filter(ctx, w, li, p, self, key);
        if (tint.r == 0 && tint.g == 0 && tint.b == 0)
            return sum;
        vis = SR_R(1);
    } else
#endif
    vis = l->shadowless ? SR_R(1) : sr_light_visibility(ctx, w, li, p, self, key);
    if (vis == 0)
        return sum;
    sr_area_ctx_init(&ac, ctx, w, li, p, self, key);
    if (l->orient)
        sr_orient_axes(l, p, &ac.a1, &ac.a2);
    /* the mean of the rows' means: no sum of more than n2 terms (fixed
     * point keeps its range on large grids) */
    for (u = 0; u < l->n1; u++) {
        sr_rgb row = sr_rgb3(0, 0, 0);
        for (v = 0; v < l->n2; v++)
            row = sr_rgb_add(row, shade(user, sr_sample_pos(&ac, u, v)));
        sum = sr_rgb_add(sum, sr_rgb_scale(row, sr_div(SR_R(1), sr_from_int(l->n2))));
    }
#if SR_ENABLE_TRANSPARENCY
    if (ctx->nfilters && !l->shadowless)
        return sr_rgb_mul(sr_rgb_scale(sum, sr_div(SR_R(1), sr_from_int(l->n1))), tint);
#endif
    return sr_rgb_scale(sum, sr_div(vis, sr_from_int(l->n1)));
}
#endif

sr_real sr_light_visibility(const sr_context *ctx, sr_worker *w, int li, sr_vec3 p,
                            const sr_shadow_self *self, const sr_sample_key *key)
{
    const sr_light *l = &ctx->lights[li];
    sr_area_ctx ac;
    sr_area_ctx_init(&ac, ctx, w, li, p, self, key);
    if (!l->area)
        return sr_trace_to(&ac, l->pos) ? SR_R(1) : SR_R(0);
#if SR_ENABLE_AREA_LIGHTS
    if (l->orient)
        sr_orient_axes(l, p, &ac.a1, &ac.a2);
    if (l->adaptive >= 0) {
        size_t bytes = ((size_t)l->n1 * (size_t)l->n2 + 7u) / 8u;
        sr_memzero(ac.done, bytes);
        sr_memzero(ac.lit, bytes);
        return sr_from_q30(sr_block(&ac, 0, 0, l->n1 - 1, l->n2 - 1, 0));
    }
#if SR_LANES
    if (l->plain_grid && sr_shadow_lanes_ok(&ac.sp, ctx))
    {
        w->stats.shadow_rays += (uint64_t)l->n1 * (uint64_t)l->n2;
        return sr_from_q30(sr_shadow_lanes_grid(&ac.sp, ctx, l, ac.last_occluder,
                                                &w->stats.occluder_cache_hits));
    }
#endif
    {
        uint32_t sum = 0;
        int u, v;
#if SR_ENABLE_GRID_CULL
        if (l->plain_grid && l->n1 > 1 && l->n2 > 1 && l->n1 * l->n2 >= SR_CULL_MIN_RAYS)
            /* the scalar path's culling, whole light and tiles (shadow_cull.c) */
            return sr_from_q30(sr_shadow_cull_grid(&ac.sp, ctx, l, ac.last_occluder, &w->stats.shadow_rays,
                                                   &w->stats.occluder_cache_hits));
#endif
        for (u = 0; u < l->n1; u++) {
            uint32_t row = 0;
            sr_vec3 su = sr_v3_scale_int(l->step1, u);   /* plain grid: per row */
            for (v = 0; v < l->n2; v++)
                if (sr_trace_sample(&ac, su, u, v))
                    row += l->wv[v];
            sum += row * l->wu[u];
        }
        return sr_from_q30(sum);
    }
#else
    return 0;   /* unreachable: the parser refuses area_light */
#endif
}

#if SR_ENABLE_TRANSPARENCY
/* The shadow ray toward s through transparent objects: black if an opaque
 * one blocks it, else what the transparent ones let through. */
static sr_rgb sr_filter_to(const sr_area_ctx *ac, sr_vec3 s)
{
    sr_vec3 d = sr_v3_sub(s, ac->p);
    sr_real dist = sr_v3_len(d);
    sr_ray r;
    int hit;
    ac->w->stats.shadow_rays++;
    if (!(dist > SR_SHADOW_TMIN * 2))
        return sr_rgb3(SR_R(1), SR_R(1), SR_R(1));
    r.o = ac->p;
    r.d = sr_v3_div(d, dist);
    if (ac->ctx->needs_inv_d)
        sr_ray_init(&r, r.o, r.d);
    hit = sr_shadow_blocked(&ac->sp, ac->ctx, &r, s, dist, ac->last_occluder);
    if (hit == 2)
        ac->w->stats.occluder_cache_hits++;
    if (hit)
        return sr_rgb3(0, 0, 0);
    return sr_shadow_filter(&ac->sp, ac->ctx, &r, dist);
}

sr_rgb sr_light_filter(const sr_context *ctx, sr_worker *w, int li, sr_vec3 p, const sr_shadow_self *self,
                       const sr_sample_key *key)
{
    const sr_light *l = &ctx->lights[li];
    sr_area_ctx ac;
    sr_area_ctx_init(&ac, ctx, w, li, p, self, key);
    if (!l->area)
        return sr_filter_to(&ac, l->pos);
#if SR_ENABLE_AREA_LIGHTS
    if (l->orient)
        sr_orient_axes(l, p, &ac.a1, &ac.a2);
    {
        /* the full grid with POV-Ray's quadrant weights (the parser refuses
         * adaptive lights in a scene with transparent objects): per row a
         * weighted sum of at most n2 samples of 2^-15 weights, then the
         * rows' (the same two-step sum as the opaque grid, in colour) */
        sr_rgb sum = sr_rgb3(0, 0, 0);
        int u, v;
        for (u = 0; u < l->n1; u++) {
            sr_rgb row = sr_rgb3(0, 0, 0);
            for (v = 0; v < l->n2; v++) {
                sr_rgb c = sr_filter_to(&ac, sr_sample_pos(&ac, u, v));
                row = sr_rgb_add(row, sr_rgb_scale(c, sr_from_q30((uint32_t)l->wv[v] << 15)));
            }
            sum = sr_rgb_add(sum, sr_rgb_scale(row, sr_from_q30((uint32_t)l->wu[u] << 15)));
        }
        return sum;
    }
#else
    return sr_rgb3(0, 0, 0);   /* unreachable: the parser refuses area_light */
#endif
}
#endif
