/* bvh.h - building the bounding volume hierarchy at init. */
#ifndef SR_BVH_H
#define SR_BVH_H

#include "scene.h"

/* Builds ctx->bvh over the n object indices in `bounded` (reordered in
 * place). -1 if the memory block is too small. */
int sr_bvh_build(sr_context *ctx, uint32_t *bounded, int n);

#endif
