/* normalize.c - fixed point only: scale the scene at load so that its
 * finite geometry spans about 16 units.
 *
 * Q16.16 holds |x| < 32768 in steps of 1.5e-5. A scene modelled in
 * hundreds of units would overflow squared distances (181^2 = 32761), and
 * one modelled in hundredths would keep only a few significant bits of each
 * coordinate. Shading is invariant under a uniform scale of the scene (light
 * directions, normals and fade ratios d/fade_distance do not change), so
 * every position and length is multiplied by a power of two chosen here:
 * exact shifts, the same on every architecture. The float build renders
 * the scene as written.
 */
#include "normalize.h"

#if SR_FIXED

/* The sums below are taken in 64 bits: each value is at most 16383 (the
 * parser's limit), but a light's centre plus both axes reaches 3 x 16383. */
static int64_t sr_absmax3(sr_vec3 v)
{
    return sr_max(sr_abs(v.x), sr_max(sr_abs(v.y), sr_abs(v.z)));
}

static int64_t sr_max64(int64_t a, int64_t b) { return a > b ? a : b; }

/* The largest coordinate or length of anything finite in the scene, in
 * Q16.16 units (may exceed 32767). */
static int64_t sr_scene_extent(const sr_context *ctx)
{
    int64_t e = sr_absmax3(ctx->cam.location);
    int i;
    e = sr_max64(e, ctx->cam.focal_distance);
    e = sr_max64(e, ctx->cam.aperture);
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        if (o->type == SR_OBJ_SPHERE)
            e = sr_max64(e, sr_absmax3(o->g.sphere.centre) + o->g.sphere.radius);
        else if (o->type == SR_OBJ_PLANE)
            e = sr_max64(e, sr_abs(o->g.plane.dist));
        else
            e = sr_max64(e, sr_max64(sr_absmax3(o->g.box.lo), sr_absmax3(o->g.box.hi)));
    }
    for (i = 0; i < ctx->nlights; i++) {
        const sr_light *l = &ctx->lights[i];
        /* an axis with one sample is not sampled: it does not count */
        e = sr_max64(e, sr_absmax3(l->pos) + (l->n1 > 1 ? sr_absmax3(l->axis1) : 0) +
                            (l->n2 > 1 ? sr_absmax3(l->axis2) : 0));
    }
    return e;
}

/* x * 2^k, rounded to nearest for k < 0 */
static sr_real sr_shift(sr_real x, int k)
{
    if (k >= 0)
        return (sr_real)((int64_t)x * ((int64_t)1 << k));
    return (sr_real)(((int64_t)x + ((int64_t)1 << (-k - 1))) >> -k);
}

static sr_vec3 sr_shift3(sr_vec3 v, int k)
{
    return sr_v3(sr_shift(v.x, k), sr_shift(v.y, k), sr_shift(v.z, k));
}

int sr_scene_normalize(sr_context *ctx)
{
    int64_t e = sr_scene_extent(ctx);
    int k = 0, i;
    /* bring e into [8, 16) (e < 2^16 * 49149 < 2^32: at most 12 halvings) */
    while (e > 0 && e < SR_R(8) && k < 14) {
        e = e * 2;
        k++;
    }
    while (e >= SR_R(16) && k > -14) {
        e = e / 2;
        k--;
    }
    ctx->scale_log2 = k;
    /* fade_distance is not part of the extent (it may be far larger than
     * the scene): it is kept in Q32.32, where fade_distance * 2^k is exact
     * for every k in [-14, 14] (16383 * 2^14 * 2^32 < 2^63), and the fade
     * takes ratios of it without overflow (sr_wratio) */
    for (i = 0; i < ctx->nlights; i++) {
        sr_light *l = &ctx->lights[i];
        l->fade_w = (sr_wide)l->fade_distance << (16 + k);
    }
    if (k == 0)
        return 0;
    ctx->cam.location = sr_shift3(ctx->cam.location, k);
    ctx->cam.focal_distance = sr_shift(ctx->cam.focal_distance, k);
    ctx->cam.aperture = sr_shift(ctx->cam.aperture, k);
    ctx->cam.lens_radius = sr_shift(ctx->cam.lens_radius, k);
    for (i = 0; i < ctx->nobjects; i++) {
        sr_object *o = &ctx->objects[i];
        if (o->type == SR_OBJ_SPHERE) {
            o->g.sphere.centre = sr_shift3(o->g.sphere.centre, k);
            o->g.sphere.radius = sr_shift(o->g.sphere.radius, k);
            if (o->g.sphere.radius <= 0)
                return o->line;
        } else if (o->type == SR_OBJ_PLANE) {
            o->g.plane.dist = sr_shift(o->g.plane.dist, k);
        } else {
            o->g.box.lo = sr_shift3(o->g.box.lo, k);
            o->g.box.hi = sr_shift3(o->g.box.hi, k);
        }
    }
    for (i = 0; i < ctx->nlights; i++) {
        sr_light *l = &ctx->lights[i];
        l->pos = sr_shift3(l->pos, k);
        l->axis1 = sr_shift3(l->axis1, k);
        l->axis2 = sr_shift3(l->axis2, k);
    }
    return 0;
}

#else

int sr_scene_normalize(sr_context *ctx)
{
    int i;
    ctx->scale_log2 = 0;
    for (i = 0; i < ctx->nlights; i++)
        ctx->lights[i].fade_w = ctx->lights[i].fade_distance;
    return 0;
}

#endif
