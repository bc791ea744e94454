/* shadow_lanes.c - sr_shadow_blocked for four rays of one shading point.
 *
 * The scalar path (shadow.c, light.c's sr_trace_to) branches out of each
 * test as soon as it is decided; here every lane runs the same operations
 * and masks say which results count. Each step below names the scalar line
 * it repeats; the order of every sum and product is the scalar one, so a
 * lane's bits are the scalar bits (tests/unit/test_shadow_lanes.c compares
 * both on random scenes). A caster is skipped when no open lane can meet
 * it (its discriminant is negative everywhere): that saves its square root
 * and division without changing any answer.
 */
#include "shadow_lanes.h"

#if SR_LANES

static int sr_caster_has_lanes(const sr_caster *c)
{
    switch ((sr_obj_type)c->type) {
    case SR_OBJ_SPHERE: return 1;
    case SR_OBJ_PLANE: return 1;
    case SR_OBJ_BOX: return 0;
    case SR_OBJ_DISC: return 0;
    case SR_OBJ_CONE: return 0;
    case SR_OBJ_TRIANGLE: return 0;
    case SR_OBJ_TRANSFORMED: return 0;
    }
    return 0;
}

int sr_shadow_lanes_ok(const sr_shadow_point *sp, const sr_context *ctx)
{
    int i;
    if (!sp->flat)
        return 0;
    /* the point on a shape past sphere, plane and box: the exact scalar
     * path decides its self-shadowing (an open cone's, shadow.c) */
    if (sp->self.obj >= 0 && ctx->objects[sp->self.obj].type > SR_OBJ_BOX)
        return 0;
    for (i = 0; i < sp->n; i++)
        if (!sr_caster_has_lanes(&sp->casters[i]))
            return 0;
    return 1;
}

static unsigned sr_lane_count(unsigned bits)
{
    return (bits & 1u) + ((bits >> 1) & 1u) + ((bits >> 2) & 1u) + ((bits >> 3) & 1u);
}

/* sr_sphere_any_hit per lane, for the lanes in `open` */
static SR_HOT_INLINE unsigned sr_sphere_lanes(const sr_caster *c, const sr_v3x4 *d, sr_f4 tmax, unsigned open)
{
    const sr_f4 zero = sr_f4_all(0), tmin = sr_f4_all(SR_SHADOW_TMIN);
    sr_f4 b = sr_f4_dot1(c->f, d), cc = sr_f4_all(c->c), disc, h, t;
    sr_m4 go, hit;
    if (c->c > 0)
        go = ~(b > zero);                     /* outside, moving away: 0 */
    else
        go = ~(sr_m4){ 0, 0, 0, 0 };
    if (c->naive) {
        disc = b * b - cc;                    /* sr_wmul(b, b) - c */
    } else {
        sr_f4 px = sr_f4_all(c->f.x) - d->x * b, py = sr_f4_all(c->f.y) - d->y * b,
              pz = sr_f4_all(c->f.z) - d->z * b;
        disc = sr_f4_all(c->r2) - ((px * px + py * py) + pz * pz);
    }
    go &= ~(disc < zero);
    if (!(sr_m4_bits(go) & open))
        return 0;
    h = sr_f4_sqrt(disc);
    t = h - b;                                /* the far root */
    hit = (t > tmin) & (t < tmax);
    if (c->c > 0) {
        /* the near root c / (h - b); if it is not past tmin, the far one */
        sr_f4 tn = cc / t;
        sr_m4 near = tn > tmin;
        hit = (near & (tn < tmax)) | (~near & hit);
    }
    return sr_m4_bits(go & hit) & open;
}

/* the plane test of sr_caster_blocks per lane */
static SR_HOT_INLINE unsigned sr_plane_lanes(const sr_caster *c, const sr_context *ctx, const sr_v3x4 *d,
                                             sr_f4 tmax, unsigned open)
{
    sr_f4 den = sr_f4_dot1(ctx->objects[c->index].g.plane.normal, d);
    sr_f4 num = sr_f4_all(c->num), lo = sr_f4_all(SR_SHADOW_TMIN) * den, hi = tmax * den;
    sr_m4 neg = den < sr_f4_all(0);
    sr_m4 hit = (neg & (num < lo) & (num > hi)) | (~neg & (num > lo) & (num < hi));
    hit &= ~(sr_f4_abs(den) < sr_f4_all(SR_PARALLEL_EPS));
    return sr_m4_bits(hit) & open;
}

static SR_HOT_INLINE unsigned sr_caster_lanes(const sr_caster *c, const sr_context *ctx, const sr_v3x4 *d,
                                              sr_f4 tmax, unsigned open)
{
    switch ((sr_obj_type)c->type) {
    case SR_OBJ_SPHERE: return sr_sphere_lanes(c, d, tmax, open);
    case SR_OBJ_PLANE: return sr_plane_lanes(c, ctx, d, tmax, open);
    case SR_OBJ_BOX:                          /* sr_shadow_lanes_ok refused these */
    case SR_OBJ_DISC:
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    return 0;
}

/* sr_self_blocks per lane */
static SR_HOT_INLINE unsigned sr_self_lanes(const sr_shadow_point *sp, const sr_context *ctx, const sr_v3x4 *d,
                              const sr_v3x4 *s)
{
    const sr_object *o;
    sr_f4 nd;
    sr_m4 heading, out = { 0, 0, 0, 0 };
    if (sp->self.obj < 0)
        return 0;
    o = &ctx->objects[sp->self.obj];
    if (!sr_object_convex_solid(o) || o->no_shadow)
        return 0;
    nd = sr_f4_dot1(sp->self.n, d);
    heading = sp->self.inside ? nd > sr_f4_all(0) : nd < sr_f4_all(0);
    if (!sr_m4_bits(heading))
        return 0;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: {
        sr_vec3 ce = o->g.sphere.centre;
        sr_real rad = o->g.sphere.radius;
        sr_f4 fx = s->x - sr_f4_all(ce.x), fy = s->y - sr_f4_all(ce.y), fz = s->z - sr_f4_all(ce.z);
        sr_f4 r4 = sr_f4_all(rad);
        out = (sr_f4_abs(fx) > r4) | (sr_f4_abs(fy) > r4) | (sr_f4_abs(fz) > r4);
        out |= ((fx * fx + fy * fy) + fz * fz) > sr_f4_all(rad * rad);
        break;
    }
    case SR_OBJ_BOX: {
        sr_vec3 lo = o->g.box.lo, hi = o->g.box.hi;
        out = (s->x < sr_f4_all(lo.x)) | (s->x > sr_f4_all(hi.x)) | (s->y < sr_f4_all(lo.y)) |
              (s->y > sr_f4_all(hi.y)) | (s->z < sr_f4_all(lo.z)) | (s->z > sr_f4_all(hi.z));
        break;
    }
    case SR_OBJ_PLANE:       /* not a convex solid: returned above */
    case SR_OBJ_DISC:        /* sr_shadow_lanes_ok refused these */
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED: /* sr_shadow_lanes_ok refused it */
        break;
    }
    return sr_m4_bits(heading & out);
}

/* The pyramid's faces: its four sides through p, one a lane, as outward
 * normals n of length len (not divided out: a sphere's test multiplies
 * instead), and its base through corner[0] as a unit normal bn. The
 * pyramid lies in n.(x - p) <= 0 and bn.(x - corner[0]) <= 0 to within
 * 1/256 of its size; a face that does not hold the other corners (or p)
 * so is off (its bit clear in the result; *base 0 for the base), as is a
 * degenerate one (p near the base's plane). */
typedef struct sr_pyramid {
    sr_v3x4 n;
    sr_f4 len;
    unsigned sides;          /* bit i: side i (p, corner i, corner i + 1) holds */
    int base;
    sr_vec3 bn;
    sr_real emax;            /* the longest edge from p */
} sr_pyramid;

static void sr_pyramid_faces(sr_vec3 p, const sr_vec3 *corner, sr_pyramid *py)
{
    sr_v3x4 e, e1;
    sr_f4 v[4], side, tol, e2;
    sr_vec3 a, b, c;
    sr_real l, sb, emax = 0;
    sr_m4 ok, flip;
    int i, j;
    for (i = 0; i < 4; i++) {
        e.x[i] = corner[i].x - p.x;
        e.y[i] = corner[i].y - p.y;
        e.z[i] = corner[i].z - p.z;
    }
    for (i = 0; i < 4; i++) {           /* lane i: edge i + 1 */
        e1.x[i] = e.x[(i + 1) & 3];
        e1.y[i] = e.y[(i + 1) & 3];
        e1.z[i] = e.z[(i + 1) & 3];
    }
    e2 = sr_f4_sqrt((e.x * e.x + e.y * e.y) + e.z * e.z);
    for (i = 0; i < 4; i++)
        emax = sr_max(emax, e2[i]);
    py->emax = emax;
    /* the sides: n = e_i x e_(i+1), turned away from the other corners
     * (the largest |n.e_j| decides), kept where every corner is inside */
    py->n.x = e.y * e1.z - e.z * e1.y;
    py->n.y = e.z * e1.x - e.x * e1.z;
    py->n.z = e.x * e1.y - e.y * e1.x;
    py->len = sr_f4_sqrt((py->n.x * py->n.x + py->n.y * py->n.y) + py->n.z * py->n.z);
    side = sr_f4_all(0);
    for (j = 0; j < 4; j++) {
        sr_vec3 ej = sr_v3(e.x[j], e.y[j], e.z[j]);
        v[j] = sr_f4_dot1(ej, &py->n);
        side = sr_f4_select(sr_f4_abs(v[j]) > sr_f4_abs(side), v[j], side);
    }
    flip = side > sr_f4_all(0);
    py->n.x = sr_f4_select(flip, -py->n.x, py->n.x);
    py->n.y = sr_f4_select(flip, -py->n.y, py->n.y);
    py->n.z = sr_f4_select(flip, -py->n.z, py->n.z);
    tol = py->len * sr_f4_all(emax * SR_R(1.0 / 256));
    ok = py->len > sr_f4_all(emax * emax * SR_R(1e-3));
    for (j = 0; j < 4; j++)
        ok &= ~(sr_f4_select(flip, -v[j], v[j]) > tol);
    py->sides = sr_m4_bits(ok);
    /* the base: away from p, kept where the corners lie in its plane */
    a = sr_v3_sub(corner[1], corner[0]);
    b = sr_v3_sub(corner[3], corner[0]);
    c = sr_v3_cross(a, b);
    l = sr_v3_len(c);
    py->base = 0;
    if (!(l > emax * emax * SR_R(1e-3)))
        return;
    c = sr_v3_div(c, l);
    sb = sr_v3_dot(c, sr_v3_sub(p, corner[0]));
    if (sb > 0)
        c = sr_v3_neg(c);
    for (j = 0; j < 4; j++)
        if (sr_v3_dot(c, sr_v3_sub(corner[j], corner[0])) > emax * SR_R(1.0 / 256))
            return;
    py->bn = c;
    py->base = 1;
}

void sr_shadow_lanes_casters(const sr_shadow_point *sp, const sr_context *ctx, const sr_vec3 *corner,
                             sr_lane_casters *lc)
{
    sr_pyramid py;
    sr_real emax = 0;
    int i, j;
    lc->n = 0;
    if (!corner) {
        for (i = 0; i < sp->n; i++)
            lc->idx[lc->n++] = (uint8_t)i;
        return;
    }
    sr_pyramid_faces(sp->p, corner, &py);
    emax = py.emax;
    for (i = 0; i < sp->n; i++) {
        const sr_caster *c = &sp->casters[i];
        const sr_object *o = &ctx->objects[c->index];
        int drop = 0;
        switch ((sr_obj_type)c->type) {
        case SR_OBJ_SPHERE: {
            /* apart from a face by r + m: n.(centre - p) = -n.f >= (r + m) |n| */
            sr_real r = o->g.sphere.radius;
            sr_real rm = r + (sr_v3_len(c->f) + r + emax) * SR_R(1.0 / 64);
            drop = (sr_m4_bits(-sr_f4_dot1(c->f, &py.n) >= sr_f4_all(rm) * py.len) & py.sides) != 0;
            if (!drop && py.base)
                drop = sr_v3_dot(py.bn, sr_v3_sub(o->g.sphere.centre, corner[0])) >= rm;
            break;
        }
        case SR_OBJ_PLANE: {
            /* p and the corners strictly on one side: no segment crosses */
            sr_vec3 pn = o->g.plane.normal;
            sr_real m = (emax + sr_abs(c->num) + sr_abs(o->g.plane.dist)) * SR_R(1.0 / 64);
            int above = 0, below = 0;
            above += -c->num > m;
            below += -c->num < -m;
            for (j = 0; j < 4; j++) {
                sr_real v = sr_v3_dot(pn, corner[j]) - o->g.plane.dist;
                above += v > m;
                below += v < -m;
            }
            drop = above == 5 || below == 5;
            break;
        }
        case SR_OBJ_BOX:
        case SR_OBJ_DISC:
        case SR_OBJ_CONE:
        case SR_OBJ_TRIANGLE:
        case SR_OBJ_TRANSFORMED:
            break;
        }
        if (!drop)
            lc->idx[lc->n++] = (uint8_t)i;
    }
}

static SR_HOT_INLINE unsigned sr_lanes_trace(const sr_shadow_point *sp, const sr_context *ctx,
                                             const sr_lane_casters *lc, const sr_v3x4 *s, unsigned valid,
                                             uint32_t *last, uint64_t *cache_hits)
{
    sr_v3x4 d;
    sr_f4 dist, inv, tmax;
    unsigned open, blocked, m;
    int i, first = -1;
    /* sr_trace_to: d = s - p, dist = |d|; a sample within 2 tmin is lit */
    d.x = s->x - sr_f4_all(sp->p.x);
    d.y = s->y - sr_f4_all(sp->p.y);
    d.z = s->z - sr_f4_all(sp->p.z);
    dist = sr_f4_sqrt((d.x * d.x + d.y * d.y) + d.z * d.z);
    open = valid & sr_m4_bits(dist > sr_f4_all(SR_SHADOW_TMIN * 2));
    if (!open)
        return valid;
    /* r.d = d / dist, as sr_v3_div: times 1/dist */
    inv = sr_f4_all(SR_R(1)) / dist;
    d.x = d.x * inv;
    d.y = d.y * inv;
    d.z = d.z * inv;
    /* sr_shadow_blocked */
    tmax = dist - sr_f4_all(SR_SHADOW_TMIN);
    blocked = sr_self_lanes(sp, ctx, &d, s) & open;
    open &= ~blocked;
    if (open && *last) {
        for (i = 0; i < lc->n; i++)
            if (sp->casters[lc->idx[i]].index == (int32_t)(*last - 1u)) {
                first = i;
                m = sr_caster_lanes(&sp->casters[lc->idx[i]], ctx, &d, tmax, open);
                *cache_hits += sr_lane_count(m);
                blocked |= m;
                open &= ~m;
                break;
            }
    }
    for (i = 0; i < lc->n && open; i++) {
        const sr_caster *c = &sp->casters[lc->idx[i]];
        if (i == first)
            continue;
        m = sr_caster_lanes(c, ctx, &d, tmax, open);
        if (m) {
            *last = (uint32_t)c->index + 1u;
            blocked |= m;
            open &= ~m;
        }
    }
    return valid & ~blocked;
}

unsigned sr_shadow_lanes(const sr_shadow_point *sp, const sr_context *ctx, const sr_lane_casters *lc,
                         const sr_v3x4 *s, unsigned valid, uint32_t *last, uint64_t *cache_hits)
{
    return sr_lanes_trace(sp, ctx, lc, s, valid, last, cache_hits);
}

/* Is culling the casters worth its cost at each point? Only where a point
 * casts enough rows of lanes (measured: a 4x4 grid renders fastest without
 * it, 8x8 and 16x16 with it). The answer never changes which samples are
 * lit, only how fast they are found. */
#define SR_CULL_MIN_ROWS 8

static int sr_cull_pays(const sr_light *l)
{
    return l->n1 * ((l->n2 + SR_NLANES - 1) / SR_NLANES) >= SR_CULL_MIN_ROWS;
}

/* The row sums add each lit lane's weight in a lane of their own; integer
 * sums do not depend on their order, so this is the scalar row sum. */
uint32_t sr_shadow_lanes_grid(const sr_shadow_point *sp, const sr_context *ctx, const sr_light *l,
                              uint32_t *last, uint64_t *cache_hits)
{
    const sr_f4 lane = { 0, 1, 2, 3 };
    const sr_m4 lane_bit = { 1, 2, 4, 8 };
    sr_f4 go_x = sr_f4_all(l->grid_origin.x), go_y = sr_f4_all(l->grid_origin.y),
          go_z = sr_f4_all(l->grid_origin.z);
    sr_f4 st_x = sr_f4_all(l->step2.x), st_y = sr_f4_all(l->step2.y), st_z = sr_f4_all(l->step2.z);
    sr_m4 wq[(SR_MAX_AREA_SIZE + SR_NLANES - 1) / SR_NLANES];   /* wv, 4 a vector, 0 past n2 */
    uint32_t sum = 0;
    int u, v, k;
    sr_lane_casters lc;
    /* culling costs about two rows of lanes at each point: on a small grid
     * (dof_near's 4x4: four rows) it costs more than it saves */
    if (l->n1 > 1 && l->n2 > 1 && sr_cull_pays(l)) {
        sr_vec3 corner[4], e1 = sr_v3_scale(l->step1, sr_from_int(l->n1 - 1)),
                           e2 = sr_v3_scale(l->step2, sr_from_int(l->n2 - 1));
        corner[0] = l->grid_origin;
        corner[1] = sr_v3_add(l->grid_origin, e1);
        corner[2] = sr_v3_add(corner[1], e2);
        corner[3] = sr_v3_add(l->grid_origin, e2);
        sr_shadow_lanes_casters(sp, ctx, corner, &lc);
    } else {
        sr_shadow_lanes_casters(sp, ctx, NULL, &lc);
    }
    for (v = 0; v < l->n2; v += SR_NLANES)
        for (k = 0; k < SR_NLANES; k++)
            wq[v / SR_NLANES][k] = v + k < l->n2 ? (int32_t)l->wv[v + k] : 0;
    for (u = 0; u < l->n1; u++) {
        sr_vec3 su = sr_v3_scale(l->step1, sr_from_int(u));
        sr_f4 su_x = sr_f4_all(su.x), su_y = sr_f4_all(su.y), su_z = sr_f4_all(su.z);
        sr_m4 row4 = { 0, 0, 0, 0 };
        for (v = 0; v < l->n2; v += SR_NLANES) {
            sr_f4 fv = sr_f4_all(sr_from_int(v)) + lane;    /* exact: small integers */
            unsigned valid = l->n2 - v >= SR_NLANES ? (1u << SR_NLANES) - 1u : (1u << (l->n2 - v)) - 1u;
            unsigned lit;
            sr_v3x4 s;
            s.x = go_x + (su_x + st_x * fv);
            s.y = go_y + (su_y + st_y * fv);
            s.z = go_z + (su_z + st_z * fv);
            lit = sr_lanes_trace(sp, ctx, &lc, &s, valid, last, cache_hits);
            if (!lit)
                continue;
            row4 += wq[v / SR_NLANES] & (((sr_m4){ (int32_t)lit, (int32_t)lit, (int32_t)lit, (int32_t)lit } & lane_bit) != 0);
        }
        sum += (uint32_t)(row4[0] + row4[1] + row4[2] + row4[3]) * l->wu[u];
    }
    return sum;
}

#endif
