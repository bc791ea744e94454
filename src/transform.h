/* transform.h - rays, points, normals and bounds through an object's
 * affine transform (sr_xform, scene.h). */
#ifndef SR_TRANSFORM_H
#define SR_TRANSFORM_H

#include "geom.h"

/* The world ray r in object space: out's direction is inv d made unit,
 * out's 1/d computed; returns |inv d| (0: a degenerate transform). An
 * object-space distance along out is |inv d| times the world one. */
sr_real sr_xform_ray(const sr_xform *xf, const sr_ray *r, sr_ray *out);

/* A world point in object space: inv (p - t). */
sr_vec3 sr_xform_point(const sr_xform *xf, sr_vec3 p);

/* An object-space normal in world space, not unit: inv^T n. */
sr_vec3 sr_xform_normal(const sr_xform *xf, sr_vec3 n);

/* The world box around the object-space box lo..hi: its centre moved by
 * fwd and t, its half sizes by |fwd|. */
void sr_xform_box(const sr_xform *xf, sr_vec3 lo, sr_vec3 hi, sr_vec3 *wlo, sr_vec3 *whi);

#endif
