/* shape.h - the shapes past sphere, plane and box: disc, cylinder and cone
 * (one type: POV-Ray's cylinder is a cone of equal radii), triangle and
 * smooth_triangle (a mesh is its triangles, each an object). Their
 * parameters live in the memory block, the object points at them, so
 * sr_object stays the size it was and a scene without them pays nothing.
 *
 * Every test takes the ray as given (world space today; an object-space
 * ray once objects carry transforms): the disc and the triangle use no
 * property of d but its direction, the cone's bounding-sphere step assumes
 * |d| = 1 as the sphere's test does. */
#ifndef SR_SHAPE_H
#define SR_SHAPE_H

#include "geom.h"

/* disc { centre, normal, radius [, hole] }: the points of the plane
 * normal.p = dist with hole^2 <= |p - centre|^2 <= radius^2 (POV-Ray's
 * test, its DEPTH_TOLERANCE 1e-6 below ours). Inside: below the plane. */
typedef struct sr_disc {
    sr_vec3 centre, normal;  /* normal: unit */
    sr_real radius, hole;
    sr_real dist;            /* normal . centre (sr_shape_prepare) */
} sr_disc;

/* cone { base, r1, cap, r2 [open] } and cylinder { base, cap, r [open] }:
 * around the axis from base to cap, radius r1 + slope s at s along it.
 * Closed, it is a convex solid (the caps are discs of r1 and r2). */
typedef struct sr_cone {
    sr_vec3 base, cap;
    sr_real r1, r2;
    uint8_t open, cylinder;
    /* sr_shape_prepare */
    sr_vec3 axis;            /* unit, base -> cap */
    sr_real len, slope;      /* |cap - base|, (r2 - r1) / len */
    sr_real inv_norm;        /* 1 / sqrt(1 + slope^2): the side normal's length */
    sr_vec3 centre;          /* of the bounding sphere */
    sr_real reach;           /* its radius */
} sr_cone;

/* triangle { v0, v1, v2 } and smooth_triangle { v0, n0, v1, n1, v2, n2 }:
 * the plane n.p = dist cut by the barycentric u = (p - v0).w1 >= 0,
 * v = (p - v0).w2 >= 0, u + v <= 1. */
typedef struct sr_tri {
    sr_vec3 v[3];
    sr_vec3 vn[3];           /* smooth: the vertex normals, unit (a mesh's non-uniform
                                transform: their turned lengths, the longest 1) */
    uint8_t smooth;
    /* sr_shape_prepare */
    sr_vec3 n;               /* unit geometric normal, (v1 - v0) x (v2 - v0) */
    sr_real dist;
    sr_vec3 w1, w2;
    sr_vec3 lo, hi;          /* bounds */
} sr_tri;

int sr_disc_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit);
int sr_cone_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit);
int sr_tri_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit);

sr_vec3 sr_disc_normal(const sr_object *o);
sr_vec3 sr_cone_normal(const sr_object *o, const sr_hit *hit, sr_vec3 p);
sr_vec3 sr_tri_normal(const sr_object *o, sr_vec3 p);

void sr_disc_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi);
void sr_cone_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi);

/* POV-Ray's inside of each: below a disc's or a triangle's plane (against
 * its normal), within a closed cone; an open cone has no inside. s is any
 * point, however far (no squares of its offsets). */
int sr_shape_inside(const sr_object *o, sr_vec3 s);

/* An open cone (not a convex solid) seen from p on its surface: does the
 * ray p + t d (0 < t < tmax) meet it again? The root at p is known, so the
 * other one is -2B/A: no tolerance decides it. */
int sr_cone_self_blocks(const sr_object *o, sr_vec3 p, sr_vec3 d, sr_real tmax);

/* Per-object constants after the fixed-point scaling; in fixed point also
 * the proof that the cone's quadric stays in Q16.16 (-1: out of range). */
int sr_shape_prepare(sr_object *o);

#endif
