/* shape_cone.c - cone { base, r1, cap, r2 [open] } and cylinder { base,
 * cap, r [open] }, one quadric (POV-Ray's cylinder is a cone of equal radii).
 *
 * With a the unit axis, f = o - base split into fs = f.a and fp = f - fs a
 * (d likewise into ds, dp), and rf = r1 + slope fs the radius at the
 * origin's height, the side is |fp + t dp|^2 = (rf + slope ds t)^2:
 *     A t^2 + 2 B t + C = 0,  A = dp.dp - (slope ds)^2,
 *     B = fp.dp - slope ds rf,  C = fp.fp - rf^2,
 * whose roots count with 0 <= fs + t ds <= len; the caps are discs of r1 at
 * s = 0 and r2 at s = len (none when open).
 *
 * The ray first steps to within its bounding sphere's reach of it (t0 =
 * max(0, -(o - c).d - reach)): then every quantity above is bounded by the
 * cone's own size, not by how far the ray came (fixed point keeps them in
 * Q16.16, proved at load by sr_shape_prepare), and float loses nothing to a
 * far origin. Roots in the stable forms: q = -(B + sign(B) h), q/A and C/q. */
#include "shape.h"

#if SR_ENABLE_SHAPES

/* The quadric's coefficients for a ray from o (close to the cone). */
typedef struct sr_cone_q {
    sr_real fs, ds, A, B, C;
    sr_vec3 fp, dp;
} sr_cone_q;

static void sr_cone_coeffs(const sr_cone *c, sr_vec3 o, sr_vec3 d, sr_cone_q *q)
{
    sr_vec3 f = sr_v3_sub(o, c->base);
    sr_real rf, kd;
    q->fs = sr_v3_dot(f, c->axis);
    q->ds = sr_v3_dot(d, c->axis);
    q->fp = sr_v3_sub(f, sr_v3_scale(c->axis, q->fs));
    q->dp = sr_v3_sub(d, sr_v3_scale(c->axis, q->ds));
    rf = c->r1 + sr_mul(c->slope, q->fs);
    kd = sr_mul(c->slope, q->ds);
    q->A = sr_v3_dot(q->dp, q->dp) - sr_mul(kd, kd);
    q->B = sr_v3_dot(q->fp, q->dp) - sr_mul(kd, rf);
    q->C = sr_wto(sr_v3_dotw(q->fp, q->fp) - sr_wmul(rf, rf));
}

/* s = fs + t ds within the axis' span */
static int sr_cone_on_span(const sr_cone *c, const sr_cone_q *q, sr_real t)
{
    sr_real s = q->fs + sr_smul(t, q->ds);
    return s >= 0 && s <= c->len;
}

/* the cap plane s = at, radius rad: its t, if the ray crosses it inside */
static int sr_cone_cap(const sr_cone_q *q, sr_real at, sr_real rad, sr_real *t)
{
    sr_vec3 e;
    if (sr_abs(q->ds) < SR_PARALLEL_EPS)
        return 0;
    *t = sr_sdiv(at - q->fs, q->ds);
#if SR_FIXED
    /* a crossing past any hit point the maths holds (geom.h) is none: a
     * ray almost parallel to the cap, where t dp would saturate */
    if (sr_abs(*t) > SR_HIT_MAX)
        return 0;
#endif
    e = sr_v3(q->fp.x + sr_smul(*t, q->dp.x), q->fp.y + sr_smul(*t, q->dp.y), q->fp.z + sr_smul(*t, q->dp.z));
    if (sr_abs(e.x) > rad || sr_abs(e.y) > rad || sr_abs(e.z) > rad)
        return 0;
    return sr_v3_dotw(e, e) <= sr_wmul(rad, rad);
}

int sr_cone_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    const sr_cone *c = o->g.cone;
    sr_vec3 oc = sr_v3_sub(r->o, c->centre), perp;
    sr_real b = sr_v3_dot(oc, r->d), t0, best, t;
    sr_cone_q q;
    int face = -1;
    perp = sr_v3_sub(oc, sr_v3_scale(r->d, b));
    if (sr_abs(perp.x) > c->reach || sr_abs(perp.y) > c->reach || sr_abs(perp.z) > c->reach ||
        sr_v3_dotw(perp, perp) > sr_wmul(c->reach, c->reach))
        return 0;                     /* misses the bounding sphere */
    t0 = -b - c->reach;
    if (t0 < 0)
        t0 = 0;
    if (t0 >= tmax)
        return 0;
    sr_cone_coeffs(c, sr_v3_madd(r->o, r->d, t0), r->d, &q);
    tmin -= t0;
    best = tmax - t0;
    {
        sr_wide disc = sr_wmul(q.B, q.B) - sr_wmul(q.A, q.C);
        if (disc >= 0) {
            sr_real h = sr_wsqrt(disc);
            sr_real qq = q.B > 0 ? -(q.B + h) : h - q.B;
            if (q.A != 0) {
                t = sr_sdiv(qq, q.A);
                if (t >= tmin && t < best && sr_cone_on_span(c, &q, t)) {
                    best = t;
                    face = 0;
                }
            }
            if (qq != 0) {
                t = sr_sdiv(q.C, qq);
                if (t >= tmin && t < best && sr_cone_on_span(c, &q, t)) {
                    best = t;
                    face = 0;
                }
            }
        }
    }
    if (!c->open) {
        if (sr_cone_cap(&q, 0, c->r1, &t) && t >= tmin && t < best) {
            best = t;
            face = 1;
        }
        if (sr_cone_cap(&q, c->len, c->r2, &t) && t >= tmin && t < best) {
            best = t;
            face = 2;
        }
    }
    if (face < 0)
        return 0;
    hit->t = best + t0;
    hit->face = face;
    return 1;
}

/* Side: the gradient of |perp|^2 - (r1 + slope s)^2 over its length,
 * (perp / |perp| - slope a) / sqrt(1 + slope^2); caps: -a and a. */
sr_vec3 sr_cone_normal(const sr_object *o, const sr_hit *hit, sr_vec3 p)
{
    const sr_cone *c = o->g.cone;
    sr_vec3 f, perp;
    if (hit->face == 1)
        return sr_v3_neg(c->axis);
    if (hit->face == 2)
        return c->axis;
    f = sr_v3_sub(p, c->base);
    perp = sr_v3_norm(sr_v3_sub(f, sr_v3_scale(c->axis, sr_v3_dot(f, c->axis))));
    if (c->cylinder)
        return perp;
    return sr_v3_scale(sr_v3_sub(perp, sr_v3_scale(c->axis, c->slope)), c->inv_norm);
}

/* The box of both end circles (a circle of radius r and unit normal a
 * reaches r sqrt(1 - a_i^2) along axis i). */
void sr_cone_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi)
{
    const sr_cone *c = o->g.cone;
    sr_vec3 a = c->axis, e, e1, e2;
    sr_real pad = sr_mul(c->reach, SR_R(1.0 / 1024)) + SR_R(1e-4);
    e = sr_v3(sr_sqrt(sr_max(0, SR_R(1) - sr_mul(a.x, a.x))), sr_sqrt(sr_max(0, SR_R(1) - sr_mul(a.y, a.y))),
              sr_sqrt(sr_max(0, SR_R(1) - sr_mul(a.z, a.z))));
    e1 = sr_v3_scale(e, c->r1);
    e2 = sr_v3_scale(e, c->r2);
    lo->x = sr_min(c->base.x - e1.x, c->cap.x - e2.x) - pad;
    lo->y = sr_min(c->base.y - e1.y, c->cap.y - e2.y) - pad;
    lo->z = sr_min(c->base.z - e1.z, c->cap.z - e2.z) - pad;
    hi->x = sr_max(c->base.x + e1.x, c->cap.x + e2.x) + pad;
    hi->y = sr_max(c->base.y + e1.y, c->cap.y + e2.y) + pad;
    hi->z = sr_max(c->base.z + e1.z, c->cap.z + e2.z) + pad;
}

int sr_cone_self_blocks(const sr_object *o, sr_vec3 p, sr_vec3 d, sr_real tmax)
{
    const sr_cone *c = o->g.cone;
    sr_cone_q q;
    sr_real t;
    sr_cone_coeffs(c, p, d, &q);
    if (q.A == 0)
        return 0;                     /* one root: p itself */
    t = sr_sdiv(-2 * q.B, q.A);
    return t > SR_SHADOW_TMIN && t < tmax && sr_cone_on_span(c, &q, t);
}

#else   /* compiled out: the parser refuses 'cylinder' and 'cone' */
int sr_cone_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    (void)o, (void)r, (void)tmin, (void)tmax, (void)hit;
    return 0;
}
sr_vec3 sr_cone_normal(const sr_object *o, const sr_hit *hit, sr_vec3 p)
{
    (void)o, (void)hit, (void)p;
    return sr_v3(0, 0, 1);
}
void sr_cone_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi)
{
    (void)o;
    *lo = *hi = sr_v3(0, 0, 0);
}
int sr_cone_self_blocks(const sr_object *o, sr_vec3 p, sr_vec3 d, sr_real tmax)
{
    (void)o, (void)p, (void)d, (void)tmax;
    return 0;
}
#endif
