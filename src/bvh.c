/* bvh.c - building the bounding volume hierarchy over the bounded objects
 * (spheres, boxes) at init; scene_query.c walks it. Planes are unbounded and
 * always tested; scenes with few bounded objects use a flat loop. */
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
