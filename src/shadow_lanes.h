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

/* The rays from sp->p toward the samples s, in the lanes set in `valid`
 * (bit k: lane k): the bits of the lanes whose ray reaches its sample.
 * *last is the last-occluder cache (tried first, updated); *cache_hits
 * counts the lanes it answered. */
unsigned sr_shadow_lanes(const sr_shadow_point *sp, const sr_context *ctx, const sr_v3x4 *s, unsigned valid,
                         uint32_t *last, uint64_t *cache_hits);

#endif

#endif
