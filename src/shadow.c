/* shadow.c - any-hit tests for shadow rays, with per-point constants.
 *
 * Sphere: with f = p - c and unit d, b = f.d and c = |f|^2 - r^2, the ray
 * hits where t^2 + 2bt + c = 0. A sphere behind an origin outside it
 * (b > 0, c > 0) is rejected at once. The discriminant b^2 - c cancels
 * badly only when |f| >> r (a small sphere far away): there the stable
 * r^2 - |f - (f.d)d|^2 of geom.c is used instead. In fixed point b^2 and c
 * are exact Q32.32 integers but b is rounded: see SR_NAIVE_RATIO.
 * The near root of an outside origin is c / (h - b), the stable form.
 *
 * Plane: t = (dist - n.p) / n.d; the numerator is per point, and the test
 * t in (tmin, tmax) is made by multiplication, without the division.
 *
 * The object p lies on (sp->self) is never intersected: the root at p
 * itself is only known up to p's rounding error, which no fixed tolerance
 * bounds (on a 16,000-unit sphere in float it exceeds 1e-3). It is decided
 * exactly instead, with a sign test and an inside test, the same in both
 * maths:
 *
 * - A sphere or a box O is convex, so the points of the ray inside O form
 *   one interval. p is on O's surface: the interval starts at t = 0 when d
 *   heads into O (strictly into the half-space of p's tangent plane that
 *   holds O), and is the point p alone otherwise. Heading in, the ray leaves
 *   O again at some t_exit > 0, and it has crossed O's surface before the
 *   light sample s iff t_exit < dist, i.e. iff s lies outside O. So
 *       O blocks  <=>  d heads into O  and  s is not inside O.
 *   Seen from outside, n (turned toward the viewer) points out of O: d heads
 *   in iff n.d < 0. Seen from inside, n points into O: iff n.d > 0. With
 *   n.d = 0 the ray only grazes O (POV-Ray finds no crossing beyond its
 *   tolerance): not blocked. This is what POV-Ray computes for area-light
 *   samples below the tangent plane (the ray enters the object and leaves
 *   it before the sample), and for a point inside a sky sphere: an interior
 *   light is never shadowed by the sphere, an exterior one always is.
 *   POV-Ray only counts an exit beyond its 1e-3 tolerance, so it lights
 *   the samples just below the tangent plane, and those seen from within
 *   1e-3 of a box's edge (where n is one face's and the ray may leave
 *   through the other): a level or two at grazing light (area_close in
 *   tests/parity: 95.7 dB).
 * - A plane meets the ray from p only at p itself: it never blocks (POV-Ray:
 *   the same; a plane lit by an area light half below it renders as with the
 *   plane skipped).
 * - Point lights: shade.c casts no shadow ray unless n.L > 0 (and >= 1e-10)
 *   at the light, with L computed by the same subtraction, length and division as
 *   the shadow ray's d, so n.d >= 0 bit for bit: a convex object seen from
 *   outside never shadows itself, and a light inside a sphere or box seen
 *   from inside is inside O. Shadowed twins of shadowless ones are
 *   therefore exact for point lights.
 */
#include "shadow.h"
#include "scene_query.h"
#include "shape.h"
#include "transform.h"

/* |f|^2 below this times r^2: b^2 - c loses at most ~1e-7 * 1e4 = 1e-3 of
 * the discriminant's magnitude, far below a pixel's worth. In fixed point
 * b = f.d is rounded to 2^-17 and d itself to ~2^-16 of its length, so
 * b^2 - c is off by up to ~2 |f|^2 2^-16: with |f|^2 < 64 r^2 that is under
 * 0.2 % of r^2. Past it (a small sphere seen from a far point, e.g. the
 * inside of a sky sphere) the short form gives false shadows. */
#if SR_FIXED
#define SR_NAIVE_RATIO 64
#else
#define SR_NAIVE_RATIO SR_R(1e4)
#endif

void sr_shadow_point_init(sr_shadow_point *sp, const sr_context *ctx, sr_vec3 p, const sr_shadow_self *self)
{
    int i, skip = self ? self->obj : -1;
    sp->p = p;
    sp->skip = skip;
    if (self)
        sp->self = *self;
    else
        sp->self.obj = -1;
    sp->n = 0;
    sp->flat = !ctx->bvh && ctx->nobjects <= SR_SHADOW_FLAT_MAX;
    if (!sp->flat)
        return;
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        sr_caster *c;
        if (o->no_shadow || i == skip)
            continue;
        c = &sp->casters[sp->n++];
        c->index = i;
        c->type = o->type;
        switch ((sr_obj_type)o->type) {
        case SR_OBJ_SPHERE:
            c->f = sr_v3_sub(p, o->g.sphere.centre);
            c->r2 = sr_wmul(o->g.sphere.radius, o->g.sphere.radius);
            c->c = sr_v3_dotw(c->f, c->f) - c->r2;
            c->naive = c->c < c->r2 * SR_NAIVE_RATIO;
            break;
        case SR_OBJ_PLANE:
            c->num = o->g.plane.dist - sr_v3_dot(o->g.plane.normal, p);
            break;
        case SR_OBJ_BOX:     /* no per-point constants: sr_object_intersect */
        case SR_OBJ_DISC:
        case SR_OBJ_CONE:
        case SR_OBJ_TRIANGLE:
        case SR_OBJ_TRANSFORMED:
            break;
        }
    }
}

static SR_HOT_INLINE int sr_caster_blocks(const sr_caster *c, const sr_context *ctx, const sr_ray *r, sr_real tmax)
{
    switch ((sr_obj_type)c->type) {
    case SR_OBJ_SPHERE:
        return sr_sphere_any_hit(c->f, c->c, c->r2, c->naive, r->d, tmax);
    case SR_OBJ_PLANE: {
        sr_real den = sr_v3_dot(ctx->objects[c->index].g.plane.normal, r->d);
        if (sr_abs(den) < SR_PARALLEL_EPS)
            return 0;
        if (den < 0)
            return c->num < sr_smul(SR_SHADOW_TMIN, den) && c->num > sr_smul(tmax, den);
        return c->num > sr_smul(SR_SHADOW_TMIN, den) && c->num < sr_smul(tmax, den);
    }
    case SR_OBJ_BOX:
    case SR_OBJ_DISC:
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    {
        sr_hit h;
        return sr_object_intersect(&ctx->objects[c->index], r, SR_SHADOW_TMIN, tmax, &h) &&
               h.t > SR_SHADOW_TMIN;
    }
}

/* Does the object p lies on block the ray toward s? (see the top) */
static SR_HOT_INLINE int sr_self_blocks(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_vec3 s,
                                       sr_real tmax)
{
    const sr_object *o;
    sr_real nd;
    if (sp->self.obj < 0)
        return 0;
    o = &ctx->objects[sp->self.obj];
    if (!sr_object_convex_solid(o) || o->no_shadow)   /* flat ones never block; an open cone may */
        return o->type == SR_OBJ_CONE && !o->no_shadow && sr_cone_self_blocks(o, sp->p, r->d, tmax);
    nd = sr_v3_dot(sp->self.n, r->d);
    if (sp->self.inside ? !(nd > 0) : !(nd < 0))
        return 0;                     /* leaves O (or grazes it) at p */
    /* heading into O: it blocks unless the sample lies on or inside O (on
     * O's surface it is where the ray leaves, which POV-Ray's dist - 1e-3
     * bound does not count). No squares of a far sample's offsets: they
     * could overflow fixed point. A transformed object: the same test of
     * its base on the sample in object space. */
    if (sr_is_transformed(o)) {
        s = sr_xform_point(o->g.xf, s);
        o = &o->g.xf->base;
    }
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: {
        sr_vec3 f = sr_v3_sub(s, o->g.sphere.centre);
        sr_real rad = o->g.sphere.radius;
        if (sr_abs(f.x) > rad || sr_abs(f.y) > rad || sr_abs(f.z) > rad)
            return 1;
        return sr_v3_dotw(f, f) > sr_wmul(rad, rad);
    }
    case SR_OBJ_BOX:
        return s.x < o->g.box.lo.x || s.x > o->g.box.hi.x || s.y < o->g.box.lo.y || s.y > o->g.box.hi.y ||
               s.z < o->g.box.lo.z || s.z > o->g.box.hi.z;
    case SR_OBJ_CONE:        /* closed (open ones returned above) */
        return !sr_shape_inside(o, s);
    case SR_OBJ_PLANE:       /* not convex solids: returned above */
    case SR_OBJ_DISC:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED: /* never a base */
        break;
    }
    return 0;
}

int sr_shadow_blocked(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_vec3 s,
                      sr_real dist, uint32_t *last)
{
    sr_real tmax = dist - SR_SHADOW_TMIN;
    int i, first = -1;
    if (sr_self_blocks(sp, ctx, r, s, tmax))
        return 1;
    if (!sp->flat)
        return sr_scene_occluded(ctx, r, dist, sp->skip, last);
    /* the last occluder first: the same test as the others, so the answer
     * never depends on which point was shaded before */
    if (*last) {
        for (i = 0; i < sp->n; i++)
            if (sp->casters[i].index == (int32_t)(*last - 1u)) {
                first = i;
                if (sr_caster_blocks(&sp->casters[i], ctx, r, tmax))
                    return 2;
                break;
            }
    }
    for (i = 0; i < sp->n; i++) {
        if (i != first && sr_caster_blocks(&sp->casters[i], ctx, r, tmax)) {
            *last = (uint32_t)sp->casters[i].index + 1u;
            return 1;
        }
    }
    return 0;
}

int sr_shadow_blocked_some(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_vec3 s,
                           sr_real dist, uint32_t *last, const uint8_t *idx, int n)
{
    sr_real tmax = dist - SR_SHADOW_TMIN;
    int i, first = -1;
    if (sr_self_blocks(sp, ctx, r, s, tmax))
        return 1;
    if (!sp->flat)
        return sr_scene_occluded(ctx, r, dist, sp->skip, last);
    if (*last) {
        for (i = 0; i < n; i++)
            if (sp->casters[idx[i]].index == (int32_t)(*last - 1u)) {
                first = i;
                if (sr_caster_blocks(&sp->casters[idx[i]], ctx, r, tmax))
                    return 2;
                break;
            }
    }
    for (i = 0; i < n; i++) {
        if (i != first && sr_caster_blocks(&sp->casters[idx[i]], ctx, r, tmax)) {
            *last = (uint32_t)sp->casters[idx[i]].index + 1u;
            return 1;
        }
    }
    return 0;
}
