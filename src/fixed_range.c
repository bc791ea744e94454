/* fixed_range.c - fixed point only: a proof at load that no colour
 * quantity of the render leaves Q16.16, or a refusal naming the culprit.
 *
 * Positions are handled by normalize.c and geom.h (the geometry spans
 * [8, 16) units, planes and far lights bound the scale, hit points past
 * SR_FAR_SHADE are shaded there). Colours are not scaled: a light of
 * rgb 1000 on a white finish with phong gives thousands before the output
 * clamps it, and products and sums of such values would overflow. So every
 * colour quantity shade.c and render.c form is bounded here, in 64-bit
 * integers from the scene's own values:
 *
 *   light     L = |colour| x (2 if it fades: POV-Ray's fade is at most 2)
 *   finish    T = |diffuse| |pigment| K + (|phong| + |specular|) K
 *             (K = 2 bounds (N.L)^brilliance and the highlight powers: their
 *             bases are cosines, at most 1 plus a few rounding steps)
 *   point     S = |ambient| |pigment| |ambient_light| + sum over lights L T
 *   chain     sum over levels i < max_trace_level of W^i max(S, |background|)
 *             (W: the largest reflection component; 0 levels past the first
 *             without a reflective material)
 *   transparency  a transparent material's pass colour and opacity must be
 *             at most 1 (so the light through any number of them, and each
 *             surface's share, stay within the opaque bounds); the chain then
 *             has up to SR_MAX_TRANSMIT more steps, of weight max(W, P), or
 *             W + P when a material both reflects and passes light (the two
 *             branches of each node summed; P: the largest pass component)
 *   fog       its colour, filter and transmit within 0..1: the fog then
 *             blends a colour with its own, never above the larger
 *   blur      the mean of the samples, within the largest sample (sr_acc)
 *
 * Each product's bound is rounded up by one step (sr_mul rounds to
 * nearest). Every bound must stay below SR_COLOUR_LIMIT = 16384, half of
 * Q16.16's range, which leaves room for the rounding of the area-light
 * weights. A scene past it is refused with the reason; it is never rendered
 * with a saturated sum. The bound is loose (the fade at 2, cosines at 1),
 * so only scenes with very bright lights or deep chains of reflection > 1
 * are refused: the float build renders those.
 */
#include "fixed_range.h"
#include "transparency.h"
#include "util.h"

#if SR_FIXED

typedef uint64_t sr_bound;                     /* a bound on |x|, in 2^-16 */
#define SR_BOUND_CAP ((sr_bound)1 << 40)       /* "far too big": no overflow below */
#define SR_COLOUR_LIMIT ((sr_bound)(SR_FX_INT_LIMIT / 2) << SR_FX_FRAC_BITS)   /* 16384 */

static sr_bound sr_b(sr_real x) { return x < 0 ? (sr_bound)(-(int64_t)x) : (sr_bound)x; }
static sr_bound sr_b_min(sr_bound a, sr_bound b) { return a < b ? a : b; }
static sr_bound sr_b_max(sr_bound a, sr_bound b) { return a > b ? a : b; }
static sr_bound sr_b_rgb(sr_rgb c) { return sr_b_max(sr_b(c.r), sr_b_max(sr_b(c.g), sr_b(c.b))); }
static sr_bound sr_b_add(sr_bound a, sr_bound b) { return sr_b_min(a + b, SR_BOUND_CAP); }
static sr_bound sr_b_mul(sr_bound a, sr_bound b)
{
    if (a >= ((sr_bound)1 << 31) || b >= ((sr_bound)1 << 31))
        return SR_BOUND_CAP;
    return sr_b_min(((a * b) >> SR_FX_FRAC_BITS) + 1, SR_BOUND_CAP);
}

/* the largest intermediate bound met so far, and where it came from */
typedef struct sr_worst {
    sr_bound value;
    int line, col;
    const char *what;
} sr_worst;

static sr_bound (sr_note)(sr_worst *w, sr_bound v, int line, int col, const char *what)
{
    if (v > w->value) {
        w->value = v;
        w->line = line;
        w->col = col;
        w->what = what;
    }
    return v;
}
/* the part's name is in the image only with the messages */
#define sr_note(w, v, line, col, what) (sr_note)(w, v, line, col, SR_MSG(what))

#define SR_K ((sr_bound)2 << SR_FX_FRAC_BITS)

sr_status sr_check_colour_range(const sr_context *ctx, sr_error *err)
{
    sr_worst w = { 0, 0, 0, 0 };
    sr_bound lights[SR_MAX_LIGHTS], s_max = 0, refl = 0, chain = 0, weight = (sr_bound)1 << SR_FX_FRAC_BITS;
    int i, li, level, levels = 1;
    for (li = 0; li < ctx->nlights; li++) {
        const sr_light *l = &ctx->lights[li];
        lights[li] = sr_note(&w, sr_b_mul(sr_b_rgb(l->colour), (sr_bound)(l->fades ? 2 : 1) << SR_FX_FRAC_BITS),
                             l->line, l->col, "light colour x fade");
    }
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        const sr_material *m = &ctx->materials[o->material];
        const sr_finish *f = &m->finish;
        sr_bound pig = sr_b_rgb(m->pigment), t, s;
        t = sr_note(&w, sr_b_mul(pig, sr_note(&w, sr_b_mul(sr_b(f->diffuse), SR_K), o->line, 1, "diffuse")),
                    o->line, 1, "diffuse x pigment");
        t = sr_b_add(t, sr_b_mul(sr_b(f->phong), SR_K));
        t = sr_b_add(t, sr_b_mul(sr_b(f->specular), SR_K));
        sr_note(&w, t, o->line, 1, "the finish's light terms");
        s = sr_note(&w, sr_b_mul(sr_b_rgb(f->ambient), pig), o->line, 1, "ambient x pigment");
        s = sr_b_mul(s, sr_b_rgb(ctx->ambient_light));
        for (li = 0; li < ctx->nlights; li++) {
            const sr_light *l = &ctx->lights[li];
            s = sr_b_add(s, sr_b_mul(lights[li], t));
            /* area_illumination sums a row of n2 samples, each shaded with
             * the full colour, before it takes their mean (light.c) */
            if (l->area && l->area_illumination)
                sr_note(&w, sr_b_mul(sr_b_mul(lights[li], t), (sr_bound)l->n2 << SR_FX_FRAC_BITS), l->line,
                        l->col, "area_illumination: a row of samples x finish");
        }
        sr_note(&w, s, o->line, 1, "the sum of the lights x finish on this surface");
        if (s > s_max)
            s_max = s;
        if (m->reflective) {
            refl = sr_b_max(refl, sr_b_rgb(f->reflection));
            levels = ctx->max_trace_level;
        }
#if SR_ENABLE_TRANSPARENCY
        if (m->transparent && (sr_b_rgb(sr_material_pass(m)) > ((sr_bound)1 << SR_FX_FRAC_BITS) ||
                               sr_b(sr_material_opacity(m)) > ((sr_bound)1 << SR_FX_FRAC_BITS)))
            sr_note(&w, SR_BOUND_CAP, o->line, 1,
                    "a transparent pigment whose pigment x filter + transmit or 1 - filter - transmit "
                    "is outside -1..1");
#endif
    }
#if SR_ENABLE_TRANSPARENCY
    if (ctx->transparent_materials) {
        sr_bound pass = sr_b(ctx->pass_max);
        refl = ctx->both_materials ? sr_b_add(refl, pass) : sr_b_max(refl, pass);
        levels += SR_MAX_TRANSMIT;
    }
#endif
    s_max = sr_b_max(s_max, sr_b_rgb(ctx->background));
#if SR_ENABLE_FOG
    if (ctx->fog) {
        const sr_fog *fg = ctx->fog;
        if (fg->filter < 0 || fg->filter > SR_R(1) || fg->transmit < 0 || fg->transmit > SR_R(1) ||
            fg->colour.r < 0 || fg->colour.g < 0 || fg->colour.b < 0 || sr_b_rgb(fg->colour) > ((sr_bound)1 << SR_FX_FRAC_BITS))
            sr_note(&w, SR_BOUND_CAP, fg->line, fg->col, "a fog whose colour, filter or transmit is outside 0..1");
        s_max = sr_b_max(s_max, sr_b_rgb(fg->colour));
    }
#endif
    for (level = 0; level < levels; level++) {
        chain = sr_b_add(chain, sr_b_mul(weight, s_max));
        if (level + 1 < levels)
            weight = sr_b_mul(weight, refl);
        chain = sr_b_max(chain, weight);       /* the weight itself must fit too */
        if (weight == 0)
            break;
    }
    if (w.value < SR_COLOUR_LIMIT && chain > w.value) {
        /* blame the first mirror (or keep the brightest surface) */
        for (i = 0; i < ctx->nobjects; i++)
            if (ctx->materials[ctx->objects[i].material].reflective) {
                w.line = ctx->objects[i].line;
                w.col = 1;
                break;
            }
        w.value = chain;
        w.what = SR_MSG("the reflection chain (reflection x max_trace_level)");
    }
    if (w.value < SR_COLOUR_LIMIT)
        return SR_OK;
    if (err) {
        sr_strbuf sb;
        err->status = SR_ERR_RANGE;
        err->line = w.line;
        err->col = w.col;
        sr_sb_init(&sb, err->msg, sizeof err->msg);
#if SR_ENABLE_MESSAGES
        sr_sb_puts(&sb, "colours too bright for fixed point: ");
        sr_sb_puts(&sb, w.what);
        sr_sb_puts(&sb, " can reach ");
        sr_sb_putint(&sb, w.value >= SR_BOUND_CAP ? 16777216L : (long)(w.value >> SR_FX_FRAC_BITS));
        sr_sb_puts(&sb, w.value >= SR_BOUND_CAP ? "+" : "");
        sr_sb_puts(&sb, " (fixed point holds < 16384; the float build renders it)");
#else
        sr_sb_message(&sb, SR_ERR_RANGE, 0);
#endif
    }
    return SR_ERR_RANGE;
}

static int64_t sr_abs64(int64_t x) { return x < 0 ? -x : x; }
#define SR_FOCUS_LIMIT ((int64_t)(SR_FX_INT_LIMIT / 2) << SR_FX_FRAC_BITS)   /* 16384 */

sr_status sr_check_camera_range(const sr_context *ctx, sr_error *err)
{
    const sr_camera *c = &ctx->cam;
    int64_t m = 0, along, bound, a;
    if (!(c->aperture > 0 && c->blur_samples > 1))
        return SR_OK;
    /* |d| per axis for d = direction + x right + y up, |x|, |y| <= 1/2 */
    a = sr_abs64(c->direction.x) + sr_abs64(c->right.x) / 2 + sr_abs64(c->up.x) / 2;
    m = a > m ? a : m;
    a = sr_abs64(c->direction.y) + sr_abs64(c->right.y) / 2 + sr_abs64(c->up.y) / 2;
    m = a > m ? a : m;
    a = sr_abs64(c->direction.z) + sr_abs64(c->right.z) / 2 + sr_abs64(c->up.z) / 2;
    m = a > m ? a : m;
    /* the smallest d . axis over the image (Q16.16, from Q32.32 dots) */
    along = (int64_t)(sr_v3_dotw(c->direction, c->dir_unit) >> SR_FX_FRAC_BITS) -
            sr_abs64((int64_t)(sr_v3_dotw(c->right, c->dir_unit) >> SR_FX_FRAC_BITS)) / 2 -
            sr_abs64((int64_t)(sr_v3_dotw(c->up, c->dir_unit) >> SR_FX_FRAC_BITS)) / 2;
    /* |focus - location| <= m focal / along, in scene units after the scale */
    bound = along > SR_R(1.0 / 1024) ? m * (int64_t)c->focal_distance / along : (int64_t)1 << 40;
    if (bound + sr_abs64(c->location.x) + sr_abs64(c->location.y) + sr_abs64(c->location.z) + c->aperture <=
        SR_FOCUS_LIMIT)
        return SR_OK;
    if (err) {
        sr_strbuf sb;
        err->status = SR_ERR_RANGE;
        err->line = c->line;
        err->col = c->col;
        sr_sb_init(&sb, err->msg, sizeof err->msg);
        sr_sb_message(&sb, SR_ERR_RANGE, SR_MSG("focal blur with this camera leaves fixed point's range (right "
                                                "or up too wide for direction and the focal distance): "
                                                "narrow them or use float"));
    }
    return SR_ERR_RANGE;
}

#else

sr_status sr_check_camera_range(const sr_context *ctx, sr_error *err)
{
    (void)ctx;
    (void)err;
    return SR_OK;
}

sr_status sr_check_colour_range(const sr_context *ctx, sr_error *err)
{
    (void)ctx;
    (void)err;
    return SR_OK;
}

#endif
