/* geom.c - ray against sphere, plane and box. */
#include "geom.h"
#include "shape.h"
#include "transform.h"

/* the transformed paths stay out of line: the plain types' code is as
 * small as without them (no spills for a path they never take) */
#if defined(__GNUC__)
#define SR_NOINLINE __attribute__((noinline))
#else
#define SR_NOINLINE
#endif

void sr_ray_init(sr_ray *r, sr_vec3 o, sr_vec3 d)
{
    /* 1/d with |d| < 1e-20 replaced by 1e20: keeps slab arithmetic finite
     * (inf * 0 would be NaN); true parallels are caught by SR_PARALLEL_EPS. */
    const sr_real big = SR_R(1e20), tiny = SR_R(1e-20);
    r->o = o;
    r->d = d;
    r->inv_d.x = sr_abs(d.x) > tiny ? sr_sdiv(SR_R(1), d.x) : (d.x < 0 ? -big : big);
    r->inv_d.y = sr_abs(d.y) > tiny ? sr_sdiv(SR_R(1), d.y) : (d.y < 0 ? -big : big);
    r->inv_d.z = sr_abs(d.z) > tiny ? sr_sdiv(SR_R(1), d.z) : (d.z < 0 ? -big : big);
}

/* Sphere, in the numerically stable form of Ray Tracing Gems ch. 7:
 * with f = o - c and unit d, the roots of t^2 + 2(f.d)t + (f.f - r^2) = 0.
 * The discriminant is taken as r^2 - |f - (f.d)d|^2 (no cancellation of
 * two large squares when the sphere is small and far), and the smaller
 * root as c/q with q = -b - sign(b) sqrt(disc) (no cancellation of -b + h). */
static int sr_sphere_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    sr_vec3 f = sr_v3_sub(r->o, o->g.sphere.centre);
    sr_real b = sr_v3_dot(f, r->d);
    sr_vec3 perp = sr_v3_sub(f, sr_v3_scale(r->d, b));
    sr_wide r2 = sr_wmul(o->g.sphere.radius, o->g.sphere.radius);
    sr_wide disc = r2 - sr_v3_dotw(perp, perp);
    sr_real h, q, t0, t1;
    if (disc < 0)
        return 0;
    h = sr_wsqrt(disc);
    q = b > 0 ? -(b + h) : h - b;
    if (q == 0)
        return 0;                     /* grazing the origin itself */
    t0 = q;
    t1 = sr_wdiv(sr_v3_dotw(f, f) - r2, q);
    if (t0 > t1) {
        sr_real tmp = t0;
        t0 = t1;
        t1 = tmp;
    }
    if (t0 >= tmin && t0 < tmax) {
        hit->t = t0;
    } else if (t1 >= tmin && t1 < tmax) {
        hit->t = t1;
    } else {
        return 0;
    }
    hit->face = 0;
    return 1;
}

static int sr_plane_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    sr_real denom = sr_v3_dot(o->g.plane.normal, r->d);
    sr_real t;
    if (sr_abs(denom) < SR_PARALLEL_EPS)
        return 0;
    t = sr_sdiv(o->g.plane.dist - sr_v3_dot(o->g.plane.normal, r->o), denom);
#if SR_FIXED
    /* a plane ahead beyond Q16.16's range (the horizon): a hit at the far
     * end, which shade.c shades at SR_FAR_SHADE along the ray */
    if (t == SR_REAL_MAX)
        t = SR_REAL_MAX - 1;
#endif
    if (!(t >= tmin && t < tmax))
        return 0;
    hit->t = t;
    hit->face = 0;
    return 1;
}

/* Slab test. An axis with |d| < 1e-10 is parallel: a miss if the origin is
 * outside that slab, no constraint otherwise. */
static int sr_box_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    const sr_real *lo = &o->g.box.lo.x, *hi = &o->g.box.hi.x;
    const sr_real *ro = &r->o.x, *rd = &r->d.x, *inv = &r->inv_d.x;
    sr_real tnear = -SR_REAL_MAX, tfar = SR_REAL_MAX;
    int near_face = -1, far_face = -1;
    int i;
    for (i = 0; i < 3; i++) {
        sr_real t1, t2;
        int f1 = i * 2, f2 = i * 2 + 1;
        if (sr_abs(rd[i]) < SR_PARALLEL_EPS) {
            if (ro[i] < lo[i] || ro[i] > hi[i])
                return 0;
            continue;
        }
        t1 = sr_smul(lo[i] - ro[i], inv[i]);   /* saturates for a near-parallel axis */
        t2 = sr_smul(hi[i] - ro[i], inv[i]);
        if (t1 > t2) {
            sr_real t = t1;
            t1 = t2;
            t2 = t;
            f1 = i * 2 + 1;
            f2 = i * 2;
        }
        if (t1 > tnear) {
            tnear = t1;
            near_face = f1;
        }
        if (t2 < tfar) {
            tfar = t2;
            far_face = f2;
        }
        if (tnear > tfar)
            return 0;
    }
    if (near_face >= 0 && tnear >= tmin && tnear < tmax) {
        hit->t = tnear;
        hit->face = near_face;
        return 1;
    }
    if (far_face >= 0 && tfar >= tmin && tfar < tmax) {
        hit->t = tfar;
        hit->face = far_face;
        return 1;
    }
    return 0;
}

/* A transformed object: its base's test on the ray in object space
 * (transform.c), whose unit direction is the world one times inv over len,
 * so an object-space distance is len times the world one. The base is never
 * transformed (the parser composes): the call below goes one level deep.
 * Kept out of line: sr_object_intersect stays as small as before for the
 * plain types. */
static SR_NOINLINE int sr_transformed_intersect(const sr_xform *xf, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    sr_ray or;
    sr_real len = sr_xform_ray(xf, r, &or);
    if (!(len > 0))
        return 0;
    if (!sr_object_intersect(&xf->base, &or, sr_smul(tmin, len), sr_smul(tmax, len), hit))
        return 0;
    hit->t = sr_sdiv(hit->t, len);
    return hit->t >= tmin && hit->t < tmax;
}

int sr_object_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: return sr_sphere_intersect(o, r, tmin, tmax, hit);
    case SR_OBJ_PLANE: return sr_plane_intersect(o, r, tmin, tmax, hit);
    case SR_OBJ_BOX: return sr_box_intersect(o, r, tmin, tmax, hit);
    case SR_OBJ_DISC: return sr_disc_intersect(o, r, tmin, tmax, hit);
    case SR_OBJ_CONE: return sr_cone_intersect(o, r, tmin, tmax, hit);
    case SR_OBJ_TRIANGLE: return sr_tri_intersect(o, r, tmin, tmax, hit);
    case SR_OBJ_TRANSFORMED:
        return SR_ENABLE_TRANSFORMS && sr_transformed_intersect(o->g.xf, r, tmin, tmax, hit);
    }
    return 0;                /* not an object type: the parser makes none */
}

/* A normal turns with the inverse transpose: n_world ~ inv^T n_object
 * (unit length again; inv's scale does not matter). One level deep, as
 * sr_transformed_intersect. */
static SR_NOINLINE sr_vec3 sr_transformed_normal(const sr_xform *xf, const sr_hit *hit, sr_vec3 p)
{
    sr_vec3 n = sr_object_normal(&xf->base, hit, sr_xform_point(xf, p));
    return sr_v3_norm(sr_xform_normal(xf, n));
}

sr_vec3 sr_object_normal(const sr_object *o, const sr_hit *hit, sr_vec3 p)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
#if SR_FIXED
        /* divided, not times 1/r: 1/r of a sky sphere of radius 1000 keeps
         * six bits in Q16.16 (a normal 1 % short) */
        return sr_v3_div(sr_v3_sub(p, o->g.sphere.centre), o->g.sphere.radius);
#else
        return sr_v3_scale(sr_v3_sub(p, o->g.sphere.centre), o->g.sphere.inv_radius);
#endif
    case SR_OBJ_PLANE:
        return o->g.plane.normal;
    case SR_OBJ_BOX: {
        sr_vec3 n = sr_v3(0, 0, 0);
        sr_real s = (hit->face & 1) ? SR_R(1) : SR_R(-1);
        if (hit->face < 2) n.x = s;
        else if (hit->face < 4) n.y = s;
        else n.z = s;
        return n;
    }
    case SR_OBJ_DISC:
        return sr_disc_normal(o);
    case SR_OBJ_CONE:
        return sr_cone_normal(o, hit, p);
    case SR_OBJ_TRIANGLE:
        return sr_tri_normal(o, p);
    case SR_OBJ_TRANSFORMED:
        if (SR_ENABLE_TRANSFORMS)
            return sr_transformed_normal(o->g.xf, hit, p);
        break;
    }
    return sr_v3(0, 0, 0);   /* not an object type: the parser makes none */
}

/* A transformed object: its base's box, transformed (transform.c). */
static SR_NOINLINE void sr_transformed_bounds(const sr_xform *xf, sr_vec3 *lo, sr_vec3 *hi)
{
    sr_vec3 blo, bhi;
    sr_object_bounds(&xf->base, &blo, &bhi);
    sr_xform_box(xf, blo, bhi, lo, hi);
}

void sr_object_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: {
        sr_real r = o->g.sphere.radius;
        sr_vec3 rr = sr_v3(r, r, r);
        *lo = sr_v3_sub(o->g.sphere.centre, rr);
        *hi = sr_v3_add(o->g.sphere.centre, rr);
        return;
    }
    case SR_OBJ_BOX:
        *lo = o->g.box.lo;
        *hi = o->g.box.hi;
        return;
    case SR_OBJ_DISC:
        sr_disc_bounds(o, lo, hi);
        return;
    case SR_OBJ_CONE:
        sr_cone_bounds(o, lo, hi);
        return;
    case SR_OBJ_TRIANGLE:
        *lo = o->g.tri->lo;
        *hi = o->g.tri->hi;
        return;
    case SR_OBJ_TRANSFORMED:
        if (SR_ENABLE_TRANSFORMS) {
            sr_transformed_bounds(o->g.xf, lo, hi);
            return;
        }
        break;
    case SR_OBJ_PLANE:       /* unbounded: never in the BVH (context.c) */
        break;
    }
    *lo = sr_v3(-SR_REAL_MAX, -SR_REAL_MAX, -SR_REAL_MAX);
    *hi = sr_v3(SR_REAL_MAX, SR_REAL_MAX, SR_REAL_MAX);
}
