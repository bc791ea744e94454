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
#define SR_FAR_SHADE SR_R(SR_FX_INT_LIMIT / 4)      /* 8192 */
#define SR_ORIGIN_MAX SR_R(SR_FX_INT_LIMIT / 16)     /* 2048 */
#define SR_HIT_MAX SR_R(SR_FX_INT_LIMIT / 16 * 5)    /* 10240 */
#else
#define SR_PARALLEL_EPS SR_R(1e-10)
#define SR_T_FAR SR_REAL_MAX
#endif

void sr_ray_init(sr_ray *r, sr_vec3 o, sr_vec3 d);

/* What the rest of the tracer asks of an object's type. Each answer is an
 * exhaustive switch (the core builds with -Wswitch-enum): a new type is a
 * compiler error here, never a silent box (README: "Adding an object type"). */

/* Finite: it has bounds (sr_object_bounds), goes into the BVH and sets the
 * scene's scale; unbounded objects (planes) are always tested. */
/* o is SR_OBJ_TRANSFORMED (never with SR_ENABLE_TRANSFORMS=0: the
 * compiler then drops every transformed path) */
#define sr_is_transformed(o) (SR_ENABLE_TRANSFORMS && (o)->type == SR_OBJ_TRANSFORMED)

/* The type whose shape o has: a transformed object's base type. */
static inline sr_obj_type sr_object_shape(const sr_object *o)
{
    return (sr_obj_type)(sr_is_transformed(o) ? o->g.xf->base.type : o->type);
}

/* The object whose shape o has: a transformed object's base, else o. */
static inline const sr_object *sr_object_plain(const sr_object *o)
{
    return sr_is_transformed(o) ? &o->g.xf->base : o;
}

static inline int sr_object_bounded(const sr_object *o)
{
    switch (sr_object_shape(o)) {
    case SR_OBJ_SPHERE: return 1;
    case SR_OBJ_BOX: return 1;
    case SR_OBJ_PLANE: return 0;
    case SR_OBJ_DISC: return 1;
    case SR_OBJ_CONE: return 1;
    case SR_OBJ_TRIANGLE: return 1;
    case SR_OBJ_TRANSFORMED: return 0;   /* never a shape */
    }
    return 0;
}

/* An open cone or cylinder (shape.c). */
int sr_object_cone_open(const sr_object *o);

/* A convex solid: a ray leaving its surface outward never meets it again,
 * and a point on it can be seen from its inside (shade.c, shadow.c). */
static inline int sr_object_convex_solid(const sr_object *o)
{
    switch (sr_object_shape(o)) {
    case SR_OBJ_SPHERE: return 1;
    case SR_OBJ_BOX: return 1;
    case SR_OBJ_PLANE: return 0;
    case SR_OBJ_DISC: return 0;       /* flat: like a plane */
    case SR_OBJ_CONE: return !sr_object_cone_open(sr_object_plain(o));   /* closed: a convex solid */
    case SR_OBJ_TRIANGLE: return 0;
    case SR_OBJ_TRANSFORMED: return 0;   /* never a shape (an affine image of a convex solid is one) */
    }
    return 0;
}

/* Its intersection test uses the ray's 1/d (sr_ray_init computes it). */
static inline int sr_object_needs_inv_d(const sr_object *o)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_BOX: return 1;
    case SR_OBJ_SPHERE: return 0;
    case SR_OBJ_PLANE: return 0;
    case SR_OBJ_DISC: return 0;
    case SR_OBJ_CONE: return 0;
    case SR_OBJ_TRIANGLE: return 0;
    case SR_OBJ_TRANSFORMED: return 0;   /* its object-space ray has its own */
    }
    return 0;
}

/* Nearest hit of one object with tmin <= t < tmax; 1 if found. */
int sr_object_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit);

/* Outward surface normal at p (before turning it toward the viewer). */
sr_vec3 sr_object_normal(const sr_object *o, const sr_hit *hit, sr_vec3 p);

/* Axis-aligned bounds of a bounded object (sphere, box); a plane: all space. */
void sr_object_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi);

/* Any root of t^2 + 2bt + c = 0 (b = f.d) in (SR_SHADOW_TMIN, tmax): the
 * sphere test of every shadow ray. f = origin - centre, c = |f|^2 - r^2;
 * naive: use b^2 - c for the discriminant (shadow.c says when). */
static SR_HOT_INLINE int sr_sphere_any_hit(sr_vec3 f, sr_wide c, sr_wide r2, int naive, sr_vec3 d, sr_real tmax)
{
    sr_real b = sr_v3_dot(f, d), h, t;
    sr_wide disc;
    if (b > 0 && c > 0)
        return 0;                     /* outside, moving away */
    if (naive) {
        disc = sr_wmul(b, b) - c;
    } else {
        sr_vec3 perp = sr_v3_sub(f, sr_v3_scale(d, b));
        disc = r2 - sr_v3_dotw(perp, perp);
    }
    if (disc < 0)
        return 0;
    h = sr_wsqrt(disc);
    if (c > 0) {
        /* outside: the near root in the stable form c / (h - b) */
        t = sr_wdiv(c, h - b);
        if (t > SR_SHADOW_TMIN)
            return t < tmax;
    }
    t = h - b;                        /* the far root */
    return t > SR_SHADOW_TMIN && t < tmax;
}

#endif
