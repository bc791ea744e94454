/* shadow_lanes.h - four shadow rays from one shading point at once: the
 * rows of a full area-light grid on the host (lanes.h). Each lane's answer
 * is sr_shadow_blocked's for the same sample, bit for bit. */
#ifndef SR_SHADOW_LANES_H
#define SR_SHADOW_LANES_H

#include "lanes.h"
#include "shadow.h"

#if SR_LANES

/* Can sp's rays go four at a time? Its casters must be a flat table of
 * spheres and planes (boxes and the BVH take the scalar path). */
int sr_shadow_lanes_ok(const sr_shadow_point *sp, const sr_context *ctx);

/* The casters the lanes test: sp's, less those that cannot block any ray
 * toward the light's parallelogram. */
typedef struct sr_lane_casters {
    int n;
    uint8_t idx[SR_SHADOW_FLAT_MAX];   /* into sp->casters, in their order */
} sr_lane_casters;

/* corner: NULL (every caster), or the four corners of the parallelogram
 * the samples lie in, in order around it. A caster is dropped only when a
 * face of the pyramid from sp->p over the parallelogram separates it from
 * the pyramid by 1/64 of the scene's distances: every shadow ray's segment
 * lies in the pyramid, and float rounding moves the scalar test's roots by
 * far less than that, so the scalar test would have found nothing. */
void sr_shadow_lanes_casters(const sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner,
                             sr_lane_casters *lc);

/* The rays from sp->p toward the samples s, in the lanes set in `valid`
 * (bit k: lane k): the bits of the lanes whose ray reaches its sample.
 * *last is the last-occluder cache (tried first, updated); *cache_hits
 * counts the lanes it answered. */
unsigned sr_shadow_lanes(const sr_shadow_point *sp, const sr_context *ctx, const sr_lane_casters *lc,
                         const sr_v3x4 *s, unsigned valid, uint32_t *last, uint64_t *cache_hits);

/* A plain light's full grid (sr_light_visibility) from sp->p, four samples
 * of a row at a time: the same sample points as sr_sample_pos
 * (grid_origin + (step1 u + step2 v)) and the same weights as the scalar
 * loop, so the same sum (in 2^-30). */
uint32_t sr_shadow_lanes_grid(const sr_shadow_point *sp, const sr_context *ctx, const sr_light *l,
                              uint32_t *last, uint64_t *cache_hits);

#endif

#endif
