/* transparency.h - filter and transmit (POV-Ray 3.7's meaning, without
 * refraction): the materials' constants, and the colour a shadow ray keeps
 * through the transparent objects it crosses. */
#ifndef SR_TRANSPARENCY_H
#define SR_TRANSPARENCY_H

#include "geom.h"
#include "shadow.h"

/* Init-time: each material's opacity and pass colour, the objects that
 * filter shadow rays (marked SR_SHADOW_FILTERS: the opaque tests skip
 * them), ctx->filters. -1: no memory. */
int sr_transparency_prepare(sr_context *ctx);

/* A transparent material's opacity, 1 - filter - transmit (it scales
 * ambient and diffuse), and its pass colour, pigment * filter + transmit
 * (what comes through). */
static inline sr_real sr_material_opacity(const sr_material *m)
{
    return SR_R(1) - m->filter - m->transmit;
}
static inline sr_rgb sr_material_pass(const sr_material *m)
{
    return sr_rgb3(sr_mul(m->pigment.r, m->filter) + m->transmit, sr_mul(m->pigment.g, m->filter) + m->transmit,
                   sr_mul(m->pigment.b, m->filter) + m->transmit);
}

/* POV-Ray's greyscale (0.297 r + 0.589 g + 0.114 b). */
sr_real sr_rgb_grey(sr_rgb c);

/* The light that passes the transparent objects between sp->p and the light
 * sample s (r: unit direction, dist: |s - p|): the product of the pass
 * colours of every surface crossed, as POV-Ray's shadow ray multiplies by
 * each one it meets. Opaque objects are not looked at (sr_shadow_blocked). */
sr_rgb sr_shadow_filter(const sr_shadow_point *sp, const sr_context *ctx, const sr_ray *r, sr_real dist);

#endif
