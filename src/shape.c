/* shape.c - what disc, cone and triangle precompute, and their insides. */
#include "shape.h"

#if SR_FIXED && SR_ENABLE_SHAPES
/* The cone's quadric from a ray origin within sqrt(2) reach of the bounding
 * sphere's centre (where sr_cone_intersect starts it) or on the cone:
 * |fp| <= F, |fs - len/2| <= F with F = 1.5 reach, so |rf| <= rm + |slope| F
 * (rm: the mid-span radius), |C| <= F^2 + rf^2, |B| <= F + |slope| rf,
 * |A| <= 1 + slope^2. Each must stay well inside Q16.16. */
static int sr_cone_in_range(const sr_cone *c)
{
    int64_t one = SR_FX_ONE;
    int64_t F = (int64_t)c->reach * 3 / 2 + one;
    int64_t k = c->slope < 0 ? -(int64_t)c->slope : c->slope;
    int64_t rm = ((int64_t)c->r1 + c->r2) / 2 + one;
    int64_t rf, Cb, Bb, Ab;
    if (k > 64 * one)
        return 0;
    rf = rm + k * F / one;
    if (rf > 16384 * one || F > 16384 * one)
        return 0;
    Cb = F * F / one + rf * rf / one;
    Bb = F + k * rf / one;
    Ab = one + k * k / one;
    return Cb < 16384 * one && Bb < 16384 * one && Ab < 4096 * one;
}
#endif

#if SR_ENABLE_SHAPES
static int sr_cone_prepare(sr_cone *c)
{
    sr_vec3 ax = sr_v3_sub(c->cap, c->base);
    sr_real rm = sr_max(c->r1, c->r2), h;
    c->len = sr_v3_len(ax);
    if (!(c->len > 0))
        return -2;
    c->axis = sr_v3_norm(ax);
#if SR_FIXED
    /* sr_cone_in_range refuses a slope above 64: refused before the
     * division and the square could overflow Q16.16 */
    {
        int64_t dr = (int64_t)c->r2 - c->r1;
        if (!c->cylinder && (dr < 0 ? -dr : dr) > 64 * (int64_t)c->len)
            return -1;
    }
#endif
    c->slope = c->cylinder ? 0 : sr_div(c->r2 - c->r1, c->len);
    c->inv_norm = sr_div(SR_R(1), sr_sqrt(SR_R(1) + sr_mul(c->slope, c->slope)));
    c->centre = sr_v3_add(c->base, sr_v3_scale(ax, SR_R(0.5)));
    h = c->len / 2;
    c->reach = sr_wsqrt(sr_wmul(h, h) + sr_wmul(rm, rm));
    c->reach += sr_mul(c->reach, SR_R(1.0 / 1024)) + SR_R(1e-4);
#if SR_FIXED
    if (!sr_cone_in_range(c))
        return -1;
#endif
    return 0;
}
#else
#define sr_cone_prepare(c) ((void)(c), 0)
#endif

#if SR_ENABLE_TRIANGLES
static int sr_tri_prepare(sr_tri *tr)
{
    sr_vec3 e1 = sr_v3_sub(tr->v[1], tr->v[0]), e2 = sr_v3_sub(tr->v[2], tr->v[0]);
    sr_vec3 c = sr_v3_cross(e1, e2), pad;
    sr_real area2 = sr_v3_len(c);
    int i;
    if (!(area2 > 0))
        return -2;
#if SR_FIXED
    /* w1 and w2 are up to |e| / area2 long: a sliver whose longer edge is
     * 8192 times its doubled area (in units) would leave Q16.16 there */
    if ((int64_t)sr_max(sr_v3_len(e1), sr_v3_len(e2)) >= (int64_t)area2 * 8192)
        return -3;
#endif
    tr->n = sr_v3_norm(c);
    tr->dist = sr_v3_dot(tr->n, tr->v[0]);
    tr->w1 = sr_v3_div(sr_v3_cross(e2, tr->n), area2);
    tr->w2 = sr_v3_div(sr_v3_cross(tr->n, e1), area2);
    tr->lo = tr->hi = tr->v[0];
    for (i = 1; i < 3; i++) {
        tr->lo = sr_v3(sr_min(tr->lo.x, tr->v[i].x), sr_min(tr->lo.y, tr->v[i].y), sr_min(tr->lo.z, tr->v[i].z));
        tr->hi = sr_v3(sr_max(tr->hi.x, tr->v[i].x), sr_max(tr->hi.y, tr->v[i].y), sr_max(tr->hi.z, tr->v[i].z));
    }
    pad = sr_v3(SR_R(1e-4), SR_R(1e-4), SR_R(1e-4));
    pad = sr_v3_add(pad, sr_v3_scale(sr_v3_sub(tr->hi, tr->lo), SR_R(1.0 / 1024)));
    tr->lo = sr_v3_sub(tr->lo, pad);
    tr->hi = sr_v3_add(tr->hi, pad);
    return 0;
}
#else
#define sr_tri_prepare(tr) ((void)(tr), 0)
#endif

int sr_shape_prepare(sr_object *o)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_DISC:
        o->g.disc->dist = sr_v3_dot(o->g.disc->normal, o->g.disc->centre);
        return 0;
    case SR_OBJ_CONE:
        return sr_cone_prepare(o->g.cone);
    case SR_OBJ_TRIANGLE:
        return sr_tri_prepare(o->g.tri);
    case SR_OBJ_SPHERE:
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    return 0;
}

int sr_shape_inside(const sr_object *o, sr_vec3 s)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_DISC:
        return sr_v3_dotw(sr_v3_sub(s, o->g.disc->centre), o->g.disc->normal) < 0;
    case SR_OBJ_CONE: {
#if SR_ENABLE_SHAPES
        const sr_cone *c = o->g.cone;
        sr_vec3 f = sr_v3_sub(s, c->centre), perp;
        sr_real sa, rad;
        if (c->open || sr_abs(f.x) > c->reach || sr_abs(f.y) > c->reach || sr_abs(f.z) > c->reach)
            return 0;
        f = sr_v3_sub(s, c->base);
        sa = sr_v3_dot(f, c->axis);
        if (sa < 0 || sa > c->len)
            return 0;
        perp = sr_v3_sub(f, sr_v3_scale(c->axis, sa));
        rad = c->r1 + sr_mul(c->slope, sa);
        return sr_v3_dotw(perp, perp) <= sr_wmul(rad, rad);
#else
        return 0;
#endif
    }
    case SR_OBJ_TRIANGLE:    /* POV-Ray: a triangle has no inside */
    case SR_OBJ_SPHERE:
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    return 0;
}

int sr_object_cone_open(const sr_object *o)
{
    return o->g.cone->open;
}
