/* plan.c - the frame's work known at load: its worst case, the cap on it,
 * and the budgets that reduce the knobs until it fits.
 *
 * Worst case. A pixel takes P primary rays (blur_samples with focal blur,
 * else 1). Each follows a reflection chain of at most D segments: 1 without
 * reflective materials, else 1 + the reflections before max_trace_level or
 * the adc_bailout stops it, counted with the largest reflection of any
 * material (sr_mul is monotonic in both maths, so the real chain's weight is
 * never above this one's). Each segment's shading point casts at most S
 * shadow rays: 1 per shadowed point light, n1 x n2 per shadowed area light
 * (an adaptive one traces each grid point at most once). So a pixel takes
 * at most P primary, P (D - 1) reflection and P D S shadow rays. With
 * transparent materials a path also continues through up to T surfaces (T:
 * SR_MAX_TRANSMIT, or fewer before the largest pass colour's weight falls
 * below adc_bailout), which take no level: a chain of D - 1 reflections and T
 * transmissions, or -- when a material both reflects and passes light, and
 * the path branches -- a tree whose node (i reflections, j transmissions) is
 * reached C(i + j, i) ways; every node is one more shading point. Every
 * product saturates at UINT64_MAX: 64-bit multiplies by 32-bit factors,
 * no 64-bit division (Cortex-M0 has none).
 *
 * Budget. While the worst case is over the budget, the plan takes the one
 * step, among every knob that can still go down, that loses the fewest dB
 * per halving of the frame's cost:
 *   - an area light's grid: the larger axis (n1 on a tie) to the next
 *     smaller 2^k + 1 (16 -> 9 -> 5 -> 3 -> 2 -> 1, 257 -> 129 -> 65 ...),
 *     both axes of a circular light; 3.5 dB per axis (tests/bench:
 *     soft_16x16 gains about 7 dB per doubling of n, 43.6 -> 51.3 -> 58.8
 *     -> 66.0 dB from n = 4 to 32; its budget section measured 2^k + 1
 *     grids well above their neighbours: 9x9 59.7 dB, 8x8 51.3, 12x12 55.3,
 *     as POV-Ray's quadrant weights are uniform only there);
 *   - blur_samples to half: 3.6 dB (dof_near with variance 0: 37.3 ->
 *     46.3 -> 54.4 -> 60.7 dB from 4 to 256 samples, 7.2 dB per 4x);
 *   - max_trace_level one down: the dropped reflection's weight w on an
 *     8-bit scale, 48.1 - 20 log10(1/w) dB (a level at the bailout, w =
 *     1/255, costs nothing; a mirror's second level costs the most).
 * "dB per halving" is the step's dB over log2(cost before / cost after),
 * compared by cross-multiplication; ties go to the earlier knob (lights in
 * file order, then blur, then depth). Nothing goes below 1 (a 1 x 1 grid is
 * a point light at the centre; 1 blur sample is the pinhole camera).
 * Everything is integer arithmetic on integers the parser read (the
 * reflection weight is quantised to 2^-16 first), so a budget gives the
 * same settings, hence the same bytes, on every architecture and thread
 * count. */
#include "plan.h"
#include "util.h"

#define SR_U64_MAX (~(uint64_t)0)

/* Centi-dB per step (see the top). */
#define SR_PLAN_GRID_AXIS_CDB 350u
#define SR_PLAN_BLUR_CDB 360u
#define SR_PLAN_8BIT_CDB 4813u       /* 20 log10(255) */
#define SR_PLAN_MIN_CDB 10u          /* no step is free */
/* Every step lowers a knob: bounded by their sum (9 halvings of an axis of
 * up to 1025, 14 of 16383 blur samples, 256 levels). */
#define SR_PLAN_MAX_STEPS (SR_MAX_LIGHTS * 2 * 11 + 16 + SR_MAX_TRACE_LEVEL)

static uint64_t sr_sat_mul(uint64_t a, uint32_t b)
{
    uint64_t hi = (a >> 32) * (uint64_t)b, lo = (a & 0xffffffffu) * (uint64_t)b, r;
    if (hi >> 32)
        return SR_U64_MAX;
    r = (hi << 32) + lo;
    return r < lo ? SR_U64_MAX : r;
}

static uint64_t sr_sat_mul64(uint64_t a, uint64_t b)
{
    if (b >> 32)
        return (a >> 32) ? SR_U64_MAX : sr_sat_mul(b, (uint32_t)a);
    return sr_sat_mul(a, (uint32_t)b);
}

static uint64_t sr_sat_add(uint64_t a, uint64_t b)
{
    return a + b < a ? SR_U64_MAX : a + b;
}

/* log2(v) in 2^-16 units for v >= 1 (0 for 0): the integer part from the
 * top bit, the fraction by repeated squaring of the mantissa. */
static uint32_t sr_log2_q16(uint64_t v)
{
    uint32_t b = 0, m, frac = 0;
    int i;
    if (!v)
        return 0;
    while (b < 63 && (v >> (b + 1)))
        b++;
    m = b >= 31 ? (uint32_t)(v >> (b - 31)) : (uint32_t)(v << (31 - b));
    for (i = 15; i >= 0; i--) {
        uint64_t x = ((uint64_t)m * m) >> 31;    /* in [2^31, 2^33) */
        if (x >> 32) {
            frac |= 1u << i;
            x >>= 1;
        }
        m = (uint32_t)x;
    }
    return (b << 16) | frac;
}

/* ---- the worst case at the current settings --------------------------- */

typedef struct sr_work {
    uint64_t primary, shadow, reflection;   /* per pixel */
    uint64_t transmitted;
} sr_work;

/* An area light as sr_prepare_lights will keep it (1x1 or zero-size: a
 * point light). */
static int sr_plan_is_area(const sr_light *l)
{
    return l->area && l->n1 * l->n2 > 1 && !(sr_v3_len(l->axis1) == 0 && sr_v3_len(l->axis2) == 0);
}

static uint32_t sr_plan_light_rays(const sr_light *l)
{
    if (l->shadowless)
        return 0;
    return sr_plan_is_area(l) ? (uint32_t)l->n1 * (uint32_t)l->n2 : 1u;
}

static int sr_plan_blur(const sr_context *ctx)
{
    return (ctx->cam.aperture > 0 && ctx->cam.blur_samples > 1) ? ctx->cam.blur_samples : 1;
}

#if SR_ENABLE_REFLECTION
/* The largest reflection of any material (0: none reflects). */
static sr_real sr_plan_rmax(const sr_context *ctx)
{
    sr_real r = 0;
    int i;
    for (i = 0; i < ctx->nmaterials; i++) {
        sr_real c = sr_rgb_maxc(ctx->materials[i].finish.reflection);
        if (c > r)
            r = c;
    }
    return r;
}
#endif

/* Segments of the longest reflection chain within `levels`; *last gets the
 * weight of its last reflected ray (1 if none). */
static int sr_plan_segments(const sr_context *ctx, int levels, sr_real *last)
{
    int d = 1;
    sr_real w = SR_R(1);
#if SR_ENABLE_REFLECTION
    sr_real rmax = ctx->reflect_max;
    if (rmax > 0) {
        while (d < levels) {       /* as sr_trace: reflect while w >= adc_bailout */
            sr_real next = sr_mul(w, rmax);
            if (next < ctx->adc_bailout)
                break;
            w = next;
            d++;
        }
    }
#else
    (void)ctx;
    (void)levels;
#endif
    if (last)
        *last = w;
    return d;
}

#if SR_ENABLE_TRANSPARENCY
/* Transmissions before the largest pass colour's weight falls below
 * adc_bailout (as sr_trace_path tests it), at most SR_MAX_TRANSMIT. */
static int sr_plan_transmissions(const sr_context *ctx)
{
    int t = 0;
    sr_real w = SR_R(1);
    while (t < SR_MAX_TRANSMIT) {
        sr_real next = sr_mul(w, ctx->pass_max);
        if (next < ctx->adc_bailout)
            break;
        w = next;
        t++;
    }
    return t;
}

/* Secondary rays of one primary ray's path with up to d - 1 reflections and
 * t transmissions (see the top): a chain, or the tree's node counts summed
 * by Pascal's rule, row by row (at most 256 x 65 saturating adds). A node
 * whose weight (the largest reflection to the i, the largest pass colour to
 * the j) is below half the adc_bailout is not traced: half, so that the
 * rounding of the trace's own products, taken in another order, never
 * reaches a node left out here. */
static void sr_plan_path(const sr_context *ctx, int d, int t, uint64_t *refl, uint64_t *trans)
{
    uint64_t row[SR_MAX_TRANSMIT + 1], r = 0, tr = 0;
    sr_real wrow[SR_MAX_TRANSMIT + 1], floor = ctx->adc_bailout / 2;
    int i, j;
    if (!ctx->both_materials) {
        *refl = (uint64_t)(d - 1);
        *trans = (uint64_t)t;
        return;
    }
    for (i = 0; i < d; i++)
        for (j = 0; j <= t; j++) {
            /* before the update, row[j] is the count at (i - 1, j); row[j - 1]
             * is already the count at (i, j - 1) */
            uint64_t above = i ? row[j] : 0, left = j ? row[j - 1] : 0;
            sr_real wt = i == 0 ? (j == 0 ? SR_R(1) : sr_mul(wrow[j - 1], ctx->pass_max))
                                : sr_mul(wrow[j], ctx->reflect_max);
            wrow[j] = wt;
            if (i + j > 0 && wt < floor) {
                row[j] = 0;                 /* not traced, nor anything below it */
                continue;
            }
            row[j] = (i == 0 && j == 0) ? 1u : sr_sat_add(above, left);
            r = sr_sat_add(r, above);       /* reached by a reflection */
            tr = sr_sat_add(tr, left);      /* reached by a transmission */
        }
    *refl = r;
    *trans = tr;
}
#endif

static sr_work sr_plan_work(const sr_context *ctx)
{
    sr_work k;
    uint32_t s = 0;
    uint64_t p = (uint64_t)sr_plan_blur(ctx), refl, tr = 0, segments;
    int i, d = sr_plan_segments(ctx, ctx->max_trace_level, 0);
    for (i = 0; i < ctx->nlights; i++)
        s += sr_plan_light_rays(&ctx->lights[i]);   /* <= 255 x 1025^2 < 2^32 */
    refl = (uint64_t)(d - 1);
    k.transmitted = 0;
#if SR_ENABLE_TRANSPARENCY
    /* a surface at max_trace_level passes no ray on: with 1 level, none */
    if (ctx->transparent_materials && ctx->max_trace_level > 1) {
        sr_plan_path(ctx, d, sr_plan_transmissions(ctx), &refl, &tr);
        k.transmitted = sr_sat_mul64(p, tr);
    }
#endif
    segments = sr_sat_add(sr_sat_add(1u, refl), tr);
    k.primary = p;
    k.reflection = sr_sat_mul64(p, refl);
    k.shadow = sr_sat_mul(sr_sat_mul64(p, segments), s);
    return k;
}

static uint64_t sr_plan_pixels(const sr_context *ctx)
{
    return (uint64_t)ctx->cfg.width * (uint64_t)ctx->cfg.height;
}

static uint64_t sr_work_rays(const sr_work *k)
{
    return sr_sat_add(sr_sat_add(sr_sat_add(k->primary, k->shadow), k->reflection), k->transmitted);
}

static uint32_t sr_kind_cycles(const sr_context *ctx, int kind)
{
    uint32_t c = ctx->cfg.cycles_per_ray[kind];
    return c ? c : 1u;
}

static uint64_t sr_work_cycles(const sr_context *ctx, const sr_work *k)
{
    uint64_t c = sr_sat_mul(k->primary, sr_kind_cycles(ctx, SR_RAY_PRIMARY));
    c = sr_sat_add(c, sr_sat_mul(k->shadow, sr_kind_cycles(ctx, SR_RAY_SHADOW)));
    c = sr_sat_add(c, sr_sat_mul(k->transmitted, sr_kind_cycles(ctx, SR_RAY_REFLECTION)));
    return sr_sat_add(c, sr_sat_mul(k->reflection, sr_kind_cycles(ctx, SR_RAY_REFLECTION)));
}

/* The frame's rays and cycles at the current settings. */
static void sr_plan_frame(const sr_context *ctx, uint64_t *rays, uint64_t *cycles)
{
    sr_work k = sr_plan_work(ctx);
    uint64_t px = sr_plan_pixels(ctx);
    *rays = sr_sat_mul64(sr_work_rays(&k), px);
    *cycles = sr_sat_mul64(sr_work_cycles(ctx, &k), px);
}

/* ---- messages ---------------------------------------------------------- */

/* The light with the largest grid, or NULL: where a refusal points. */
static const sr_light *sr_plan_biggest(const sr_context *ctx)
{
    const sr_light *big = 0;
    int i;
    for (i = 0; i < ctx->nlights; i++) {
        const sr_light *l = &ctx->lights[i];
        if (!l->shadowless && sr_plan_is_area(l) && (!big || l->n1 * l->n2 > big->n1 * big->n2))
            big = l;
    }
    return big;
}

#if SR_ENABLE_MESSAGES

/* v as "2.9e12" (integers below 10^5 in full): two significant digits,
 * rounded half up, by subtraction (no 64-bit division). */
static void sr_sb_put_sci(sr_strbuf *sb, uint64_t v)
{
    uint64_t p = 1, d1, d2, rest;
    int e = 0;
    if (v < 100000u) {
        sr_sb_putint(sb, (long)v);
        return;
    }
    while (e < 18 && p * 10u <= v) {  /* p <= 10^18: p * 10 fits */
        p *= 10u;
        e++;
    }
    /* p = 10^e <= v < 10^(e+1) */
    d1 = 0;
    rest = v;
    while (rest >= p && d1 < 9) {
        rest -= p;
        d1++;
    }
    {
        uint64_t q = 1;
        int i;
        for (i = 1; i < e; i++)
            q *= 10u;             /* q = 10^(e-1) */
        d2 = 0;
        while (rest >= q && d2 < 9) {
            rest -= q;
            d2++;
        }
        if (e >= 2 && rest >= (q >> 1)) {   /* 10^(e-1) is even for e >= 2 */
            if (++d2 == 10) {
                d2 = 0;
                if (++d1 == 10) {
                    d1 = 1;
                    e++;
                }
            }
        }
    }
    sr_sb_putint(sb, (long)d1);
    if (d2) {
        sr_sb_puts(sb, ".");
        sr_sb_putint(sb, (long)d2);
    }
    sr_sb_puts(sb, "e");
    sr_sb_putint(sb, (long)e);
}

static void sr_sb_put_grid(sr_strbuf *sb, const sr_light *l)
{
    sr_sb_putint(sb, l->n1);
    sr_sb_puts(sb, "x");
    sr_sb_putint(sb, l->n2);
}

/* The knobs behind the worst case, e.g. "320x240 pixels, 16 area lights of
 * 257x257, blur_samples 16383". */
static void sr_sb_put_knobs(sr_strbuf *sb, const sr_context *ctx)
{
    const sr_light *big = sr_plan_biggest(ctx);
    int i, areas = 0, points = 0, same = 1, d = sr_plan_segments(ctx, ctx->max_trace_level, 0);
    for (i = 0; i < ctx->nlights; i++) {
        const sr_light *l = &ctx->lights[i];
        if (l->shadowless)
            continue;
        if (!sr_plan_is_area(l)) {
            points++;
            continue;
        }
        if (l->n1 != big->n1 || l->n2 != big->n2)
            same = 0;
        areas++;
    }
    sr_sb_putint(sb, ctx->cfg.width);
    sr_sb_puts(sb, "x");
    sr_sb_putint(sb, ctx->cfg.height);
    sr_sb_puts(sb, " pixels");
    if (areas) {
        sr_sb_puts(sb, ", ");
        sr_sb_putint(sb, areas);
        sr_sb_puts(sb, areas > 1 ? " area lights " : " area light ");
        sr_sb_puts(sb, same ? "of " : "up to ");
        sr_sb_put_grid(sb, big);
    }
    if (points) {
        sr_sb_puts(sb, ", ");
        sr_sb_putint(sb, points);
        sr_sb_puts(sb, points > 1 ? " point lights" : " point light");
    }
    if (sr_plan_blur(ctx) > 1) {
        sr_sb_puts(sb, ", blur_samples ");
        sr_sb_putint(sb, sr_plan_blur(ctx));
    }
    if (d > 1) {
        sr_sb_puts(sb, ", ");
        sr_sb_putint(sb, d - 1);
        sr_sb_puts(sb, " reflections (max_trace_level ");
        sr_sb_putint(sb, ctx->max_trace_level);
        sr_sb_puts(sb, ")");
    }
}
#endif

/* SR_ERR_LIMIT at the largest area light, else at the camera; with
 * SR_ENABLE_MESSAGES=0 the status's text only (sr_sb_message). */
static sr_status (sr_plan_refuse)(const sr_context *ctx, sr_error *err, const char *head, uint64_t need,
                                  const char *mid, uint64_t limit, const char *tail)
{
    sr_strbuf sb;
    const sr_light *where = sr_plan_biggest(ctx);
    if (!err)
        return SR_ERR_LIMIT;
    err->status = SR_ERR_LIMIT;
    sr_sb_init(&sb, err->msg, sizeof err->msg);
#if SR_ENABLE_MESSAGES
    sr_sb_puts(&sb, head);
    sr_sb_put_sci(&sb, need);
    sr_sb_puts(&sb, " rays (");
    sr_sb_put_knobs(&sb, ctx);
    sr_sb_puts(&sb, mid);
    sr_sb_put_sci(&sb, limit);
    sr_sb_puts(&sb, tail);
#else
    (void)head, (void)need, (void)mid, (void)limit, (void)tail;
    sr_sb_message(&sb, SR_ERR_LIMIT, 0);
#endif
    err->line = where ? where->line : ctx->cam.line;
    err->col = where ? where->col : ctx->cam.col;
    return SR_ERR_LIMIT;
}

#define sr_plan_refuse(ctx, err, head, need, mid, limit, tail) \
    (sr_plan_refuse)(ctx, err, SR_MSG(head), need, SR_MSG(mid), limit, SR_MSG(tail))

/* ---- the budget -------------------------------------------------------- */

enum { SR_KNOB_GRID, SR_KNOB_BLUR, SR_KNOB_DEPTH };

typedef struct sr_knob_state {
    int n1, n2, circular;    /* the light's */
    int blur, depth;
} sr_knob_state;

/* The next grid size down: the largest 2^k + 1 below n (2 -> 1). */
static int sr_grid_step(int n)
{
    int m = 2;
    if (n <= 2)
        return 1;
    while ((m - 1) * 2 + 1 < n)   /* bounded: m <= n <= SR_MAX_AREA_SIZE */
        m = (m - 1) * 2 + 1;
    return m;
}

/* One step down of knob (kind, i): its cost in centi-dB, or 0 if the knob
 * is at its least. Changes ctx; sr_knob_restore undoes it. */
static uint32_t sr_knob_step(sr_context *ctx, int kind, int i, sr_knob_state *saved)
{
    saved->blur = ctx->cam.blur_samples;
    saved->depth = ctx->max_trace_level;
    switch (kind) {
    case SR_KNOB_GRID: {
        sr_light *l = &ctx->lights[i];
        saved->n1 = l->n1;
        saved->n2 = l->n2;
        saved->circular = l->circular;
        if (l->shadowless || !sr_plan_is_area(l))
            return 0;
        if (l->circular) {
            l->n1 = sr_grid_step(l->n1);
            l->n2 = sr_grid_step(l->n2);
            if (l->n1 < 2 || l->n2 < 2)
                l->n1 = l->n2 = 1;       /* a circle needs 2x2: a point light */
            return 2u * SR_PLAN_GRID_AXIS_CDB;
        }
        if (l->n1 >= l->n2)
            l->n1 = sr_grid_step(l->n1);
        else
            l->n2 = sr_grid_step(l->n2);
        return SR_PLAN_GRID_AXIS_CDB;
    }
    case SR_KNOB_BLUR:
        if (sr_plan_blur(ctx) <= 1)
            return 0;
        ctx->cam.blur_samples /= 2;
        return SR_PLAN_BLUR_CDB;
    case SR_KNOB_DEPTH: {
        sr_real w;
        int d = sr_plan_segments(ctx, ctx->max_trace_level, &w);
        uint32_t wq, q;
        if (d <= 1)
            return 0;
        /* the chain's last reflection goes: w in 2^-16, its dB below full
         * scale 20 log10(1/w) = 6.0206 log2(1/w) */
#if SR_FIXED
        wq = (uint32_t)(w > 0 ? w : 0);
#else
        wq = w >= SR_R(65536) ? 0xffffffffu : (uint32_t)(w * SR_R(65536));
#endif
        if (wq >= 65536u)
            q = 0;
        else if (wq == 0)
            q = SR_PLAN_8BIT_CDB;
        else
            q = (uint32_t)(((uint64_t)602u * (((uint32_t)16 << 16) - sr_log2_q16(wq))) >> 16);
        ctx->max_trace_level = d - 1;   /* levels past the chain's end trace nothing */
        return q + SR_PLAN_MIN_CDB < SR_PLAN_8BIT_CDB ? SR_PLAN_8BIT_CDB - q : SR_PLAN_MIN_CDB;
    }
    default:
        return 0;
    }
}

static void sr_knob_restore(sr_context *ctx, int kind, int i, const sr_knob_state *saved)
{
    ctx->cam.blur_samples = saved->blur;
    ctx->max_trace_level = saved->depth;
    if (kind == SR_KNOB_GRID) {
        ctx->lights[i].n1 = saved->n1;
        ctx->lights[i].n2 = saved->n2;
        ctx->lights[i].circular = saved->circular;
    }
}

/* The measure the budget is spent in: cycles when a cycle budget is given. */
static uint64_t sr_plan_measure(const sr_context *ctx)
{
    uint64_t rays, cycles;
    sr_plan_frame(ctx, &rays, &cycles);
    return ctx->cfg.budget_cycles ? cycles : rays;
}

static int sr_plan_fits(const sr_context *ctx)
{
    uint64_t rays, cycles;
    sr_plan_frame(ctx, &rays, &cycles);
    return (!ctx->cfg.budget_rays || rays <= ctx->cfg.budget_rays) &&
           (!ctx->cfg.budget_cycles || cycles <= ctx->cfg.budget_cycles);
}

/* The cheapest step in dB per halving of the measure: 1 and its knob in
 * *kind, *index, or 0 if every knob is at its least. */
static int sr_plan_best_step(sr_context *ctx, int *kind, int *index)
{
    uint32_t before = sr_log2_q16(sr_plan_measure(ctx)), best_cost = 0, best_gain = 0;
    int k, i, found = 0;
    for (k = SR_KNOB_GRID; k <= SR_KNOB_DEPTH; k++) {
        int n = k == SR_KNOB_GRID ? ctx->nlights : 1;
        for (i = 0; i < n; i++) {
            sr_knob_state saved;
            uint32_t cost = sr_knob_step(ctx, k, i, &saved), after, gain;
            after = sr_log2_q16(sr_plan_measure(ctx));
            sr_knob_restore(ctx, k, i, &saved);
            if (!cost || after >= before)
                continue;
            gain = before - after;
            /* cost / gain < best_cost / best_gain */
            if (!found || (uint64_t)cost * best_gain < (uint64_t)best_cost * gain) {
                found = 1;
                best_cost = cost;
                best_gain = gain;
                *kind = k;
                *index = i;
            }
        }
    }
    return found;
}

sr_status sr_plan_budget(sr_context *ctx, sr_error *err)
{
    int n1[SR_MAX_LIGHTS], n2[SR_MAX_LIGHTS];
    int step, i, blur0 = sr_plan_blur(ctx), depth0 = ctx->max_trace_level;
    if (!ctx->cfg.budget_rays && !ctx->cfg.budget_cycles)
        return SR_OK;
#if SR_ENABLE_REFLECTION
    ctx->reflect_max = sr_plan_rmax(ctx);   /* once: the steps below measure often */
#endif
    for (i = 0; i < ctx->nlights; i++) {
        n1[i] = ctx->lights[i].n1;
        n2[i] = ctx->lights[i].n2;
    }
    for (step = 0; step < SR_PLAN_MAX_STEPS && !sr_plan_fits(ctx); step++) {
        sr_knob_state saved;
        int kind = 0, index = 0;
        if (!sr_plan_best_step(ctx, &kind, &index))
            break;
        sr_knob_step(ctx, kind, index, &saved);
    }
    if (!sr_plan_fits(ctx)) {
        uint64_t rays, cycles;
        sr_plan_frame(ctx, &rays, &cycles);
        if (ctx->cfg.budget_rays && rays > ctx->cfg.budget_rays)
            return sr_plan_refuse(ctx, err, "the frame needs at least ", rays,
                                  ") at its least settings; the budget is ", ctx->cfg.budget_rays,
                                  " rays (--budget-rays)");
        return sr_plan_refuse(ctx, err, "the frame needs at least ", cycles,
                              " cycles) at its least settings; the cycle budget is ", ctx->cfg.budget_cycles,
                              " (budget_cycles)");
    }
    for (i = 0; i < ctx->nlights; i++)
        if (ctx->lights[i].n1 != n1[i] || ctx->lights[i].n2 != n2[i])
            ctx->plan.budget_lights_reduced++;
    ctx->plan.budget_reduced = ctx->plan.budget_lights_reduced > 0 || sr_plan_blur(ctx) != blur0 ||
                               ctx->max_trace_level != depth0;
    if (ctx->cam.blur_min > ctx->cam.blur_samples)
        ctx->cam.blur_min = ctx->cam.blur_samples;
    return SR_OK;
}

/* ---- the worst case and the cap --------------------------------------- */

sr_status sr_plan_worst_case(sr_context *ctx, sr_error *err)
{
    sr_plan *pl = &ctx->plan;
    sr_work k;
    uint64_t px = sr_plan_pixels(ctx), limit = ctx->cfg.max_rays ? ctx->cfg.max_rays : SR_DEFAULT_MAX_RAYS;
    int i, np = 0;
    uint64_t least;
#if SR_ENABLE_REFLECTION
    ctx->reflect_max = sr_plan_rmax(ctx);
#endif
    k = sr_plan_work(ctx);
    pl->worst_primary_per_pixel = k.primary;
    pl->worst_shadow_per_pixel = k.shadow;
    pl->worst_reflection_per_pixel = k.reflection;
    pl->worst_transmitted_per_pixel = k.transmitted;
    pl->worst_rays_per_pixel = sr_work_rays(&k);
    pl->worst_rays = sr_sat_mul64(pl->worst_rays_per_pixel, px);
    pl->worst_cycles = sr_sat_mul64(sr_work_cycles(ctx, &k), px);
    for (i = 0; i < ctx->nlights; i++) {
        const sr_light *l = &ctx->lights[i];
        if (!l->shadowless)
            np++;
        if (sr_plan_is_area(l) && (!pl->budget_grid_n1 ||
                                   l->n1 * l->n2 > pl->budget_grid_n1 * pl->budget_grid_n2)) {
            pl->budget_grid_n1 = l->n1;
            pl->budget_grid_n2 = l->n2;
        }
    }
    least = sr_sat_mul64(1u + (uint64_t)np, px);   /* 1 sample, 1 level, point lights */
#if SR_ENABLE_TRANSPARENCY
    if (ctx->transparent_materials) {
        /* transmissions are no knob: at the least settings (the depth knob
         * lowers max_trace_level only while a reflection chain is left) a
         * path still passes the transparent surfaces its level allows */
        int m = ctx->max_trace_level, d;
        uint64_t r0, tr = 0;
        while ((d = sr_plan_segments(ctx, m, 0)) > 1)
            m = d - 1;
        if (m > 1)
            sr_plan_path(ctx, 1, sr_plan_transmissions(ctx), &r0, &tr);
        least = sr_sat_mul64(sr_sat_mul64(1u + (uint64_t)np, sr_sat_add(1u, tr)), px);
    }
#endif
    pl->least_rays = least < pl->worst_rays ? least : pl->worst_rays;
    pl->budget_blur = sr_plan_blur(ctx);
    pl->budget_depth = ctx->max_trace_level;
    if (pl->worst_rays > limit)
        return sr_plan_refuse(ctx, err, "the frame needs up to ", pl->worst_rays, "); the limit is ", limit,
                              " (--max-rays)");
    return SR_OK;
}
