/* scene_query.h - the scene answers a ray: the nearest hit, and whether
 * anything blocks a shadow ray. Behind both is the flat list of objects
 * or the BVH (bvh.c builds it); planes are always tested. */
#ifndef SR_SCENE_QUERY_H
#define SR_SCENE_QUERY_H

#include "geom.h"

/* The nearest hit with t >= SR_RAY_TMIN (skip = an object known not to be
 * hit, or -1); 1 if found, else hit->obj = -1. */
int sr_scene_nearest(const sr_context *ctx, const sr_ray *r, int skip, sr_hit *hit);

/* Does a shadow-casting object (not no_shadow, not skip) cross the ray
 * between SR_SHADOW_TMIN and tmax - SR_SHADOW_TMIN (geom.h)? 0: no; 1: yes
 * (*last_occluder = its index + 1); 2: yes, by *last_occluder, which is
 * tried first with the same test as the full search, so the answer never
 * depends on what was rendered before. */
int sr_scene_occluded(const sr_context *ctx, const sr_ray *r, sr_real tmax, int skip, uint32_t *last_occluder);

#endif
