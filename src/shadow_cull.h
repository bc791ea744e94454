/* shadow_cull.h - the scalar area-light grid's caster culling (the path of
 * fixed point, armhf and the boards; the host's float lanes cull in
 * shadow_lanes.c): before a full grid is traced from a shading point, the
 * casters that cannot meet any of its rays are dropped, and a point whose
 * every ray is decided already (no caster left and its own object cannot
 * block: all lit; its own object blocks every ray: all dark) traces none. */
#ifndef SR_SHADOW_CULL_H
#define SR_SHADOW_CULL_H

#include "shadow.h"

/* SR_ENABLE_GRID_CULL: on by default where an operating system runs (Linux,
 * macOS, Windows) or the target is 64-bit; a bare-metal image leaves it out
 * unless it asks for it (-DSR_ENABLE_GRID_CULL=1: about 5 KB of Cortex-M3
 * flash; on x86-64 it takes 8.7x fewer fixed-point instructions on
 * soft_16x16). The pixels are the same either way. */
#ifndef SR_ENABLE_GRID_CULL
#if defined(__linux__) || defined(__APPLE__) || defined(_WIN32) || UINTPTR_MAX > 0xffffffffu
#define SR_ENABLE_GRID_CULL 1
#else
#define SR_ENABLE_GRID_CULL 0
#endif
#endif

/* Grids of fewer rays are traced without culling: the test costs about as
 * much as a few rays (a board's 2x2 light stays as fast as it was). */
#define SR_CULL_MIN_RAYS 16

typedef enum sr_cull_verdict {
    SR_CULL_TRACE = 0,       /* trace the rays, testing only the casters kept */
    SR_CULL_ALL_LIT = 1,     /* every ray reaches its sample */
    SR_CULL_ALL_DARK = 2,    /* sp's own object blocks every ray */
    SR_CULL_ALL_BLOCKED = 3  /* the one caster kept blocks every ray */
} sr_cull_verdict;

/* casters of sp, as indices into sp->casters in their order */
typedef struct sr_cull_set {
    int n;
    uint8_t idx[SR_SHADOW_FLAT_MAX];
} sr_cull_set;

/* corner: the four corners of a parallelogram of the grid's samples, in
 * order around it (each sample in it within a few steps of rounding).
 * Keeps in `out`, in their order, the casters of `in` that are not
 * separated from the pyramid from sp->p over the parallelogram by 1/256 of
 * the scene's distances there (far more than any rounding of either math
 * moves a shadow test's roots: see shadow_cull.c), so the scalar test of a
 * dropped caster finds nothing for any of these rays. ALL_BLOCKED: one
 * sphere is kept and every ray enters it well inside (tmin, tmax).
 * A non-flat point (BVH) is only ever ALL_DARK or TRACE. */
sr_cull_verdict sr_shadow_cull(const sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner,
                               const sr_cull_set *in, sr_cull_set *out);

/* A plain light's full grid from sp->p (sr_light_visibility's scalar
 * loop): culled for the whole light, then per tile of 4x4 samples; the
 * rays of the tiles left undecided are traced as light.c traces them.
 * Returns the same sum (in 2^-30) and counts every sample in *rays. */
uint32_t sr_shadow_cull_grid(const sr_shadow_point *sp, const sr_context *ctx, const sr_light *l,
                             uint32_t *last, uint64_t *rays, uint64_t *cache_hits);

#endif
