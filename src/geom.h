/* geom.h - rays and ray-object intersection. */
#ifndef SR_GEOM_H
#define SR_GEOM_H

#include "scene.h"

typedef struct sr_ray {
    sr_vec3 o, d;        /* d is a unit vector */
    sr_vec3 inv_d;       /* 1/d per axis, a large finite value for d ~ 0 */
} sr_ray;

typedef struct sr_hit {
    sr_real t;
    int obj;             /* index into ctx->objects, -1 for none */
    int face;            /* box: 0..5 = axis*2 + (hit the high side) */
} sr_hit;

/* Camera and reflected rays: the nearest hit with t >= 1e-4 (POV-Ray's
 * depth tolerance). Shadow rays: an occluder counts when
 * 1e-4 < t < distance - 1e-4. The surface the ray starts on is never
 * intersected (shadow.c decides it exactly), so the tolerance only guards
 * other objects' roots: POV-Ray's full shadow test uses 1e-3 (against its
 * own self-intersections), its re-test of a light's last occluder 1e-4,
 * which keeps contact shadows in tiny scenes. One value for every ray keeps
 * a pixel independent of render order; 1e-3 lost the contact shadows of
 * the balls scaled by 0.001 (39.9 dB from POV-Ray, 51.4 dB with 1e-4). */
#define SR_RAY_TMIN SR_R(1e-4)
#define SR_SHADOW_TMIN SR_R(1e-4)

/* |d| below this, an axis is parallel to a box slab or a plane (in fixed
 * point: the smallest step; a zero d is then caught by saturation). */
#if SR_FIXED
#define SR_PARALLEL_EPS SR_REAL_EPS
#define SR_T_FAR SR_REAL_MAX
/* Hit points: the scene's bounded objects lie within 16 units per
 * coordinate, its planes within SR_ORIGIN_MAX (normalize.c); a plane can be
 * hit much farther (the horizon). Every ray starts within SR_HIT_MAX per
 * coordinate (the camera within 16; a reflected or shadow ray at a hit
 * point). The range argument, per coordinate, from an origin o:
 *   - a bounded object's hit lies on the object (within 16 + rounding);
 *     on the way, t <= |o - c| + r <= sqrt(3) (SR_HIT_MAX + 16) < 17800 and
 *     |o| + t < 28100 < 32768;
 *   - a plane hit past sr_far_t(o) = min(SR_FAR_SHADE, SR_HIT_MAX - |o| - 1)
 *     is shaded at that distance along the ray and ends the chain (it
 *     reflects the background; see shade.c), nearer ones are exact;
 * so every hit point is within SR_HIT_MAX (|d| <= 1 + 2^-16 adds under a
 * unit), and a reflection chain goes on from any of them, as far as
 * float's. From an origin within 10240: o - c, o - lo, n.o and the squared
 * lengths stay in range (|o - c| < 17800: its square < 2^63 in Q32.32),
 * and every light-to-point vector is below 16384 + 10240 (normalize.c).
 * Origins within SR_ORIGIN_MAX (every camera ray and the first bounces of
 * a scene of 16 units) keep SR_FAR_SHADE: nothing there changes. */
#define SR_FAR_SHADE SR_R(8192)
#define SR_ORIGIN_MAX SR_R(2048)
#define SR_HIT_MAX SR_R(10240)
#else
#define SR_PARALLEL_EPS SR_R(1e-10)
#define SR_T_FAR SR_REAL_MAX
#endif

void sr_ray_init(sr_ray *r, sr_vec3 o, sr_vec3 d);

/* Nearest hit of one object with tmin <= t < tmax; 1 if found. */
int sr_object_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit);

/* Outward surface normal at p (before turning it toward the viewer). */
sr_vec3 sr_object_normal(const sr_object *o, const sr_hit *hit, sr_vec3 p);

/* Axis-aligned bounds of a bounded object (sphere, box). */
void sr_object_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi);

/* The scene: nearest hit (skip = an object known not to be hit, or -1),
 * and the any-hit shadow query. */
int sr_scene_nearest(const sr_context *ctx, const sr_ray *r, int skip, sr_hit *hit);
int sr_scene_occluded(const sr_context *ctx, const sr_ray *r, sr_real tmax, int skip, uint32_t *last_occluder);

#endif
