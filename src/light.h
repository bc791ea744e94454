/* light.h - how much of a light reaches a point: shadow rays, area grids. */
#ifndef SR_LIGHT_H
#define SR_LIGHT_H

#include "geom.h"
#include "shadow.h"

/* What identifies a shading point to the random streams (jitter). */
typedef struct sr_sample_key {
    uint32_t x, y, sample, level;
} sr_sample_key;

/* Fraction of light li that reaches p (0..1), casting shadow rays.
 * self: the object p lies on and the side it is seen from (NULL: none). */
sr_real sr_light_visibility(const sr_context *ctx, sr_worker *w, int li, sr_vec3 p,
                            const sr_shadow_self *self, const sr_sample_key *key);

#if SR_ENABLE_TRANSPARENCY
/* In a scene with transparent objects: the colour of light li that reaches
 * p (0..1 per channel), through the transparent objects (transparency.c). */
sr_rgb sr_light_filter(const sr_context *ctx, sr_worker *w, int li, sr_vec3 p, const sr_shadow_self *self,
                       const sr_sample_key *key);
#endif

/* area_illumination: the grid's shadow fraction at p times the mean over all
 * grid samples of shade(user, sample position). */
typedef sr_rgb (*sr_sample_shader)(void *user, sr_vec3 sample_pos);
sr_rgb sr_light_area_illuminate(const sr_context *ctx, sr_worker *w, int li, sr_vec3 p,
                                const sr_shadow_self *self, const sr_sample_key *key, sr_sample_shader shade,
                                void *user);

/* `orient`: the light's axes turned to face p (POV-Ray's frame, both axes
 * as long as axis1). */
void sr_orient_axes(const sr_light *l, sr_vec3 p, sr_vec3 *a1, sr_vec3 *a2);

/* Init-time: the full grid's per-axis weights into the arena. */
int sr_light_prepare(sr_context *ctx, sr_light *l);

#endif
