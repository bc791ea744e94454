/* shadow_cull.h - the scalar area-light grid's caster culling (the path of
 * fixed point, armhf and the boards; the host's float lanes cull in
 * shadow_lanes.c): before a full grid is traced from a shading point, the
 * casters that cannot meet any of its rays are dropped, and a point whose
 * every ray is decided already (no caster left and its own object cannot
 * block: all lit; its own object blocks every ray: all dark) traces none. */
#ifndef SR_SHADOW_CULL_H
#define SR_SHADOW_CULL_H

#include "shadow.h"

/* Grids of fewer rays are traced without culling: the test costs about as
 * much as a few rays (a board's 2x2 light stays as fast as it was). */
#define SR_CULL_MIN_RAYS 16

typedef enum sr_cull_verdict {
    SR_CULL_TRACE = 0,       /* trace the rays (sp keeps the casters that may block) */
    SR_CULL_ALL_LIT = 1,     /* every ray reaches its sample */
    SR_CULL_ALL_DARK = 2     /* sp's own object blocks every ray */
} sr_cull_verdict;

/* corner: the four corners of the parallelogram the grid's samples lie in,
 * in order around it (each sample within a few steps of rounding of it).
 * Drops from sp->casters, keeping their order, every sphere and plane that
 * is separated from the pyramid from sp->p over the parallelogram by 1/16
 * of the scene's distances there (far more than any rounding of either
 * math moves a shadow test's roots, so the scalar test would have found
 * nothing). Every answer of sr_shadow_blocked for the grid's samples, and
 * every update of the last-occluder cache, stays what it was. */
sr_cull_verdict sr_shadow_cull(sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner);

#endif
