/* context.c - sr_create: the memory block, the parse, the precomputation
 * and the effect plan. Nothing is allocated after it returns. */
#include "blur.h"
#include "bvh.h"
#include "scene_features.h"
#include "fixed_range.h"
#include "light.h"
#include "transparency.h"
#include "normalize.h"
#include "parse.h"
#include "scene_blob.h"
#include "shape.h"
#include "plan.h"
#include "util.h"
#if SR_ENABLE_PATTERNS
#include "pattern.h"
#endif

static sr_status (sr_set_error)(sr_error *err, sr_status st, const char *file, const char *a, const char *b)
{
    if (err) {
        sr_strbuf sb;
        err->status = st;
        err->file = file;
        err->line = err->col = 0;
        sr_sb_init(&sb, err->msg, sizeof err->msg);
        sr_sb_message(&sb, st, a);
        if (b)
            sr_sb_puts(&sb, b);
    }
    return st;
}
#define sr_set_error(err, st, file, a, b) (sr_set_error)(err, st, file, SR_MSG(a), SR_MSG(b))

static sr_status (sr_light_error)(sr_error *err, sr_status st, const char *file, const sr_light *l,
                                const char *msg)
{
    (sr_set_error)(err, st, file, msg, 0);
    if (err) {
        err->line = l->line;
        err->col = l->col;
    }
    return st;
}
#define sr_light_error(err, st, file, l, msg) (sr_light_error)(err, st, file, l, SR_MSG(msg))

static sr_status sr_prepare_lights(sr_context *ctx, sr_error *err, const char *file)
{
    int i;
    for (i = 0; i < ctx->nlights; i++) {
        sr_light *l = &ctx->lights[i];
        /* wide: three components of up to 16383 would overflow Q16.16 */
        sr_wide csum = sr_wfrom(l->colour.r) + sr_wfrom(l->colour.g) + sr_wfrom(l->colour.b);
        if (l->area && (l->n1 * l->n2 <= 1 ||
                        (sr_v3_len(l->axis1) == 0 && sr_v3_len(l->axis2) == 0)))
            l->area = 0;        /* 1x1 or zero-size: exactly a point light */
        if (l->area && l->adaptive >= 0 &&
            (l->n1 > SR_MAX_ADAPTIVE_SIZE || l->n2 > SR_MAX_ADAPTIVE_SIZE))
            return sr_light_error(err, SR_ERR_LIMIT, file, l,
                                  "adaptive area_light larger than SR_MAX_ADAPTIVE_SIZE (sr_config.h)");
#if SR_ENABLE_AREA_LIGHTS
        if (l->area && sr_light_prepare(ctx, l) < 0)
            return SR_ERR_NOMEM;
#endif
        if (l->area && l->adaptive >= 0) {
            size_t memo = ((size_t)l->n1 * (size_t)l->n2 + 7u) / 8u;
            if (memo > ctx->memo_bytes)
                ctx->memo_bytes = memo;
        }
        l->colour_decides = csum > sr_wfrom(SR_R(0.1)) || csum < sr_wfrom(SR_R(-0.1));
        l->fades = l->fade_distance > 0 && l->fade_power > 0;
        if (l->area)
            ctx->plan.area_lights++;
        if (!l->shadowless)
            ctx->plan.shadow_lights++;
    }
    ctx->plan.lights = ctx->nlights;
    return SR_OK;
}

static sr_status sr_prepare_objects(sr_context *ctx, sr_error *err)
{
    int i, np = 0, nb = 0;
    for (i = 0; i < ctx->nobjects; i++) {
        sr_object *o = &ctx->objects[i];
        int bad = 0;
        sr_object *g = sr_is_transformed(o) ? &o->g.xf->base : o;   /* the shape */
        switch ((sr_obj_type)g->type) {
        case SR_OBJ_SPHERE:
            g->g.sphere.inv_radius = sr_div(SR_R(1), g->g.sphere.radius);
            break;
        case SR_OBJ_PLANE:
        case SR_OBJ_BOX:
        case SR_OBJ_TRANSFORMED:
            break;
        case SR_OBJ_DISC:
        case SR_OBJ_CONE:
        case SR_OBJ_TRIANGLE:
            bad = sr_shape_prepare(g);
            break;
        }
        if (bad) {
            (sr_set_error)(err, SR_ERR_RANGE, err ? err->file : 0,
                           bad == -1   ? SR_MSG("cone or cylinder too flat for fixed point (its radii change by "
                                                "far more than its length): use float")
                           : bad == -3 ? SR_MSG("triangle too thin for fixed point (an edge 8192 times its "
                                                "doubled area): use float")
                                       : SR_MSG("shape too small to represent at this scene's size (fixed point)"),
                           0);
            if (err) {
                err->line = o->line;
                err->col = 1;
            }
            return SR_ERR_RANGE;
        }
        if (!sr_object_bounded(o))
            np++;
        else
            nb++;
    }
    for (i = 0; i < ctx->nmaterials; i++) {
        sr_material *m = &ctx->materials[i];
        m->specular_exp = sr_div(SR_R(1), m->finish.roughness);
        m->reflective = sr_rgb_maxc(m->finish.reflection) > 0;
        if (m->reflective)
            ctx->plan.reflective_objects++;
    }
#if SR_ENABLE_TRANSPARENCY
    if (sr_transparency_prepare(ctx) < 0)
        return SR_ERR_NOMEM;
#endif
    ctx->planes = (uint32_t *)sr_arena_alloc(&ctx->arena, sizeof(uint32_t) * (size_t)(np + 1));
    ctx->bounded = (uint32_t *)sr_arena_alloc(&ctx->arena, sizeof(uint32_t) * (size_t)(nb + 1));
    if (!ctx->planes || !ctx->bounded)
        return SR_ERR_NOMEM;
    for (i = 0; i < ctx->nobjects; i++) {
        if (!sr_object_bounded(&ctx->objects[i]))
            ctx->planes[ctx->nplanes++] = (uint32_t)i;
        else
            ctx->bounded[ctx->nbounded++] = (uint32_t)i;
    }
#if SR_ENABLE_BVH
    if (ctx->nbounded >= SR_BVH_MIN_OBJECTS && sr_bvh_build(ctx, ctx->bounded, ctx->nbounded) < 0)
        return SR_ERR_NOMEM;
#else
    if (ctx->nbounded >= SR_BVH_MIN_OBJECTS) {
        /* at the object that made the count */
        (sr_set_error)(err, SR_ERR_LIMIT, err ? err->file : 0,
                       SR_MSG("this many bounded objects need the BVH, compiled out (SR_ENABLE_BVH=0)"), 0);
        if (err) {
            err->line = ctx->objects[ctx->bounded[SR_BVH_MIN_OBJECTS - 1]].line;
            err->col = 1;
        }
        return SR_ERR_LIMIT;
    }
#endif
    ctx->plan.objects = ctx->nobjects;
    ctx->needs_inv_d = ctx->bvh != 0;
    for (i = 0; i < ctx->nobjects; i++)
        if (sr_object_needs_inv_d(&ctx->objects[i]))
            ctx->needs_inv_d = 1;
    return SR_OK;
}

/* The worker areas: each the occluder cache of every light and the adaptive
 * memo of the largest adaptive light, 8-byte aligned. */
static sr_status sr_prepare_workers(sr_context *ctx)
{
    size_t bytes = sizeof(uint32_t) * (size_t)ctx->nlights + 2u * ctx->memo_bytes;
    ctx->worker_bytes = (bytes + 7u) & ~(size_t)7u;
    ctx->nworkers = ctx->cfg.workers > 0 ? ctx->cfg.workers : 1;
    if (!ctx->worker_bytes)
        return SR_OK;
    if (ctx->worker_bytes > ((size_t)-1) / (size_t)ctx->nworkers)
        return SR_ERR_NOMEM;
    ctx->worker_mem = (unsigned char *)sr_arena_alloc(&ctx->arena, ctx->worker_bytes * (size_t)ctx->nworkers);
    return ctx->worker_mem ? SR_OK : SR_ERR_NOMEM;
}

sr_status sr_scene_prepare(sr_context *ctx, sr_error *err)
{
    sr_status st;
    ctx->plan.features = sr_scene_features(ctx);   /* the scene as loaded */
    st = sr_scene_normalize(ctx, err);
    if (st != SR_OK)
        return st;
    /* a compiled-out reflection is refused by the parser, at its keyword */
    st = sr_prepare_objects(ctx, err);
    if (st == SR_OK)    /* before the lights and blur read their settings */
        st = sr_plan_budget(ctx, err);
    if (st == SR_OK)
        st = sr_prepare_lights(ctx, err, err ? err->file : 0);
    if (st == SR_OK)
        st = sr_check_colour_range(ctx, err);
    if (st == SR_OK)
        st = sr_check_camera_range(ctx, err);
    if (st == SR_OK)
        st = sr_prepare_workers(ctx);
    if (st != SR_OK)
        return st;
    ctx->plan.blur_samples = (ctx->cam.aperture > 0 && ctx->cam.blur_samples > 1) ? ctx->cam.blur_samples : 1;
    sr_blur_prepare(&ctx->cam);
    ctx->plan.max_trace_level = ctx->max_trace_level;
    st = sr_plan_worst_case(ctx, err);
    if (st != SR_OK)
        return st;
    sr_encoding_build(&ctx->encoding, ctx->linear_output, ctx->cfg.gamma_milli, ctx->assumed_gamma);
    return SR_OK;
}

/* The checks and the context every path starts with: *ctx in the block,
 * with the parser's defaults. */
static sr_status sr_context_begin(sr_context **out, void *mem, size_t mem_size, const sr_config *cfg,
                                  const void *input, size_t len, const char *file, sr_error *err)
{
    sr_arena arena;
    sr_context *ctx;
    if (err) {
        err->status = SR_OK;
        err->file = file;
        err->line = err->col = 0;
        err->msg[0] = '\0';
    }
    if (!out)
        return sr_set_error(err, SR_ERR_ARG, file, "no place for the context (out is NULL)", 0);
    *out = 0;
    if (!mem || !cfg || (!input && len))
        return sr_set_error(err, SR_ERR_ARG, file, "NULL memory block, config or text", 0);
    if (cfg->width < 1 || cfg->height < 1 || cfg->width > SR_MAX_IMAGE_SIZE || cfg->height > SR_MAX_IMAGE_SIZE)
        return sr_set_error(err, SR_ERR_ARG, file, "image size out of range (1..SR_MAX_IMAGE_SIZE)", 0);
    if (cfg->gamma_milli > 10000u)
        return sr_set_error(err, SR_ERR_ARG, file, "gamma out of range (0..10)", 0);
    if (cfg->workers < 0 || cfg->workers > SR_MAX_WORKERS)
        return sr_set_error(err, SR_ERR_ARG, file, "workers out of range (0..SR_MAX_WORKERS)", 0);
    sr_arena_init(&arena, mem, mem_size);
    ctx = (sr_context *)sr_arena_alloc(&arena, sizeof *ctx);
    if (!ctx) {
        sr_set_error(err, SR_ERR_NOMEM, file, "memory block too small for the context: ", 0);
        if (err) {
            sr_strbuf sb;
            sr_sb_init(&sb, err->msg + sr_strlen(err->msg), sizeof err->msg - sr_strlen(err->msg));
            sr_sb_putint(&sb, (long)mem_size);
            sr_sb_puts(&sb, " bytes given, at least ");
            sr_sb_putint(&sb, (long)(arena.failed_in_use + ((sizeof *ctx + 7u) & ~(size_t)7u)));
            sr_sb_puts(&sb, " needed");
        }
        return SR_ERR_NOMEM;
    }
    ctx->arena = arena;
    ctx->cfg = *cfg;
    ctx->file = file;
    ctx->ambient_light = sr_rgb3(SR_R(1), SR_R(1), SR_R(1));
    ctx->max_trace_level = 5;
    ctx->adc_bailout = SR_R(0.0039215686);   /* 1/255 */
    *out = ctx;
    return SR_OK;
}

/* After the scene is in ctx (st: how that went): the precomputation, the
 * memory message, the seal. */
static sr_status sr_context_finish(sr_context **out, sr_status st, size_t mem_size, const char *file,
                                   sr_error *err)
{
    sr_context *ctx = *out;
    *out = 0;
    if (st == SR_OK)
        st = sr_scene_prepare(ctx, err);
    if (st == SR_ERR_NOMEM) {
        if (err) {
            sr_strbuf sb;
            int line = err->line, col = err->col;
            /* kept whole without SR_ENABLE_MESSAGES: only the board knows its block */
            (sr_set_error)(err, SR_ERR_NOMEM, file, "memory block too small for this scene: ", 0);
            err->line = line;
            err->col = col;
            sr_sb_init(&sb, err->msg + sr_strlen(err->msg), sizeof err->msg - sr_strlen(err->msg));
            {
                /* in use when it failed: the kept part and the parse's */
                size_t in_use = ctx->arena.failed_in_use;
                sr_sb_putint(&sb, (long)mem_size);
                sr_sb_puts(&sb, " bytes given, at least ");
                /* allocations are whole 8-byte units */
                sr_sb_putint(&sb, (long)(in_use + ((ctx->arena.failed_request + 7u) & ~(size_t)7u)));
                sr_sb_puts(&sb, " needed (");
                sr_sb_putint(&sb, (long)ctx->arena.failed_request);
                sr_sb_puts(&sb, " more after ");
                sr_sb_putint(&sb, (long)in_use);
                sr_sb_puts(&sb, " in use)");
            }
        }
        return SR_ERR_NOMEM;
    }
    if (st != SR_OK)
        return st;
    ctx->arena.sealed = 1;
    *out = ctx;
    return SR_OK;
}

#if SR_ENABLE_PARSER
#define sr_parse_or_refuse(ctx, text, len, file, err) sr_parse_scene(ctx, text, len, file, err)
#else
#define sr_parse_or_refuse(ctx, text, len, file, err) \
    sr_set_error(err, SR_ERR_UNSUPPORTED, file, "the scene parser was compiled out (SR_ENABLE_PARSER=0): " \
                 "load a compiled scene (scanray --compile) with sr_create_from_blob", 0)
#endif

sr_status sr_create(sr_context **out, void *mem, size_t mem_size, const sr_config *cfg,
                    const char *text, size_t len, const char *file, sr_error *err)
{
    sr_status st = sr_context_begin(out, mem, mem_size, cfg, text, len, file, err);
    if (st != SR_OK)
        return st;
    st = sr_parse_or_refuse(*out, text ? text : "", len, file, err);
    return sr_context_finish(out, st, mem_size, file, err);
}

sr_status sr_create_from_blob(sr_context **out, void *mem, size_t mem_size, const sr_config *cfg,
                              const void *blob, size_t len, const char *file, sr_error *err)
{
    const unsigned char *b = (const unsigned char *)blob;
    size_t sec_off = 0, sec_len = 0;
    int math = 0;
    sr_status st = sr_context_begin(out, mem, mem_size, cfg, blob, len, file, err);
    if (st != SR_OK)
        return st;
    st = sr_blob_check(b ? b : (const unsigned char *)"", len, &sec_off, &sec_len, &math, err);
    if (st == SR_OK)
        st = sr_blob_read(*out, b, sec_off, sec_len, math, err);
    return sr_context_finish(out, st, mem_size, file, err);
}

int sr_blob_probe(const void *data, size_t len)
{
    const unsigned char *b = (const unsigned char *)data;
    return b && len >= 4 && b[0] == 'S' && b[1] == 'R' && b[2] == 'B' && b[3] == 'L';
}

sr_status sr_compile(void *mem, size_t mem_size, const sr_config *cfg, const char *text, size_t len,
                     const char *file, const void *prev, size_t prev_len,
                     const unsigned char **blob, size_t *blob_len, sr_error *err)
{
    sr_context *ctx;
    unsigned char *section, *joined;
    size_t n, off, plen;
    int math;
    sr_status st;
    if (blob)
        *blob = 0;
    if (blob_len)
        *blob_len = 0;
    st = sr_context_begin(&ctx, mem, mem_size, cfg, text, len, file, err);
    if (st != SR_OK)
        return st;
    if (!blob || !blob_len || (!prev && prev_len))
        return sr_set_error(err, SR_ERR_ARG, file, "NULL blob, blob_len or prev", 0);
    if (prev_len) {
        sr_error perr;
        st = sr_blob_check((const unsigned char *)prev, prev_len, &off, &plen, &math, &perr);
        if (st != SR_OK || math == SR_FIXED)
            return sr_set_error(err, SR_ERR_ARG, file, st != SR_OK ? "prev is not a valid blob"
                                : "prev already holds this math's section", 0);
    }
    st = sr_parse_or_refuse(ctx, text ? text : "", len, file, err);
    if (st == SR_OK) {
        /* a feature the format cannot hold is refused where it was
         * written, not lost */
        int line, col;
        const char *what;
        if (sr_blob_unsupported(ctx, &line, &col, &what)) {
            char msg[80];
            sr_strbuf sb;
            sr_sb_init(&sb, msg, sizeof msg);
            sr_sb_puts(&sb, what);
            sr_sb_puts(&sb, " cannot be held by a compiled scene: render the scene's text");
            st = (sr_set_error)(err, SR_ERR_UNSUPPORTED, file, SR_MSG(msg), 0);
            if (err) {
                err->line = line;
                err->col = col;
            }
        }
    }
#if SR_ENABLE_FOG
    if (st == SR_OK && ctx->fog) {
        st = (sr_set_error)(err, SR_ERR_UNSUPPORTED, file,
                            SR_MSG("compiled scenes cannot hold a fog: render the scene's text"), 0);
        if (err) {
            err->line = ctx->fog->line;
            err->col = ctx->fog->col;
        }
    }
#endif
#if SR_ENABLE_TRANSPARENCY
    if (st == SR_OK) {
        /* the blob format has no filter or transmit: refused, not made opaque */
        int i;
        for (i = 0; i < ctx->nobjects; i++) {
            const sr_material *m = &ctx->materials[ctx->objects[i].material];
            if (!m->pattern && (m->filter != 0 || m->transmit != 0)) {
                st = (sr_set_error)(err, SR_ERR_UNSUPPORTED, file,
                                    SR_MSG("compiled scenes cannot hold transparent pigments (filter, "
                                           "transmit): render the scene's text"), 0);
                if (err) {
                    err->line = ctx->objects[i].line;
                    err->col = 1;
                }
                break;
            }
        }
    }
#endif
    if (st == SR_OK) {
        /* the scene as parsed, before sr_scene_prepare changes it */
        uint32_t *scratch = (uint32_t *)sr_arena_alloc(&ctx->arena, sizeof(uint32_t) * (3u * (size_t)ctx->nobjects + 1u));
        n = scratch ? sr_blob_write_section(ctx, 0, 0, scratch) : 0;
        section = scratch ? (unsigned char *)sr_arena_alloc(&ctx->arena, n) : 0;
        joined = section ? (unsigned char *)sr_arena_alloc(&ctx->arena, SR_BLOB_HEADER_BYTES + prev_len + n) : 0;
        if (!section || !joined)
            st = SR_ERR_NOMEM;
        else {
            sr_blob_write_section(ctx, section, n, scratch);
            *blob_len = sr_blob_join((const unsigned char *)prev, prev_len, section, n, joined);
            *blob = joined;
        }
    }
    /* the checks of a load: a compiled scene loads wherever its text does */
    st = sr_context_finish(&ctx, st, mem_size, file, err);
    if (st != SR_OK) {
        *blob = 0;
        *blob_len = 0;
    }
    return st;
}

size_t sr_memory_used(const sr_context *ctx)
{
    return ctx ? ctx->arena.peak : 0;
}

void sr_get_plan(const sr_context *ctx, sr_plan *plan)
{
    *plan = ctx->plan;
}
