/* normalize.h - fixed point: scale the scene to a well-represented size. */
#ifndef SR_NORMALIZE_H
#define SR_NORMALIZE_H

#include "scene.h"

/* Fixed point: multiply every position and length by 2^k so the scene spans
 * [8, 16) units; ctx->scale_log2 = k. Float: nothing (k = 0). Returns 0,
 * or the line of a sphere that shrinks to nothing (a radius below one step). */
int sr_scene_normalize(sr_context *ctx);

#endif
