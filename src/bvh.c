/* bvh.c - bounding volume hierarchy over spheres and boxes, and the scene
 * queries (nearest hit, any occluder) that use it. Planes are unbounded and
 * always tested; scenes with few bounded objects use a flat loop. */
#include "geom.h"
#include "bvh.h"
#include "shadow.h"
#include "util.h"

static sr_real sr_centroid(const sr_object *o, int axis)
{
    sr_vec3 lo, hi;
    sr_object_bounds(o, &lo, &hi);
    return axis == 0 ? (lo.x + hi.x) / 2 : axis == 1 ? (lo.y + hi.y) / 2 : (lo.z + hi.z) / 2;
}

/* Moves idx[root] down the max-heap idx[0..n) ordered by centroid. */
static void sr_sift_down(const sr_object *objs, uint32_t *idx, int root, int n, int axis)
{
    for (;;) {
        int child = 2 * root + 1;
        uint32_t t;
        if (child >= n)
            return;
        if (child + 1 < n && sr_centroid(&objs[idx[child]], axis) < sr_centroid(&objs[idx[child + 1]], axis))
            child++;
        if (!(sr_centroid(&objs[idx[root]], axis) < sr_centroid(&objs[idx[child]], axis)))
            return;
        t = idx[root];
        idx[root] = idx[child];
        idx[child] = t;
        root = child;
    }
}

/* In-place heapsort of idx[0..n) by centroid along axis: no recursion,
 * no extra memory, O(n log n) whatever the input. */
static void sr_sort_by_axis(const sr_object *objs, uint32_t *idx, int n, int axis)
{
    int i;
    for (i = n / 2 - 1; i >= 0; i--)
        sr_sift_down(objs, idx, i, n, axis);
    for (i = n - 1; i > 0; i--) {
        uint32_t t = idx[0];
        idx[0] = idx[i];
        idx[i] = t;
        sr_sift_down(objs, idx, 0, i, axis);
    }
}

/* Builds the subtree over idx[first..first+count) at node *next; the split
 * is at the median, so the depth is about log2(count) + 1. */
static int sr_bvh_build_node(sr_context *ctx, uint32_t first, int count, int depth)
{
    int me = ctx->bvh_nodes++;
    sr_bvh_node *node = &ctx->bvh[me];
    sr_vec3 lo, hi, clo, chi;
    int i, axis;
    sr_real ex, ey, ez;
    sr_object_bounds(&ctx->objects[ctx->bvh_index[first]], &lo, &hi);
    clo = chi = sr_v3(sr_centroid(&ctx->objects[ctx->bvh_index[first]], 0),
                      sr_centroid(&ctx->objects[ctx->bvh_index[first]], 1),
                      sr_centroid(&ctx->objects[ctx->bvh_index[first]], 2));
    for (i = 1; i < count; i++) {
        const sr_object *o = &ctx->objects[ctx->bvh_index[first + (uint32_t)i]];
        sr_vec3 a, b, c;
        sr_object_bounds(o, &a, &b);
        lo = sr_v3(sr_min(lo.x, a.x), sr_min(lo.y, a.y), sr_min(lo.z, a.z));
        hi = sr_v3(sr_max(hi.x, b.x), sr_max(hi.y, b.y), sr_max(hi.z, b.z));
        c = sr_v3(sr_centroid(o, 0), sr_centroid(o, 1), sr_centroid(o, 2));
        clo = sr_v3(sr_min(clo.x, c.x), sr_min(clo.y, c.y), sr_min(clo.z, c.z));
        chi = sr_v3(sr_max(chi.x, c.x), sr_max(chi.y, c.y), sr_max(chi.z, c.z));
    }
    node->lo = lo;
    node->hi = hi;
    if (count <= SR_BVH_LEAF_SIZE || depth >= SR_BVH_MAX_DEPTH) {
        node->first = first;
        node->count = (uint16_t)count;
        return 0;
    }
    ex = chi.x - clo.x;
    ey = chi.y - clo.y;
    ez = chi.z - clo.z;
    axis = (ex >= ey && ex >= ez) ? 0 : (ey >= ez ? 1 : 2);
    sr_sort_by_axis(ctx->objects, ctx->bvh_index + first, count, axis);
    node->count = 0;
    node->axis = (uint16_t)axis;
    sr_bvh_build_node(ctx, first, count / 2, depth + 1);
    ctx->bvh[me].first = (uint32_t)ctx->bvh_nodes;
    sr_bvh_build_node(ctx, first + (uint32_t)(count / 2), count - count / 2, depth + 1);
    return 0;
}

int sr_bvh_build(sr_context *ctx, uint32_t *bounded, int n)
{
    ctx->bvh = (sr_bvh_node *)sr_arena_alloc(&ctx->arena, sizeof(sr_bvh_node) * (size_t)(2 * n));
    if (!ctx->bvh)
        return -1;
    ctx->bvh_index = bounded;
    ctx->bvh_nodes = 0;
    return sr_bvh_build_node(ctx, 0, n, 0);
}

/* Narrow [tmin, tmax] to one slab of a node's box. An axis the ray runs
 * parallel to is no constraint while the origin is inside the slab, its
 * faces included (as in the box test: (hi - o) * 1/d would be 0 * big). */
static int sr_slab(sr_real lo, sr_real hi, sr_real o, sr_real d, sr_real inv, sr_real *tmin, sr_real *tmax)
{
    sr_real t1, t2;
    if (sr_abs(d) < SR_PARALLEL_EPS)
        return o >= lo && o <= hi;
    t1 = sr_smul(lo - o, inv);
    t2 = sr_smul(hi - o, inv);
    *tmin = sr_max(*tmin, sr_min(t1, t2));
    *tmax = sr_min(*tmax, sr_max(t1, t2));
    return *tmin <= *tmax;
}

static int sr_node_hit(const sr_bvh_node *n, const sr_ray *r, sr_real tmin, sr_real tmax)
{
    return sr_slab(n->lo.x, n->hi.x, r->o.x, r->d.x, r->inv_d.x, &tmin, &tmax) &&
           sr_slab(n->lo.y, n->hi.y, r->o.y, r->d.y, r->inv_d.y, &tmin, &tmax) &&
           sr_slab(n->lo.z, n->hi.z, r->o.z, r->d.z, r->inv_d.z, &tmin, &tmax);
}

#define SR_BVH_STACK (SR_BVH_MAX_DEPTH + 2)

int sr_scene_nearest(const sr_context *ctx, const sr_ray *r, int skip, sr_hit *hit)
{
    sr_real best = SR_T_FAR;
    sr_hit h;
    int i;
    hit->obj = -1;
    for (i = 0; i < ctx->nplanes; i++) {
        int oi = (int)ctx->planes[i];
        if (oi != skip && sr_object_intersect(&ctx->objects[oi], r, SR_RAY_TMIN, best, &h)) {
            best = h.t;
            *hit = h;
            hit->obj = oi;
        }
    }
    if (!ctx->bvh) {
        for (i = 0; i < ctx->nbounded; i++) {
            int oi = (int)ctx->bounded[i];
            if (oi != skip && sr_object_intersect(&ctx->objects[oi], r, SR_RAY_TMIN, best, &h)) {
                best = h.t;
                *hit = h;
                hit->obj = oi;
            }
        }
    } else {
        uint32_t stack[SR_BVH_STACK];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            const sr_bvh_node *n = &ctx->bvh[stack[--sp]];
            if (!sr_node_hit(n, r, SR_RAY_TMIN, best))
                continue;
            if (n->count) {
                uint32_t k;
                for (k = 0; k < n->count; k++) {
                    int oi = (int)ctx->bvh_index[n->first + k];
                    if (oi != skip && sr_object_intersect(&ctx->objects[oi], r, SR_RAY_TMIN, best, &h)) {
                        best = h.t;
                        *hit = h;
                        hit->obj = oi;
                    }
                }
            } else {
                /* visit the child on the ray's near side first */
                uint32_t left = (uint32_t)(n - ctx->bvh) + 1u, right = n->first;
                sr_real d = n->axis == 0 ? r->d.x : n->axis == 1 ? r->d.y : r->d.z;
                if (sp + 2 > SR_BVH_STACK)
                    continue;   /* cannot happen: depth is bounded at build */
                if (d < 0) {
                    stack[sp++] = left;
                    stack[sp++] = right;
                } else {
                    stack[sp++] = right;
                    stack[sp++] = left;
                }
            }
        }
    }
    return hit->obj >= 0;
}

/* A sphere as a shadow caster, without per-point constants (the BVH path). */
static inline int sr_sphere_blocks(const sr_object *o, const sr_ray *r, sr_real tmax)
{
    sr_vec3 f = sr_v3_sub(r->o, o->g.sphere.centre);
    sr_wide r2 = sr_wmul(o->g.sphere.radius, o->g.sphere.radius);
    return sr_sphere_any_hit(f, sr_v3_dotw(f, f) - r2, r2, 0, r->d, tmax);
}

static int sr_blocks(const sr_context *ctx, int oi, const sr_ray *r, sr_real tmax)
{
    sr_hit h;
    const sr_object *o = &ctx->objects[oi];
    if (o->no_shadow)
        return 0;
    if (o->type == SR_OBJ_SPHERE)
        return sr_sphere_blocks(o, r, tmax);
    return sr_object_intersect(o, r, SR_SHADOW_TMIN, tmax, &h);
}

/* Is anything opaque between the ray origin and distance tmax? Tries the
 * light's last occluder first: it uses the same test as the full search, so
 * the answer (and the pixel) does not depend on what was rendered before. */
int sr_scene_occluded(const sr_context *ctx, const sr_ray *r, sr_real tmax, int skip, uint32_t *last)
{
    int i;
    tmax = tmax - SR_SHADOW_TMIN;
    if (*last && (int)(*last - 1) != skip && sr_blocks(ctx, (int)(*last - 1), r, tmax))
        return 2;
    for (i = 0; i < ctx->nplanes; i++) {
        int oi = (int)ctx->planes[i];
        if (oi != skip && sr_blocks(ctx, oi, r, tmax)) {
            *last = (uint32_t)oi + 1u;
            return 1;
        }
    }
    if (!ctx->bvh) {
        for (i = 0; i < ctx->nbounded; i++) {
            int oi = (int)ctx->bounded[i];
            if (oi != skip && sr_blocks(ctx, oi, r, tmax)) {
                *last = (uint32_t)oi + 1u;
                return 1;
            }
        }
    } else {
        uint32_t stack[SR_BVH_STACK];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            const sr_bvh_node *n = &ctx->bvh[stack[--sp]];
            if (!sr_node_hit(n, r, SR_SHADOW_TMIN, tmax))
                continue;
            if (n->count) {
                uint32_t k;
                for (k = 0; k < n->count; k++) {
                    int oi = (int)ctx->bvh_index[n->first + k];
                    if (oi != skip && sr_blocks(ctx, oi, r, tmax)) {
                        *last = (uint32_t)oi + 1u;
                        return 1;
                    }
                }
            } else if (sp + 2 <= SR_BVH_STACK) {
                stack[sp++] = n->first;
                stack[sp++] = (uint32_t)(n - ctx->bvh) + 1u;
            }
        }
    }
    return 0;
}
