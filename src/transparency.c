/* transparency.c - filter and transmit in plain pigments, as POV-Ray 3.7
 * computes them for a surface without refraction (an interior of ior 1):
 *
 *   colour = opacity * (ambient + diffuse terms) + highlights
 *          + pass * colour of the ray continued through the surface
 *   opacity = 1 - filter - transmit      (3.7's; before 3.7 POV-Ray used
 *                                         1 - filter max(rgb) - transmit)
 *   pass    = pigment * filter + transmit, per channel
 *
 * Phong and specular are not scaled by the opacity (POV-Ray passes the
 * attenuation to the diffuse term only). The continued ray starts at the hit
 * point in the same direction and takes no trace level (POV-Ray traces it
 * as a "continued" ray): it is traced while the surface's level is below
 * max_trace_level, the path's weight (times max(pass)) stays at or above
 * adc_bailout and greyscale(pass) above it -- and, POV-Ray having no such
 * limit, while the path has crossed fewer than SR_MAX_TRANSMIT transparent
 * surfaces (shade.c).
 *
 * Shadow rays: every crossing of a transparent object between the point and
 * the light multiplies the light by that surface's pass colour (a filter
 * sphere tints twice, entering and leaving, as in POV-Ray); an opaque object
 * blocks as before. The opaque tests skip the transparent objects (their
 * no_shadow has SR_SHADOW_FILTERS), so the corners-first umbra tests and the
 * caster tables only ever see opaque ones.
 */
#include "transparency.h"
#include "util.h"

sr_real sr_rgb_grey(sr_rgb c)
{
    return sr_mul(SR_R(0.297), c.r) + sr_mul(SR_R(0.589), c.g) + sr_mul(SR_R(0.114), c.b);
}

int sr_transparency_prepare(sr_context *ctx)
{
    int i, n = 0;
    ctx->transparent_materials = ctx->both_materials = 0;
    ctx->filters = 0;
    ctx->nfilters = 0;
    ctx->pass_max = 0;
    for (i = 0; i < ctx->nmaterials; i++) {
        sr_material *m = &ctx->materials[i];
        sr_rgb pass;
        m->transparent = !m->pattern && (m->filter != 0 || m->transmit != 0);
        if (!m->transparent)
            continue;
        pass = sr_material_pass(m);
        ctx->transparent_materials++;
        if (sr_rgb_maxc(m->finish.reflection) > 0)
            ctx->both_materials++;
        if (sr_rgb_maxc(pass) > ctx->pass_max)
            ctx->pass_max = sr_rgb_maxc(pass);
    }
    if (!ctx->transparent_materials)
        return 0;
    for (i = 0; i < ctx->nobjects; i++) {
        sr_object *o = &ctx->objects[i];
        if (ctx->materials[o->material].transparent) {
            o->no_shadow = (uint8_t)(o->no_shadow | SR_SHADOW_FILTERS);
            if (!(o->no_shadow & SR_NO_SHADOW))
                n++;
        }
    }
    if (!n)
        return 0;
    ctx->filters = (uint32_t *)sr_arena_alloc(&ctx->arena, sizeof(uint32_t) * (size_t)n);
    if (!ctx->filters)
        return -1;
    for (i = 0; i < ctx->nobjects; i++)
        if (ctx->objects[i].no_shadow == SR_SHADOW_FILTERS)
            ctx->filters[ctx->nfilters++] = (uint32_t)i;
    return 0;
}

/* Crossings of one object by the segment (SR_SHADOW_TMIN, tmax): nearest
 * first, each past the last by SR_SHADOW_TMIN (POV-Ray moves the shadow ray
 * to each hit and searches again beyond its tolerance). A shape has at most
 * four (a cone's side twice, its caps); the bound keeps the loop finite. */
#define SR_MAX_CROSSINGS 4

sr_rgb sr_shadow_filter(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_real dist)
{
    sr_rgb f = sr_rgb3(SR_R(1), SR_R(1), SR_R(1));
    sr_real tmax = dist - SR_SHADOW_TMIN;
    int i;
    for (i = 0; i < ctx->nfilters; i++) {
        const sr_object *o = &ctx->objects[ctx->filters[i]];
        const sr_rgb pass_colour = sr_material_pass(&ctx->materials[o->material]), *pass = &pass_colour;
        sr_real t0 = SR_SHADOW_TMIN;
        int k;
        /* a flat surface meets the ray from a point on it only there */
        if ((int)ctx->filters[i] == sp->self.obj && !sr_object_convex_solid(o) &&
            (sr_object_shape(o) == SR_OBJ_PLANE || sr_object_shape(o) == SR_OBJ_DISC ||
             sr_object_shape(o) == SR_OBJ_TRIANGLE))
            continue;
        for (k = 0; k < SR_MAX_CROSSINGS; k++) {
            sr_hit h;
            if (!(t0 < tmax) || !sr_object_intersect(o, r, t0, tmax, &h) || !(h.t > SR_SHADOW_TMIN))
                break;
            f = sr_rgb_mul(f, *pass);
            t0 = h.t + SR_SHADOW_TMIN;
        }
        if (f.r == 0 && f.g == 0 && f.b == 0)
            break;
    }
    return f;
}
