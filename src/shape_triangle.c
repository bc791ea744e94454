/* shape_triangle.c - triangle { v0, v1, v2 } and smooth_triangle { v0, n0,
 * v1, n1, v2, n2 }, alone or as a mesh's triangles.
 *
 * The plane root first (as plane { } finds it), then the barycentric
 * coordinates of the hit's offset q from v0 against the dual basis
 * w1 = (e2 x n) / |e1 x e2|, w2 = (n x e1) / |e1 x e2| (q = u e1 + v e2
 * gives q.w1 = u, q.w2 = v): no product of the ray origin's distance with an
 * edge, so fixed point stays in range however far the ray started. */
#include "shape.h"

#if SR_ENABLE_TRIANGLES

/* A bounded object's hit lies within 17800 of the ray's origin (geom.h):
 * a root past it is a miss, and the offset below cannot overflow. */
#if SR_FIXED
#define SR_TRI_T_MAX SR_R(20000)
#else
#define SR_TRI_T_MAX SR_REAL_MAX
#endif

static int sr_tri_uv(const sr_tri *tr, sr_vec3 q, sr_real *u, sr_real *v)
{
    sr_vec3 span = sr_v3_sub(tr->hi, tr->lo);
    if (sr_abs(q.x) > span.x || sr_abs(q.y) > span.y || sr_abs(q.z) > span.z)
        return 0;
    *u = sr_v3_dot(q, tr->w1);
    *v = sr_v3_dot(q, tr->w2);
    return 1;
}

int sr_tri_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    const sr_tri *tr = o->g.tri;
    sr_real den = sr_v3_dot(tr->n, r->d), t, u, v;
    sr_vec3 q;
    if (sr_abs(den) < SR_PARALLEL_EPS)
        return 0;
    t = sr_sdiv(tr->dist - sr_v3_dot(tr->n, r->o), den);
    if (!(t >= tmin && t < tmax && t < SR_TRI_T_MAX))
        return 0;
    q = sr_v3_madd(sr_v3_sub(r->o, tr->v[0]), r->d, t);
    if (!sr_tri_uv(tr, q, &u, &v) || u < 0 || v < 0 || u + v > SR_R(1))
        return 0;
    hit->t = t;
    hit->face = 0;
    return 1;
}

/* Smooth: the vertex normals weighted by the barycentric coordinates of p,
 * made unit (POV-Ray's interpolation); flat: the plane's normal. */
sr_vec3 sr_tri_normal(const sr_object *o, sr_vec3 p)
{
    const sr_tri *tr = o->g.tri;
    sr_real u = 0, v = 0, w;
    sr_vec3 n;
    if (!tr->smooth)
        return tr->n;
    sr_tri_uv(tr, sr_v3_sub(p, tr->v[0]), &u, &v);
    u = sr_clamp01(u);
    v = sr_clamp01(v);
    w = sr_max(0, SR_R(1) - u - v);
    n = sr_v3_add(sr_v3_scale(tr->vn[0], w), sr_v3_add(sr_v3_scale(tr->vn[1], u), sr_v3_scale(tr->vn[2], v)));
    n = sr_v3_norm(n);
    return (n.x == 0 && n.y == 0 && n.z == 0) ? tr->n : n;
}

#else   /* compiled out: the parser refuses 'triangle', 'smooth_triangle', 'mesh' */
int sr_tri_intersect(const sr_object *o, const sr_ray *r, sr_real tmin, sr_real tmax, sr_hit *hit)
{
    (void)o, (void)r, (void)tmin, (void)tmax, (void)hit;
    return 0;
}
sr_vec3 sr_tri_normal(const sr_object *o, sr_vec3 p)
{
    (void)o, (void)p;
    return sr_v3(0, 0, 1);
}
#endif
