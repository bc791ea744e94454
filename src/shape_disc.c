/* shape_disc.c - disc { centre, normal, radius [, hole_radius] }. */
#include "shape.h"

#if SR_ENABLE_SHAPES

/* The plane's root as plane { } finds it, then the ring test on the hit's
 * offset from the centre. An offset past the radius in any coordinate is
 * a miss before any square is taken (a far hit would overflow fixed
 * point's squares). */
int sr_disc_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    const sr_disc *dc = o->g.disc;
    sr_real den = sr_v3_dot(dc->normal, r->d), t, rad = dc->radius;
    sr_vec3 q;
    sr_wide q2;
    if (sr_abs(den) < SR_PARALLEL_EPS)
        return 0;
    t = sr_sdiv(dc->dist - sr_v3_dot(dc->normal, r->o), den);
    if (!(t >= tmin && t < tmax))
        return 0;
    q = sr_v3_sub(sr_v3_madd(r->o, r->d, t), dc->centre);
    if (sr_abs(q.x) > rad || sr_abs(q.y) > rad || sr_abs(q.z) > rad)
        return 0;
    q2 = sr_v3_dotw(q, q);
    if (q2 > sr_wmul(rad, rad) || q2 < sr_wmul(dc->hole, dc->hole))
        return 0;
    hit->t = t;
    hit->face = 0;
    return 1;
}

sr_vec3 sr_disc_normal(const sr_object *o)
{
    return o->g.disc->normal;
}

/* The disc's box: per axis the circle reaches radius * sqrt(1 - n_i^2). */
void sr_disc_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi)
{
    const sr_disc *dc = o->g.disc;
    sr_vec3 n = dc->normal, e;
    sr_real pad = sr_mul(dc->radius, SR_R(1.0 / 1024)) + SR_R(1e-4);   /* the hit point's rounding */
    e.x = sr_mul(dc->radius, sr_sqrt(sr_max(0, SR_R(1) - sr_mul(n.x, n.x)))) + pad;
    e.y = sr_mul(dc->radius, sr_sqrt(sr_max(0, SR_R(1) - sr_mul(n.y, n.y)))) + pad;
    e.z = sr_mul(dc->radius, sr_sqrt(sr_max(0, SR_R(1) - sr_mul(n.z, n.z)))) + pad;
    *lo = sr_v3_sub(dc->centre, e);
    *hi = sr_v3_add(dc->centre, e);
}

#else   /* compiled out: the parser refuses 'disc', so no object calls these */
int sr_disc_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    (void)o, (void)r, (void)tmin, (void)tmax, (void)hit;
    return 0;
}
sr_vec3 sr_disc_normal(const sr_object *o)
{
    (void)o;
    return sr_v3(0, 0, 1);
}
void sr_disc_bounds(const sr_object *o, sr_vec3 *lo, sr_vec3 *hi)
{
    (void)o;
    *lo = *hi = sr_v3(0, 0, 0);
}
#endif
