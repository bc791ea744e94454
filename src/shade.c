/* shade.c - Phong shading (ambient, diffuse, phong, Blinn specular) and the
 * reflection chain, following POV-Ray 3.7's classic finish model:
 *
 *   colour = ambient * pigment * ambient_light
 *          + sum over lights of  light * visibility * (
 *                diffuse * pigment * (N.L)^brilliance
 *              + phong * (R.L)^phong_size          (R: the view ray mirrored)
 *              + specular * (N.H / |H|)^(1/roughness) )   (H = (V + L) / 2)
 *          + reflection * colour of the mirrored ray
 *
 * Diffuse and highlights are computed once from a light's centre; an area
 * light's grid only scales them by the unoccluded fraction. Shadowless
 * lights give no highlights (as in POV-Ray). A light adds nothing where
 * N.L < 1e-10 at its centre, and casts no shadow rays there -- except with
 * area_illumination, where (as in POV-Ray) the grid is always traced and
 * each sample's own N.L decides whether it shades (light.c).
 */
#include "shade.h"
#include "scene_query.h"
#include "transparency.h"
#if SR_ENABLE_PATTERNS
#include "pattern.h"
#endif

#define SR_NDOTL_MIN SR_R(1e-10)

#if SR_FIXED
/* How far a ray from o may hit a plane and stay within SR_HIT_MAX (geom.h):
 * SR_FAR_SHADE from within SR_ORIGIN_MAX, less from farther out. */
static sr_real sr_far_t(sr_vec3 o)
{
    sr_real m = sr_max(sr_abs(o.x), sr_max(sr_abs(o.y), sr_abs(o.z)));
    sr_real left = SR_HIT_MAX - SR_R(1) - m;
    return left < SR_FAR_SHADE ? (left > 0 ? left : 0) : SR_FAR_SHADE;
}
#endif

#if SR_ENABLE_PATTERNS
/* A pattern's colour at a hit point. On a plane the point is first put on
 * the plane exactly (along its normal: exact for an axis-aligned one), so
 * a pattern boundary that lies in the plane -- checker's and brick's at
 * y = 0 on the floor y = 0 -- is decided as POV-Ray's doubles decide it,
 * not by the hit point's rounding. Boxes are exact on their faces already
 * (sr_trace). Only patterned materials come here. */
static sr_rgb sr_pattern_at(const sr_context *ctx, const sr_object *o, const struct sr_pattern *pt, sr_vec3 p)
{
    if ((sr_obj_type)o->type == SR_OBJ_PLANE) {
        sr_vec3 nv = o->g.plane.normal;
        p = sr_v3_madd(p, nv, o->g.plane.dist - sr_v3_dot(nv, p));
    }
    return sr_pattern_colour(pt, p, ctx->scale_log2);
}
#endif

/* A cosine for a power: in fixed point at most 1. Its vectors are unit only
 * to their rounding (a sphere's normal (p - c) / r is not renormalised: on a
 * sphere of radius 0.01 it is 1.0015 long, a compiled plane's normal may be
 * 1.001), and brilliance or phong_size in the thousands would raise that
 * excess past fixed_range.c's bound of 2 on the powers, up to saturation.
 * Float's cosines exceed 1 by 1e-16 at most: it keeps POV-Ray's formula. */
#if SR_FIXED
#define sr_cos_for_pow(c) sr_min(c, SR_R(1))
#else
#define sr_cos_for_pow(c) (c)
#endif

/* The light's contribution at a point, before visibility. */
static sr_rgb sr_light_terms(const sr_material *m, const sr_rgb *pigment, const sr_light *l, sr_vec3 n,
                             sr_vec3 view_d, sr_vec3 refl_d, sr_vec3 ldir, sr_real ndotl)
{
    const sr_finish *f = &m->finish;
    sr_rgb c = sr_rgb3(0, 0, 0);
    if (f->diffuse != 0) {
        sr_real k = f->brilliance == SR_R(1) ? ndotl : sr_pow(sr_cos_for_pow(ndotl), f->brilliance);
#if SR_ENABLE_TRANSPARENCY
        if (m->transparent)      /* the opacity scales diffuse, not the highlights */
            k = sr_mul(k, sr_material_opacity(m));
#endif
        c = sr_rgb_scale(*pigment, sr_mul(f->diffuse, k));
    }
    if (l->shadowless)
        return c;
    if (f->phong > 0) {
        sr_real cr = sr_v3_dot(refl_d, ldir);
        if (cr > 0) {
            sr_real k = sr_mul(f->phong, sr_pow(sr_cos_for_pow(cr), f->phong_size));
            c.r = c.r + k;
            c.g = c.g + k;
            c.b = c.b + k;
        }
    }
    if (f->specular > 0) {
        sr_vec3 h = sr_v3_scale(sr_v3_sub(ldir, view_d), SR_R(0.5));
        sr_real hl = sr_v3_len(h);
        if (hl > 0) {
            sr_real cs = sr_div(sr_v3_dot(h, n), hl);
            if (cs > 0) {
                sr_real k = sr_mul(f->specular, sr_pow(sr_cos_for_pow(cs), m->specular_exp));
                c.r = c.r + k;
                c.g = c.g + k;
                c.b = c.b + k;
            }
        }
    }
    return c;
}

/* POV-Ray's fade: 2 / (1 + (d / fade_distance)^fade_power), in [0, 2].
 * Only ratios of at most 1 are formed, so nothing overflows however far the
 * point or however small the fade distance (in fixed point d / fd could be
 * 10^6, and its power far more): with x = (d/fd)^p when d <= fd, the fade
 * is 2 / (1 + x); with y = (fd/d)^p otherwise, 2y / (1 + y). */
static sr_real sr_fade(const sr_light *l, sr_real dist)
{
    sr_wide d = sr_wfrom(dist);
    if (d <= l->fade_w)
        return sr_div(SR_R(2), SR_R(1) + sr_pow(sr_wratio(d, l->fade_w), l->fade_power));
    {
        sr_real y = sr_pow(sr_wratio(l->fade_w, d), l->fade_power);
        return sr_div(y * 2, SR_R(1) + y);
    }
}

#if SR_ENABLE_AREA_LIGHTS
/* One sample of an area_illumination light, shaded as a point light. */
typedef struct sr_sample_shading {
    const sr_material *m;
    const sr_light *l;
    const sr_rgb *pigment;
    sr_vec3 p, n, view_d, refl_d;
} sr_sample_shading;

static sr_rgb sr_shade_sample(void *user, sr_vec3 s)
{
    const sr_sample_shading *ss = user;
    sr_vec3 to = sr_v3_sub(s, ss->p);
    sr_real dist = sr_v3_len(to), ndotl;
    sr_vec3 ldir;
    sr_rgb lc;
    if (!(dist > 0))
        return sr_rgb3(0, 0, 0);
    ldir = sr_v3_div(to, dist);
    ndotl = sr_v3_dot(ss->n, ldir);
    if (ndotl < SR_NDOTL_MIN)
        return sr_rgb3(0, 0, 0);
    lc = ss->l->fades ? sr_rgb_scale(ss->l->colour, sr_fade(ss->l, dist)) : ss->l->colour;
    return sr_rgb_mul(lc, sr_light_terms(ss->m, ss->pigment, ss->l, ss->n, ss->view_d, ss->refl_d, ldir, ndotl));
}
#endif

static sr_rgb sr_shade_point(const sr_context *ctx, sr_worker *w, const sr_ray *r, const sr_hit *hit,
                             sr_vec3 p, sr_vec3 n, const sr_shadow_self *self, const sr_sample_key *key)
{
    const sr_material *m = &ctx->materials[ctx->objects[hit->obj].material];
    /* the material's colour, read in place; a pattern pigment is a
     * function of the point (pattern.c), computed into pattern_colour */
    const sr_rgb *pigment = &m->pigment;
#if SR_ENABLE_PATTERNS
    sr_rgb pattern_colour;
    if (m->pattern) {
        pattern_colour = sr_pattern_at(ctx, &ctx->objects[hit->obj], m->pattern, p);
        pigment = &pattern_colour;
    }
#endif
    sr_rgb c = sr_rgb_mul(sr_rgb_mul(m->finish.ambient, *pigment), ctx->ambient_light);
#if SR_ENABLE_TRANSPARENCY
    if (m->transparent)
        c = sr_rgb_scale(c, sr_material_opacity(m));
#endif
    /* the view ray mirrored about n, for phong */
    sr_vec3 refl_d = sr_v3_madd(r->d, n, -2 * sr_v3_dot(r->d, n));
    int li;
    for (li = 0; li < ctx->nlights; li++) {
        const sr_light *l = &ctx->lights[li];
        sr_vec3 to = sr_v3_sub(l->pos, p);
        sr_real dist = sr_v3_len(to);
        sr_vec3 ldir;
        sr_real ndotl, vis;
        sr_rgb lc;
#if SR_ENABLE_AREA_LIGHTS
        if (l->area && l->area_illumination) {
            sr_sample_shading ss;
            ss.m = m;
            ss.pigment = pigment;
            ss.l = l;
            ss.p = p;
            ss.n = n;
            ss.view_d = r->d;
            ss.refl_d = refl_d;
            c = sr_rgb_add(c, sr_light_area_illuminate(ctx, w, li, p, self, key, sr_shade_sample, &ss));
            continue;
        }
#endif
        if (!(dist > 0))
            continue;
        ldir = sr_v3_div(to, dist);
        ndotl = sr_v3_dot(n, ldir);
        if (!(ndotl > 0) || ndotl < SR_NDOTL_MIN)   /* fixed point: 1e-10 rounds to 0 */
            continue;
#if SR_ENABLE_TRANSPARENCY
        if (ctx->nfilters && !l->shadowless) {
            /* coloured shadows: the light through the transparent objects */
            sr_rgb tint = sr_light_filter(ctx, w, li, p, self, key);
            if (tint.r == 0 && tint.g == 0 && tint.b == 0)
                continue;
            lc = sr_rgb_mul(l->colour, tint);
            if (l->fades)
                lc = sr_rgb_scale(lc, sr_fade(l, dist));
            c = sr_rgb_add(c, sr_rgb_mul(lc, sr_light_terms(m, pigment, l, n, r->d, refl_d, ldir, ndotl)));
            continue;
        }
#endif
        vis = l->shadowless ? SR_R(1) : sr_light_visibility(ctx, w, li, p, self, key);
        if (vis == 0)
            continue;
        lc = sr_rgb_scale(l->colour, vis);
        if (l->fades)
            lc = sr_rgb_scale(lc, sr_fade(l, dist));
        c = sr_rgb_add(c, sr_rgb_mul(lc, sr_light_terms(m, pigment, l, n, r->d, refl_d, ldir, ndotl)));
    }
    return c;
}

/* What a ray that hits nothing sees: the sky_sphere in its direction d
 * (a unit vector), else the background. */
static sr_rgb sr_miss_colour(const sr_context *ctx, sr_vec3 d)
{
#if SR_ENABLE_PATTERNS
    if (ctx->sky)
        return sr_pattern_colour(ctx->sky, d, 0);
#else
    (void)d;
#endif
    return ctx->background;
}

#if SR_ENABLE_FOG
/* POV-Ray's constant fog over a segment of length t (miss: infinitely
 * long): what it adds, *add = (1 - a) C, and what it leaves of the colour
 * behind it, *keep = a ((1 - filter) + filter C), with a = e^(-t/D) but at
 * least the fog's transmit. Fixed point: t/D is formed only up to 12 (as a
 * ratio of at most 1, times 12: no overflow however far the hit), past
 * which e^-x is below Q16.16's step. */
static void sr_fog_segment(const sr_fog *f, int miss, sr_real t, sr_rgb *add, sr_rgb *keep)
{
    sr_real a = 0;
    if (!miss) {
#if SR_FIXED
        sr_wide d = sr_wfrom(t), lim = f->distance_w * 12;
        if (d < lim)
            a = sr_pow(SR_R(2.718281828459045), -sr_mul(SR_R(12), sr_wratio(d, lim)));
#else
        sr_real x = t / f->distance_w;
        a = x < SR_R(700) ? sr_pow(SR_R(2.718281828459045), -x) : 0;
#endif
    }
    if (a < f->transmit)
        a = f->transmit;
    *add = sr_rgb_scale(f->colour, SR_R(1) - a);
    *keep = sr_rgb3(sr_mul(a, SR_R(1) - f->filter + sr_mul(f->filter, f->colour.r)),
                    sr_mul(a, SR_R(1) - f->filter + sr_mul(f->filter, f->colour.g)),
                    sr_mul(a, SR_R(1) - f->filter + sr_mul(f->filter, f->colour.b)));
}
#endif

#if SR_ENABLE_TRANSPARENCY
/* Where a ray continued through o at p (seen from outside or not) may meet
 * o again: a convex solid entered, or any other non-flat shape; never a
 * convex solid left or a flat surface (skip it). */
static int sr_transmit_skip(const sr_object *o, int obj, int outside)
{
    sr_obj_type t = sr_object_shape(o);
    if (sr_object_convex_solid(o))
        return outside ? -1 : obj;
    return (t == SR_OBJ_PLANE || t == SR_OBJ_DISC || t == SR_OBJ_TRIANGLE) ? obj : -1;
}
#endif

#if SR_ENABLE_TRANSPARENCY
#if defined(__GNUC__)
#define SR_OUT_OF_LINE __attribute__((noinline))
#else
#define SR_OUT_OF_LINE
#endif

/* The state of one ray path that a transparent surface changes */
typedef struct sr_trace_state {
    sr_ray *r;
    sr_rgb *total, *weight;
    sr_real *ray_weight;
    int *t_left, *skip, *inside;
} sr_trace_state;

static sr_rgb sr_trace_path(const sr_context *ctx, sr_worker *w, const sr_ray *start, const sr_sample_key *key,
                            int level, int t_left, sr_real path_weight, int skip, int inside, int init_inv_d);

/* The ray continued through transparent surface o at p: 1 when the path
 * goes on with st->r (a surface that only passes light), 0 when it is done
 * here (too weak to go on, or a surface that also reflects: its continued
 * ray is a branch of its own, traced and added to st->total). Out of line,
 * so an opaque scene's path keeps its small frame on the stack. */
static SR_OUT_OF_LINE int sr_pass_through(const sr_context *ctx, sr_worker *w, const sr_object *o,
                                       const sr_material *m, int obj, int outside, int far, sr_vec3 p,
                                       const sr_sample_key *k, int level, sr_trace_state *st)
{
    sr_rgb pass = sr_material_pass(m);
    sr_ray tr;
    int tskip, tinside, inside = *st->inside;
    if (!(sr_abs(sr_rgb_grey(pass)) > ctx->adc_bailout &&
          sr_mul(*st->ray_weight, sr_rgb_maxc(pass)) >= ctx->adc_bailout))
        return 0;
    tskip = sr_transmit_skip(o, obj, outside);
    /* into a convex solid, or out of one (fog: none inside) */
    tinside = !sr_object_convex_solid(o) ? inside : outside ? inside + 1 : (inside ? inside - 1 : 0);
    tr.o = p;
    tr.d = st->r->d;
    if (ctx->needs_inv_d)
        sr_ray_init(&tr, tr.o, tr.d);
    w->stats.transmitted_rays++;
    if (far) {       /* fixed point: too far to go on, what lies beyond is the sky */
        *st->total = sr_rgb_add(*st->total, sr_rgb_mul(sr_rgb_mul(*st->weight, pass), sr_miss_colour(ctx, st->r->d)));
        return 0;
    }
    if (m->reflective) {
        /* both: the continued ray is a branch of its own */
        *st->total = sr_rgb_add(*st->total, sr_rgb_mul(sr_rgb_mul(*st->weight, pass),
                                sr_trace_path(ctx, w, &tr, k, level, *st->t_left - 1,
                                              sr_mul(*st->ray_weight, sr_rgb_maxc(pass)), tskip, tinside, 0)));
        return 0;
    }
    *st->weight = sr_rgb_mul(*st->weight, pass);
    *st->ray_weight = sr_mul(*st->ray_weight, sr_rgb_maxc(pass));
    (*st->t_left)--;
    *st->r = tr;
    *st->skip = tskip;
    *st->inside = tinside;
    return 1;
}
#endif

/* One ray path: the chain of reflections (a surface's level + 1) and of
 * rays continued through transparent surfaces (the same level, t_left of
 * them left), walked as a loop. Only a surface that both reflects and
 * passes light branches: its continued ray recurses, at most t_left deep. */
static sr_rgb sr_trace_path(const sr_context *ctx, sr_worker *w, const sr_ray *start, const sr_sample_key *key,
                            int level, int t_left, sr_real path_weight, int skip, int inside, int init_inv_d)
{
    sr_rgb total = sr_rgb3(0, 0, 0);
    sr_rgb weight = sr_rgb3(SR_R(1), SR_R(1), SR_R(1));
#if SR_ENABLE_REFLECTION || SR_ENABLE_TRANSPARENCY
    sr_real ray_weight = path_weight;
#else
    (void)path_weight;
#endif
    sr_ray r = *start;
    sr_sample_key k = *key;
    /* 1/d per axis (three divisions) only where a box or the BVH reads it */
    if (init_inv_d && ctx->needs_inv_d)
        sr_ray_init(&r, r.o, r.d);
    (void)t_left;
    (void)inside;
    /* Reflection without refraction is a chain, not a tree: walk it with a
     * running weight instead of recursing. The primary ray is level 1; a
     * ray whose parent is at max_trace_level is not traced (black). */
    while (level <= ctx->max_trace_level) {
        sr_hit hit;
        sr_vec3 p, n;
        const sr_object *o;
        const sr_material *m;
        sr_shadow_self self;
        int outside;
#if SR_FIXED
        int far;
#endif
        int found = sr_scene_nearest(ctx, &r, skip, &hit);
#if SR_ENABLE_FOG
        /* fog on this segment, except inside a transparent solid (POV-Ray:
         * only "hollow" rays see fog, and objects are not hollow) */
        if (ctx->fog && !inside) {
            sr_rgb add, keep;
            sr_fog_segment(ctx->fog, !found, found ? hit.t : 0, &add, &keep);
            total = sr_rgb_add(total, sr_rgb_mul(weight, add));
            weight = sr_rgb_mul(weight, keep);
        }
#endif
        if (!found) {
            total = sr_rgb_add(total, sr_rgb_mul(weight, sr_miss_colour(ctx, r.d)));
            break;
        }
        o = &ctx->objects[hit.obj];
        m = &ctx->materials[o->material];
#if SR_FIXED
        /* A plane hit past the ray's far distance (geom.h: a plane near the
         * horizon, which float finds at 10^6, or one a grazing chain of
         * mirrors reaches after many bounces) is shaded at that distance
         * along the ray (the light there comes at the same grazing angle)
         * and, being too far to start a ray from, reflects the background.
         * Every other hit point is within SR_HIT_MAX: the chain goes on. */
        {
            sr_real far_t = sr_far_t(r.o);
            far = o->type == SR_OBJ_PLANE && hit.t > far_t;
            if (far)
                hit.t = far_t;
        }
#endif
        p = sr_v3_madd(r.o, r.d, hit.t);
        switch ((sr_obj_type)o->type) {
        case SR_OBJ_BOX: {
            /* exactly on the face: N.L then sees no rounding across it (a
             * light in the face's plane lights it in neither maths, as in
             * POV-Ray, whose doubles leave N.L below 1e-10) */
            const sr_real *face = (hit.face & 1) ? &o->g.box.hi.x : &o->g.box.lo.x;
            int axis = hit.face >> 1;
            if (axis == 0)
                p.x = face[0];
            else if (axis == 1)
                p.y = face[1];
            else
                p.z = face[2];
            break;
        }
        case SR_OBJ_SPHERE:
        case SR_OBJ_PLANE:
        case SR_OBJ_DISC:
        case SR_OBJ_CONE:
        case SR_OBJ_TRIANGLE:
        case SR_OBJ_TRANSFORMED:
            break;
        }
        n = sr_object_normal(o, &hit, p);
        outside = sr_v3_dot(n, r.d) <= 0;
        if (!outside)
            n = sr_v3_neg(n);          /* shade the side the ray sees */
        k.level = (uint32_t)level;
        /* A convex surface seen from outside cannot reflect onto itself; a
         * plane never can: the mirrored ray skips it. Shadow rays never
         * intersect the surface p lies on; shadow.c decides exactly whether
         * it blocks (a sample below the tangent plane, the inside of a
         * sphere or box), without an epsilon. */
        skip = (outside || !sr_object_convex_solid(o)) ? hit.obj : -1;
        self.obj = hit.obj;
        self.inside = !outside && sr_object_convex_solid(o);
        self.n = n;
        total = sr_rgb_add(total, sr_rgb_mul(weight, sr_shade_point(ctx, w, &r, &hit, p, n, &self, &k)));
#if SR_ENABLE_TRANSPARENCY
        /* the ray continued through the surface (POV-Ray: traced while this
         * level is below max_trace_level, taking no level itself) */
        if (m->transparent && level < ctx->max_trace_level && t_left > 0) {
            sr_trace_state st;
            st.r = &r;
            st.total = &total;
            st.weight = &weight;
            st.ray_weight = &ray_weight;
            st.t_left = &t_left;
            st.skip = &skip;
            st.inside = &inside;
#if SR_FIXED
            if (sr_pass_through(ctx, w, o, m, hit.obj, outside, far, p, &k, level, &st))
#else
            if (sr_pass_through(ctx, w, o, m, hit.obj, outside, 0, p, &k, level, &st))
#endif
                continue;
        }
#endif
#if SR_ENABLE_REFLECTION
        if (!m->reflective || level == ctx->max_trace_level)
            break;
        ray_weight = sr_mul(ray_weight, sr_rgb_maxc(m->finish.reflection));
        if (ray_weight < ctx->adc_bailout)
            break;
        weight = sr_rgb_mul(weight, m->finish.reflection);
#if SR_FIXED
        if (far) {
            total = sr_rgb_add(total, sr_rgb_mul(weight,
                               sr_miss_colour(ctx, sr_v3_norm(sr_v3_madd(r.d, n, -2 * sr_v3_dot(r.d, n))))));
            break;
        }
#endif
        {
            sr_vec3 d = sr_v3_madd(r.d, n, -2 * sr_v3_dot(r.d, n));
            r.o = p;
            r.d = sr_v3_norm(d);
            if (ctx->needs_inv_d)
                sr_ray_init(&r, r.o, r.d);
        }
        w->stats.reflection_rays++;
        level++;
#else
        (void)m;
#if SR_FIXED
        (void)far;
#endif
        break;
#endif
    }
    return total;
}

sr_rgb sr_trace(const sr_context *ctx, sr_worker *w, const sr_ray *primary, const sr_sample_key *key)
{
    return sr_trace_path(ctx, w, primary, key, 1, SR_MAX_TRANSMIT, SR_R(1), -1, 0, 1);
}
