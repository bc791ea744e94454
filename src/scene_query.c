/* scene_query.c - the nearest hit and the any-hit shadow query over the
 * whole scene. Both run the same walk: the planes, then the bounded
 * objects, through the BVH if the scene has one, else as a flat list. */
#include "lanes.h"
#include "scene_query.h"
#include "util.h"

/* One query in flight. Nearest: tmax shrinks to the best hit so far, and
 * the walk never stops early. Any-hit: the first blocker stops it. */
typedef struct sr_query {
    const sr_context *ctx;
    const sr_ray *r;
    sr_real tmin, tmax;
    int skip;
    int any;                 /* 1: any-hit (shadow), 0: nearest */
    int found;               /* the object found, + 1; 0: none */
    sr_hit hit;              /* nearest: the best hit so far */
} sr_query;

/* A sphere as a shadow caster, without per-point constants (shadow.c has
 * the flat path with them). */
static SR_HOT_INLINE int sr_sphere_blocks(const sr_object *o, const sr_ray *r, sr_real tmax)
{
    sr_vec3 f = sr_v3_sub(r->o, o->g.sphere.centre);
    sr_wide r2 = sr_wmul(o->g.sphere.radius, o->g.sphere.radius);
    return sr_sphere_any_hit(f, sr_v3_dotw(f, f) - r2, r2, 0, r->d, tmax);
}

static SR_HOT_INLINE int sr_blocks(const sr_context *ctx, int oi, const sr_ray *r, sr_real tmax)
{
    sr_hit h;
    const sr_object *o = &ctx->objects[oi];
    if (o->no_shadow)
        return 0;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        return sr_sphere_blocks(o, r, tmax);
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
    case SR_OBJ_DISC:
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    return sr_object_intersect(o, r, SR_SHADOW_TMIN, tmax, &h);
}

/* Tests object oi; 1: the query is answered (a blocker was found). */
static SR_HOT_INLINE int sr_query_object(sr_query *q, int oi)
{
    sr_hit h;
    if (oi == q->skip)
        return 0;
    if (q->any) {
        if (!sr_blocks(q->ctx, oi, q->r, q->tmax))
            return 0;
        q->found = oi + 1;
        return 1;
    }
    if (sr_object_intersect(&q->ctx->objects[oi], q->r, q->tmin, q->tmax, &h)) {
        q->tmax = h.t;
        q->hit = h;
        q->found = oi + 1;
    }
    return 0;
}

static SR_HOT_INLINE int sr_query_list(sr_query *q, const uint32_t *idx, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (sr_query_object(q, (int)idx[i]))
            return 1;
    return 0;
}

/* Narrow [tmin, tmax] to one slab of a node's box. An axis the ray runs
 * parallel to is no constraint while the origin is inside the slab, its
 * faces included (as in the box test: (hi - o) * 1/d would be 0 * big). */
static SR_HOT_INLINE int sr_slab(sr_real lo, sr_real hi, sr_real o, sr_real d, sr_real inv, sr_real *tmin,
                                 sr_real *tmax)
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

static SR_HOT_INLINE int sr_node_hit(const sr_bvh_node *n, const sr_ray *r, sr_real tmin, sr_real tmax,
                                     sr_real *entry)
{
    if (!(sr_slab(n->lo.x, n->hi.x, r->o.x, r->d.x, r->inv_d.x, &tmin, &tmax) &&
          sr_slab(n->lo.y, n->hi.y, r->o.y, r->d.y, r->inv_d.y, &tmin, &tmax) &&
          sr_slab(n->lo.z, n->hi.z, r->o.z, r->d.z, r->inv_d.z, &tmin, &tmax)))
        return 0;
    *entry = tmin;
    return 1;
}

#if SR_LANES
/* The ray as the node test wants it, x, y, z in lanes 0-2: origin, 1/d,
 * and which axes are parallel. Lane 3 is a slab no ray leaves: origin 0
 * in [-1, 1], 1/d = 1e30 (entry -1e30, exit 1e30). */
typedef struct sr_node_ray {
    sr_f4 o, inv;
    sr_m4 par;
    int any_par;             /* some axis is parallel */
} sr_node_ray;

static void sr_node_ray_init(sr_node_ray *nr, const sr_ray *r)
{
    const sr_f4 eps = sr_f4_all(SR_PARALLEL_EPS);
    sr_f4 d = { r->d.x, r->d.y, r->d.z, 0 };
    sr_f4 o = { r->o.x, r->o.y, r->o.z, 0 };
    sr_f4 inv = { r->inv_d.x, r->inv_d.y, r->inv_d.z, SR_R(1e30) };
    nr->o = o;
    nr->inv = inv;
    nr->par = (sr_f4_abs(d) < eps) & (sr_m4){ -1, -1, -1, 0 };
    nr->any_par = sr_m4_bits(nr->par) != 0;
}

/* sr_node_hit with the three slabs side by side: the same products and
 * the same min/max per axis, then the largest entry against the smallest
 * exit. The order in which the scalar test narrows [tmin, tmax] does not
 * change that answer, so both give the same boolean. The loads' lanes 3
 * (hi.x and the node's `first`) are replaced by the slab [-1, 1] before
 * any arithmetic (`first` read as a float is subnormal: a microcode assist
 * on x86 in every operation that touched it). */
static SR_HOT_INLINE int sr_node_hit4(const sr_bvh_node *n, const sr_node_ray *nr, sr_real tmin, sr_real tmax,
                                      sr_real *entry)
{
    const sr_m4 xyz = { -1, -1, -1, 0 };
    const sr_f4 lo3 = { 0, 0, 0, SR_R(-1) }, hi3 = { 0, 0, 0, SR_R(1) };
    sr_f4 lo, hi, t1, t2, tn, tf;
    sr_memcopy(&lo, &n->lo, sizeof lo);
    sr_memcopy(&hi, &n->hi, sizeof hi);
    lo = (sr_f4)(((sr_m4)lo & xyz) | (sr_m4)lo3);
    hi = (sr_f4)(((sr_m4)hi & xyz) | (sr_m4)hi3);
    t1 = (lo - nr->o) * nr->inv;
    t2 = (hi - nr->o) * nr->inv;
    tn = sr_f4_min(t1, t2);
    tf = sr_f4_max(t1, t2);
    if (nr->any_par) {
        /* a parallel axis: no constraint if the origin is in the slab,
         * faces included; else a miss */
        const sr_f4 big = sr_f4_all(SR_REAL_MAX);
        if (sr_m4_bits(nr->par & ((nr->o < lo) | (nr->o > hi))))
            return 0;
        tn = sr_f4_select(nr->par, -big, tn);
        tf = sr_f4_select(nr->par, big, tf);
    }
    tmin = sr_max(sr_max(tmin, tn[0]), sr_max(tn[1], tn[2]));
    tmax = sr_min(sr_min(tmax, tf[0]), sr_min(tf[1], tf[2]));
    *entry = tmin;
    return tmin <= tmax;
}
#endif

#define SR_BVH_STACK (SR_BVH_MAX_DEPTH + 2)

/* Does the ray meet node i's box within [tmin, tmax]? *entry: where it
 * enters (tmin at the latest). */
#if SR_LANES
#define SR_NODE_HIT(i, entry) sr_node_hit4(&ctx->bvh[i], &nr, q->tmin, q->tmax, (entry))
#else
#define SR_NODE_HIT(i, entry) sr_node_hit(&ctx->bvh[i], q->r, q->tmin, q->tmax, (entry))
#endif

#if UINTPTR_MAX > 0xffffffffu
/* Depth first over the nodes whose box the ray meets within [tmin, tmax].
 * Both children of an inner node are tested there, and the walk goes on
 * into the one the ray enters first, the other kept with its entry
 * distance: nearest skips it if a hit nearer than that was found
 * meanwhile (tmax shrinks), any-hit meets the casters near its origin
 * first. Either order gives the same nearest hit and the same verdict. */
static SR_HOT_INLINE int sr_query_bvh(sr_query *q)
{
    const sr_context *ctx = q->ctx;
    uint32_t stack[SR_BVH_STACK];
    sr_real stack_t[SR_BVH_STACK];
    uint32_t cur = 0;
    sr_real t;
    int sp = 0;
#if SR_LANES
    sr_node_ray nr;
    sr_node_ray_init(&nr, q->r);
#endif
    if (!SR_NODE_HIT(0, &t))
        return 0;
    for (;;) {
        const sr_bvh_node *n = &ctx->bvh[cur];
        if (n->count) {
            if (sr_query_list(q, ctx->bvh_index + n->first, n->count))
                return 1;
        } else {
            uint32_t left = cur + 1u, right = n->first;
            sr_real tl = 0, tr = 0;
            int hl = SR_NODE_HIT(left, &tl), hr = SR_NODE_HIT(right, &tr);
            if (hl && hr) {
                if (sp >= SR_BVH_STACK)
                    return 0;   /* cannot happen: depth is bounded at build */
                if (tr < tl) {
                    stack[sp] = left;
                    stack_t[sp++] = tl;
                    cur = right;
                } else {
                    stack[sp] = right;
                    stack_t[sp++] = tr;
                    cur = left;
                }
                continue;
            }
            if (hl || hr) {
                cur = hl ? left : right;
                continue;
            }
        }
        /* the next node kept, unless a nearer hit has been found since */
        do {
            if (sp == 0)
                return 0;
            cur = stack[--sp];
        } while (stack_t[sp] > q->tmax);
    }
}
#else
/* Small boards (32-bit targets), short of flash and stack: the compact walk,
 * each node tested when it is popped. Nearest visits the child on the
 * ray's near side first, so tmax shrinks early; any-hit the left one first.
 * The same nearest hit and the same verdict as the walk above. */
static SR_HOT_INLINE int sr_query_bvh(sr_query *q)
{
    const sr_context *ctx = q->ctx;
    uint32_t stack[SR_BVH_STACK];
    sr_real t;
    int sp = 0;
#if SR_LANES
    sr_node_ray nr;
    sr_node_ray_init(&nr, q->r);
#endif
    stack[sp++] = 0;
    while (sp > 0) {
        uint32_t cur = stack[--sp], left, right;
        const sr_bvh_node *n = &ctx->bvh[cur];
        if (!SR_NODE_HIT(cur, &t))
            continue;
        if (n->count) {
            if (sr_query_list(q, ctx->bvh_index + n->first, n->count))
                return 1;
            continue;
        }
        if (sp + 2 > SR_BVH_STACK)
            continue;   /* cannot happen: depth is bounded at build */
        left = cur + 1u;
        right = n->first;
        if (!q->any && (n->axis == 0 ? q->r->d.x : n->axis == 1 ? q->r->d.y : q->r->d.z) < 0) {
            stack[sp++] = left;
            stack[sp++] = right;
        } else {
            stack[sp++] = right;
            stack[sp++] = left;
        }
    }
    return 0;
}
#endif

static SR_HOT_INLINE void sr_query_scene(sr_query *q)
{
    if (sr_query_list(q, q->ctx->planes, q->ctx->nplanes))
        return;
    if (SR_ENABLE_BVH && q->ctx->bvh)
        sr_query_bvh(q);
    else
        sr_query_list(q, q->ctx->bounded, q->ctx->nbounded);
}

int sr_scene_nearest(const sr_context *ctx, const sr_ray *r, int skip, sr_hit *hit)
{
    sr_query q;
    q.ctx = ctx;
    q.r = r;
    q.tmin = SR_RAY_TMIN;
    q.tmax = SR_T_FAR;
    q.skip = skip;
    q.any = 0;
    q.found = 0;
    sr_query_scene(&q);
    if (!q.found) {
        hit->obj = -1;
        return 0;
    }
    *hit = q.hit;
    hit->obj = q.found - 1;
    return 1;
}

int sr_scene_occluded(const sr_context *ctx, const sr_ray *r, sr_real tmax, int skip, uint32_t *last)
{
    sr_query q;
    tmax = tmax - SR_SHADOW_TMIN;
    if (*last && (int)(*last - 1) != skip && sr_blocks(ctx, (int)(*last - 1), r, tmax))
        return 2;
    q.ctx = ctx;
    q.r = r;
    q.tmin = SR_SHADOW_TMIN;
    q.tmax = tmax;
    q.skip = skip;
    q.any = 1;
    q.found = 0;
    sr_query_scene(&q);
    if (!q.found)
        return 0;
    *last = (uint32_t)q.found;
    return 1;
}
