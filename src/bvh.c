/* bvh.c - building the bounding volume hierarchy over the bounded objects
 * (spheres, boxes) at init; scene_query.c walks it. Planes are unbounded and
 * always tested; scenes with few bounded objects use a flat loop.
 *
 * Each inner node splits its objects where the surface area heuristic says:
 * the objects' centroids are sorted into SR_BVH_BINS bins along each axis,
 * and of the planes between bins the one with the least
 * area(left) * count(left) + area(right) * count(right) (the expected cost
 * of a ray that meets the node, up to a constant) wins. Nodes are laid out
 * depth first: the left child follows its parent. Deep in the tree (past
 * half of SR_BVH_MAX_DEPTH), or where the centroids coincide, the split is
 * at the median, which halves, so the depth stays bounded whatever the
 * scene. Small boards (32-bit targets), short of flash, split at the median
 * throughout: the tree only changes which boxes a ray visits, never what
 * it hits. */
#include "geom.h"
#include "bvh.h"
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

#if UINTPTR_MAX > 0xffffffffu
#define SR_BVH_SAH 1
#else
#define SR_BVH_SAH 0
#endif

#if SR_BVH_SAH
#define SR_BVH_BINS 16

/* A box's surface area (half of it), as a cost that orders splits: float
 * as it is; fixed point in integers, each extent scaled to the node's
 * largest one = 2^15 first, so any scene's areas and their products with
 * counts below 2^31 fit in 64 bits. */
#if SR_FIXED
typedef uint64_t sr_bvh_cost;
static sr_bvh_cost sr_bvh_area(sr_vec3 lo, sr_vec3 hi, sr_real emax)
{
    uint64_t e[3];
    int64_t d[3];
    int i;
    d[0] = (int64_t)hi.x - lo.x;
    d[1] = (int64_t)hi.y - lo.y;
    d[2] = (int64_t)hi.z - lo.z;
    for (i = 0; i < 3; i++)
        e[i] = d[i] <= 0 || emax <= 0 ? 0 : (uint64_t)d[i] * 32768u / (uint64_t)emax;
    return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}
#else
typedef sr_real sr_bvh_cost;
static sr_bvh_cost sr_bvh_area(sr_vec3 lo, sr_vec3 hi, sr_real emax)
{
    sr_real ex = hi.x - lo.x, ey = hi.y - lo.y, ez = hi.z - lo.z;
    (void)emax;
    return ex * ey + ey * ez + ez * ex;
}
#endif

static sr_real sr_axis_of(sr_vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

/* The bin of centroid c along [lo, lo + ext], ext > 0: 0 .. SR_BVH_BINS-1 */
static int sr_bvh_bin(sr_real c, sr_real lo, sr_real ext)
{
    int b;
#if SR_FIXED
    b = (int)(((int64_t)c - lo) * SR_BVH_BINS / ext);
#else
    b = (int)((c - lo) * (SR_R(SR_BVH_BINS) / ext));
#endif
    return b < 0 ? 0 : b >= SR_BVH_BINS ? SR_BVH_BINS - 1 : b;
}

static void sr_box_grow(sr_vec3 *lo, sr_vec3 *hi, sr_vec3 a, sr_vec3 b)
{
    *lo = sr_v3(sr_min(lo->x, a.x), sr_min(lo->y, a.y), sr_min(lo->z, a.z));
    *hi = sr_v3(sr_max(hi->x, b.x), sr_max(hi->y, b.y), sr_max(hi->z, b.z));
}

/* The SAH split of idx[0..count): its axis and the number of bins on the
 * left (1 .. SR_BVH_BINS-1); 0 when every centroid shares one bin on
 * every axis (no plane separates them). */
static int sr_bvh_sah(const sr_object *objs, const uint32_t *idx, int count, sr_vec3 clo, sr_vec3 chi,
                      sr_real emax, int *axis_out)
{
    int axis, best = 0, i, b;
    sr_bvh_cost best_cost = 0;
    for (axis = 0; axis < 3; axis++) {
        sr_real lo = sr_axis_of(clo, axis), ext = sr_axis_of(chi, axis) - lo;
        sr_vec3 blo[SR_BVH_BINS], bhi[SR_BVH_BINS], alo = sr_v3(0, 0, 0), ahi = alo;
        sr_bvh_cost right_area[SR_BVH_BINS];
        int n[SR_BVH_BINS], right_n[SR_BVH_BINS], left_n = 0, seen = 0;
        if (!(ext > 0))
            continue;
        for (b = 0; b < SR_BVH_BINS; b++)
            n[b] = 0;
        for (i = 0; i < count; i++) {
            const sr_object *o = &objs[idx[i]];
            sr_vec3 a, c;
            sr_object_bounds(o, &a, &c);
            b = sr_bvh_bin(sr_centroid(o, axis), lo, ext);
            if (n[b]++ == 0) {
                blo[b] = a;
                bhi[b] = c;
            } else {
                sr_box_grow(&blo[b], &bhi[b], a, c);
            }
        }
        /* sweep from the right: right_*[b] covers bins b .. BINS-1 */
        for (b = SR_BVH_BINS - 1; b > 0; b--) {
            right_n[b] = (b + 1 < SR_BVH_BINS ? right_n[b + 1] : 0) + n[b];
            if (n[b]) {
                if (!seen)
                    alo = blo[b], ahi = bhi[b];
                else
                    sr_box_grow(&alo, &ahi, blo[b], bhi[b]);
                seen = 1;
            }
            right_area[b] = seen ? sr_bvh_area(alo, ahi, emax) : 0;
        }
        seen = 0;
        for (b = 1; b < SR_BVH_BINS; b++) {
            sr_bvh_cost cost;
            if (n[b - 1]) {
                if (!seen)
                    alo = blo[b - 1], ahi = bhi[b - 1];
                else
                    sr_box_grow(&alo, &ahi, blo[b - 1], bhi[b - 1]);
                seen = 1;
            }
            left_n += n[b - 1];
            if (left_n == 0 || right_n[b] == 0)
                continue;
            cost = sr_bvh_area(alo, ahi, emax) * (sr_bvh_cost)left_n + right_area[b] * (sr_bvh_cost)right_n[b];
            if (!best || cost < best_cost) {
                best = b;
                best_cost = cost;
                *axis_out = axis;
            }
        }
    }
    return best;
}

#endif

/* Builds the subtree over idx[first..first+count) at node *next, split by
 * the SAH (near the root) or at the median (deep down). */
static int sr_bvh_build_node(sr_context *ctx, uint32_t first, int count, int depth)
{
    int me = ctx->bvh_nodes++;
    sr_bvh_node *node = &ctx->bvh[me];
    sr_vec3 lo, hi, clo, chi;
    int i, axis, split, bins;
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
    split = count / 2;
#if SR_BVH_SAH
    bins = depth < SR_BVH_MAX_DEPTH / 2
               ? sr_bvh_sah(ctx->objects, ctx->bvh_index + first, count, clo, chi,
                            sr_max(hi.x - lo.x, sr_max(hi.y - lo.y, hi.z - lo.z)), &axis)
               : 0;
    if (bins) {
        /* partition: the objects of bins below `bins` first, in order */
        uint32_t *idx = ctx->bvh_index + first;
        sr_real c0 = sr_axis_of(clo, axis), ext = sr_axis_of(chi, axis) - c0;
        int j = 0;
        for (i = 0; i < count; i++)
            if (sr_bvh_bin(sr_centroid(&ctx->objects[idx[i]], axis), c0, ext) < bins) {
                uint32_t t = idx[i];
                int k;
                for (k = i; k > j; k--)   /* keep the order within each side */
                    idx[k] = idx[k - 1];
                idx[j++] = t;
            }
        split = j;
    } else {
        sr_sort_by_axis(ctx->objects, ctx->bvh_index + first, count, axis);
    }
#else
    bins = 0;
    (void)bins;
    sr_sort_by_axis(ctx->objects, ctx->bvh_index + first, count, axis);
#endif
    node->count = 0;
    node->axis = (uint16_t)axis;
    sr_bvh_build_node(ctx, first, split, depth + 1);
    ctx->bvh[me].first = (uint32_t)ctx->bvh_nodes;
    sr_bvh_build_node(ctx, first + (uint32_t)split, count - split, depth + 1);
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
