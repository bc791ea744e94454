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
 */
#include "shadow.h"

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

void sr_shadow_point_init(sr_shadow_point *sp, const sr_context *ctx, sr_vec3 p, int skip)
{
    int i;
    sp->p = p;
    sp->skip = skip;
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
        if (o->type == SR_OBJ_SPHERE) {
            c->f = sr_v3_sub(p, o->g.sphere.centre);
            c->r2 = sr_wmul(o->g.sphere.radius, o->g.sphere.radius);
            c->c = sr_v3_dotw(c->f, c->f) - c->r2;
            c->naive = c->c < c->r2 * SR_NAIVE_RATIO;
        } else if (o->type == SR_OBJ_PLANE) {
            c->num = o->g.plane.dist - sr_v3_dot(o->g.plane.normal, p);
        }
    }
}

static SR_HOT_INLINE int sr_caster_blocks(const sr_caster *c, const sr_context *ctx, const sr_ray *r, sr_real tmax)
{
    if (c->type == SR_OBJ_SPHERE)
        return sr_sphere_any_hit(c->f, c->c, c->r2, c->naive, r->d, tmax);
    if (c->type == SR_OBJ_PLANE) {
        sr_real den = sr_v3_dot(ctx->objects[c->index].g.plane.normal, r->d);
        if (sr_abs(den) < SR_PARALLEL_EPS)
            return 0;
        if (den < 0)
            return c->num < sr_smul(SR_SHADOW_TMIN, den) && c->num > sr_smul(tmax, den);
        return c->num > sr_smul(SR_SHADOW_TMIN, den) && c->num < sr_smul(tmax, den);
    }
    {
        sr_hit h;
        return sr_object_intersect(&ctx->objects[c->index], r, SR_SHADOW_TMIN, tmax, &h) &&
               h.t > SR_SHADOW_TMIN;
    }
}

int sr_shadow_blocked(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r,
                      sr_real dist, uint32_t *last)
{
    sr_real tmax = dist - SR_SHADOW_TMIN;
    int i, first = -1;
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
