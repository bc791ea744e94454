/* shadow.h - shadow rays from one shading point. Everything about an
 * occluder that does not depend on the ray's direction (for a sphere
 * f = p - centre and |f|^2 - r^2, for a plane its distance from p) is
 * computed once per point and light, then reused by every grid sample:
 * a 16x16 area light casts 256 rays from the same point. */
#ifndef SR_SHADOW_H
#define SR_SHADOW_H

#include "geom.h"

typedef struct sr_caster {
    int32_t index;           /* into ctx->objects */
    uint8_t type;
    uint8_t naive;           /* sphere: b^2 - c is accurate enough (see shadow.c) */
    sr_vec3 f;               /* sphere: p - centre */
    sr_wide c, r2;           /* sphere: |f|^2 - r^2 and r^2 */
    sr_real num;             /* plane: dist - n.p */
} sr_caster;

/* The object a shading point lies on, and from which side it is seen. Its
 * own surface is never intersected by the shadow rays (a hit point's
 * rounding error can exceed any fixed tolerance: a 16,000-unit sphere in
 * float); sr_self_blocks decides exactly instead (see shadow.c). */
typedef struct sr_shadow_self {
    int obj;                 /* index into ctx->objects, -1: none */
    int inside;              /* the viewing ray met a sphere's or box's inside */
    sr_vec3 n;               /* the shading normal at p, toward the viewer */
} sr_shadow_self;

typedef struct sr_shadow_point {
    sr_vec3 p;
    int skip;                /* the object p lies on: never intersected */
    sr_shadow_self self;
    int flat;                /* 1: casters[] holds every shadow caster of the scene */
    int n;
    sr_caster casters[SR_SHADOW_FLAT_MAX];
} sr_shadow_point;

/* self may be NULL (no object at p). */
void sr_shadow_point_init(sr_shadow_point *sp, const sr_context *ctx, sr_vec3 p, const sr_shadow_self *self);

/* Is the unit-direction ray from sp->p toward s, at distance dist, blocked?
 * 0: no; 1: yes; 2: yes, by the last occluder (which is tried first and
 * updated). */
int sr_shadow_blocked(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_vec3 s,
                      sr_real dist, uint32_t *last_occluder);

/* The same over the casters sp->casters[idx[0..n)] only, in that order (a
 * caller that knows the others cannot block: shadow_cull.c). */
int sr_shadow_blocked_some(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_vec3 s,
                           sr_real dist, uint32_t *last_occluder, const uint8_t *idx, int n);

#endif
