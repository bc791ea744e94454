/* shade.h - trace a ray through the scene and shade what it hits. */
#ifndef SR_SHADE_H
#define SR_SHADE_H

#include "light.h"

/* The colour seen along r (primary ray), reflections included, as POV-Ray
 * computes it: nothing is clamped here. */
sr_rgb sr_trace(const sr_context *ctx, sr_worker *w, const sr_ray *r, const sr_sample_key *key);

#endif
