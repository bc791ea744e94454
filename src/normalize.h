/* normalize.h - fixed point: scale the scene to a well-represented size. */
#ifndef SR_NORMALIZE_H
#define SR_NORMALIZE_H

#include "scene.h"

/* Fixed point: multiply every position and length by 2^k so the scene's
 * geometry spans [8, 16) units (less when a far light needs it);
 * ctx->scale_log2 = k. Float: nothing (k = 0). SR_ERR_RANGE with line:col
 * in err for a sphere that shrinks to nothing (a radius below one step) or
 * a light too far from a small scene. */
sr_status sr_scene_normalize(sr_context *ctx, sr_error *err);

#endif
