/* shadow_cull.c - which casters can meet a full grid's shadow rays.
 *
 * Every ray of the grid runs from p to a sample inside the parallelogram
 * of the four corners, so each lies in the pyramid from p over it. The
 * pyramid's faces are built from unit vectors only (no product of two
 * distances, so fixed point cannot overflow on a large scene), each kept
 * only when the other corners lie on its inner side to within 1/256 of the
 * pyramid's size. A sphere whose centre is r + m outside one face, or a
 * plane with p and all four corners on one side of it by m, meets no ray;
 * m is 1/16 of the distances involved (|p - centre| + r + the pyramid's
 * size), which is far beyond the rounding of the scalar test's roots in
 * either math (Q16.16 rounds a ray's direction to ~2^-16 of its length;
 * the discriminant b^2 - c to ~2^-15 |f|^2, under r^2 / 500 where it is
 * used: see shadow.c). Boxes are always kept.
 *
 * The point's own object (sr_self_blocks in shadow.c) decides a ray by the
 * sign of n.d and whether the sample is inside it: n.(s - p) is linear in
 * s, so its sign over the parallelogram is the corners' when all four
 * agree by the margin; then |n.d| >= 1/16 everywhere, far above the
 * rounding of d. An absolute 1/100 in the margin keeps d's rounding small
 * where the scene itself is tiny near p.
 */
#include "shadow_cull.h"

#define SR_CULL_FRAC SR_R(1.0 / 16)

/* outward unit normals n[] and points q[] of the pyramid's faces: the
 * pyramid lies in n.(x - q) <= emax / 256 */
static int sr_cull_faces(sr_vec3 p, const sr_vec3 *corner, sr_real emax, sr_vec3 *n, sr_vec3 *q)
{
    sr_vec3 e[4];
    sr_real tol = sr_smul(emax, SR_R(1.0 / 256));
    int i, j, nf = 0;
    for (i = 0; i < 4; i++)
        e[i] = sr_v3_norm(sr_v3_sub(corner[i], p));
    for (i = 0; i <= 4; i++) {
        /* i < 4: the side through p and corners i, i + 1; 4: the base */
        sr_vec3 a = i < 4 ? e[i] : sr_v3_norm(sr_v3_sub(corner[1], corner[0]));
        sr_vec3 b = i < 4 ? e[(i + 1) & 3] : sr_v3_norm(sr_v3_sub(corner[3], corner[0]));
        sr_vec3 c = sr_v3_cross(a, b), o = i < 4 ? p : corner[0];
        sr_real l = sr_v3_len(c), side = 0;
        int ok = 1;
        if (!(l > SR_R(1e-3)))
            continue;                     /* degenerate: p near the base's plane */
        c = sr_v3_div(c, l);
        for (j = 0; j < 4; j++) {         /* outward: away from the other points */
            sr_real v = sr_v3_dot(c, sr_v3_sub(i < 4 ? corner[j] : p, o));
            if (sr_abs(v) > sr_abs(side))
                side = v;
        }
        if (side > 0)
            c = sr_v3_neg(c);
        for (j = 0; j < 4; j++)
            if (sr_v3_dot(c, sr_v3_sub(corner[j], o)) > tol)
                ok = 0;
        if (i == 4 && sr_v3_dot(c, sr_v3_sub(p, o)) > tol)
            ok = 0;
        if (!ok)
            continue;
        n[nf] = c;
        q[nf] = o;
        nf++;
    }
    return nf;
}

static int sr_cull_sphere(const sr_caster *c, const sr_object *o, sr_real emax, int nf, const sr_vec3 *fn,
                          const sr_vec3 *fq)
{
    sr_real r = o->g.sphere.radius;
    sr_real m = sr_smul(sr_v3_len(c->f) + r + emax, SR_CULL_FRAC);
    int j;
    for (j = 0; j < nf; j++)
        if (sr_v3_dot(fn[j], sr_v3_sub(o->g.sphere.centre, fq[j])) >= r + m)
            return 1;
    return 0;
}

static int sr_cull_plane(const sr_caster *c, const sr_object *o, sr_real emax, const sr_vec3 *corner)
{
    sr_vec3 pn = o->g.plane.normal;
    sr_real m = sr_smul(emax + sr_abs(c->num) + sr_abs(o->g.plane.dist), SR_CULL_FRAC);
    int above = -c->num > m, below = -c->num < -m, j;
    for (j = 0; j < 4; j++) {
        sr_real v = sr_v3_dot(pn, corner[j]) - o->g.plane.dist;
        above += v > m;
        below += v < -m;
    }
    return above == 5 || below == 5;
}

/* sp's own object: 0 never blocks a ray of the grid, 1 blocks every ray,
 * -1 undecided */
static int sr_cull_self(const sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner, sr_real emax)
{
    const sr_object *o;
    sr_real m = sr_smul(emax, SR_CULL_FRAC) + SR_R(0.01), lo = 0, hi = 0;
    int j, k;
    if (sp->self.obj < 0)
        return 0;
    o = &ctx->objects[sp->self.obj];
    if (!sr_object_convex_solid(o) || o->no_shadow)
        return 0;
    for (j = 0; j < 4; j++) {
        sr_real v = sr_v3_dot(sp->self.n, sr_v3_sub(corner[j], sp->p));
        lo = j ? sr_min(lo, v) : v;
        hi = j ? sr_max(hi, v) : v;
    }
    /* heading into O: n.d < 0 seen from outside, > 0 from inside */
    if (sp->self.inside ? hi < -m : lo > m)
        return 0;
    if (!(sp->self.inside ? lo > m : hi < -m))
        return -1;
    /* every ray heads in: it blocks unless its sample is inside O */
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: {
        /* the samples' plane passes r + m from the centre */
        sr_vec3 a = sr_v3_norm(sr_v3_sub(corner[1], corner[0])), b = sr_v3_norm(sr_v3_sub(corner[3], corner[0]));
        sr_vec3 nl = sr_v3_cross(a, b);
        sr_real l = sr_v3_len(nl);
        if (!(l > SR_R(1e-3)))
            return -1;
        nl = sr_v3_div(nl, l);
        return sr_abs(sr_v3_dot(nl, sr_v3_sub(o->g.sphere.centre, corner[0]))) > o->g.sphere.radius + m ? 1 : -1;
    }
    case SR_OBJ_BOX:
        /* all four corners beyond one face of the box */
        for (k = 0; k < 3; k++) {
            int below = 0, above = 0;
            for (j = 0; j < 4; j++) {
                sr_real s = k == 0 ? corner[j].x : k == 1 ? corner[j].y : corner[j].z;
                sr_real blo = k == 0 ? o->g.box.lo.x : k == 1 ? o->g.box.lo.y : o->g.box.lo.z;
                sr_real bhi = k == 0 ? o->g.box.hi.x : k == 1 ? o->g.box.hi.y : o->g.box.hi.z;
                below += s < blo - m;
                above += s > bhi + m;
            }
            if (below == 4 || above == 4)
                return 1;
        }
        return -1;
    case SR_OBJ_PLANE:       /* not a convex solid: returned above */
        break;
    }
    return -1;
}

sr_cull_verdict sr_shadow_cull(sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner)
{
    sr_vec3 fn[5], fq[5];
    sr_real emax = 0;
    int i, n = 0, nf, self;
    for (i = 0; i < 4; i++)
        emax = sr_max(emax, sr_v3_len(sr_v3_sub(corner[i], sp->p)));
    self = sr_cull_self(sp, ctx, corner, emax);
    if (self == 1)
        return SR_CULL_ALL_DARK;
    if (!sp->flat)
        return SR_CULL_TRACE;
    nf = sr_cull_faces(sp->p, corner, emax, fn, fq);
    for (i = 0; i < sp->n; i++) {
        const sr_caster *c = &sp->casters[i];
        const sr_object *o = &ctx->objects[c->index];
        int drop = 0;
        switch ((sr_obj_type)c->type) {
        case SR_OBJ_SPHERE: drop = sr_cull_sphere(c, o, emax, nf, fn, fq); break;
        case SR_OBJ_PLANE: drop = sr_cull_plane(c, o, emax, corner); break;
        case SR_OBJ_BOX: break;
        }
        if (!drop)
            sp->casters[n++] = *c;
    }
    sp->n = n;
    return n == 0 && self == 0 ? SR_CULL_ALL_LIT : SR_CULL_TRACE;
}
