/* scene_blob_read.c - a compiled scene's section into a fresh context.
 *
 * Hostile input is expected: every count is checked against the bytes left
 * before anything is allocated, every scalar against the parser's range
 * (and converted when the section is the other math's), every flag and
 * index against what the parser can produce, and every rule the parser
 * enforces (positive radius, roughness, compiled-out features ...) is
 * enforced again. The first error wins and names its byte offset; the
 * checks that follow the parse (normalize.c, fixed_range.c) then run in
 * sr_scene_prepare exactly as for the text.
 */
#include "camera.h"
#include "parse.h"
#include "scene_blob.h"
#include "util.h"

typedef struct sr_blob_reader {
    const unsigned char *b;
    size_t off, end;        /* absolute offsets into the blob */
    int math;               /* the section's: SR_BLOB_MATH_* */
    sr_error *err;
    sr_status st;           /* of the first error */
} sr_blob_reader;

static void (sr_rd_fail)(sr_blob_reader *r, sr_status st, size_t off, const char *msg, int line)
{
    if (r->st != SR_OK)
        return;
    r->st = st;
    sr_blob_error(r->err, st, off, msg, 0);
    if (r->err && line > 0) {
        sr_strbuf sb;
        size_t n = sr_strlen(r->err->msg);
        sr_sb_init(&sb, r->err->msg + n, sizeof r->err->msg - n);
        sr_sb_puts(&sb, " (scene line ");
        sr_sb_putint(&sb, line);
        sr_sb_puts(&sb, ")");
    }
}
#define sr_rd_fail(r, st, off, msg, line) (sr_rd_fail)(r, st, off, SR_MSG(msg), line)

static uint32_t sr_r8(sr_blob_reader *r)
{
    if (r->off >= r->end) {
        sr_rd_fail(r, SR_ERR_BLOB, r->off, "truncated section", 0);
        return 0;
    }
    return r->b[r->off++];
}

static uint32_t sr_r16(sr_blob_reader *r)
{
    uint32_t lo = sr_r8(r);
    return lo | sr_r8(r) << 8;
}

static uint32_t sr_r32(sr_blob_reader *r)
{
    uint32_t lo = sr_r16(r);
    return lo | sr_r16(r) << 16;
}

#if SR_FIXED
/* binary32 bits to Q16.16, rounded to nearest (ties away from zero), in
 * integers; 0 if it does not fit within limit (or is not a number). */
static int sr_float_bits_to_real(uint32_t bits, sr_real limit, sr_real *out)
{
    int e = (int)((bits >> 23) & 0xFFu);
    uint64_t m = bits & 0x7FFFFFu, q;
    int shift;
    if (e == 255)
        return 0;
    if (e == 0)
        e = 1;                     /* subnormal: no implicit bit */
    else
        m |= 0x800000u;
    /* value = m 2^(e-150); in steps of 2^-16: m 2^(e-134) */
    shift = e - 134;
    if (shift >= 0) {
        if (shift > 16 || (m << shift) > (uint64_t)limit)
            return 0;
        q = m << shift;
    } else if (shift < -40) {
        q = 0;
    } else {
        q = (m + ((uint64_t)1 << (-shift - 1))) >> -shift;
    }
    if (q > (uint64_t)limit)
        return 0;
    *out = (bits >> 31) ? -(sr_real)q : (sr_real)q;
    return 1;
}
#endif

/* a scalar within |x| <= limit (the parser's range), in this build's math */
static sr_real sr_rreal_within(sr_blob_reader *r, sr_real limit)
{
    size_t at = r->off;
    uint32_t bits = sr_r32(r);
    sr_real x = 0;
    int ok;
#if SR_FIXED
    if (r->math == SR_BLOB_MATH_FIXED) {
        x = (sr_real)(int32_t)bits;
        ok = x >= -limit && x <= limit;
    } else {
        ok = sr_float_bits_to_real(bits, limit, &x);
    }
#else
    if (r->math == SR_BLOB_MATH_FLOAT)
        sr_memcopy(&x, &bits, sizeof x);
    else
        x = (sr_real)(int32_t)bits * SR_R(1.52587890625e-5);   /* 2^-16: exact */
    ok = x >= -limit && x <= limit;   /* false for NaN */
#endif
    if (!ok) {
        sr_rd_fail(r, SR_ERR_RANGE, at, "value out of range" SR_PARSE_RANGE_TEXT, 0);
        return 0;
    }
    return x;
}

static sr_real sr_rreal(sr_blob_reader *r) { return sr_rreal_within(r, SR_PARSE_VALUE_MAX); }

static sr_vec3 sr_rvec(sr_blob_reader *r)
{
    sr_real x = sr_rreal(r), y = sr_rreal(r);
    return sr_v3(x, y, sr_rreal(r));
}

static sr_rgb sr_rrgb(sr_blob_reader *r)
{
    sr_real x = sr_rreal(r), y = sr_rreal(r);
    return sr_rgb3(x, y, sr_rreal(r));
}

/* a u8/u16/u32 field that must be 0 */
static void sr_rzero(sr_blob_reader *r, int bytes)
{
    size_t at = r->off;
    uint32_t v = bytes == 1 ? sr_r8(r) : bytes == 2 ? sr_r16(r) : sr_r32(r);
    if (v)
        sr_rd_fail(r, SR_ERR_BLOB, at, "reserved field not zero", 0);
}

/* a line or column number */
static int sr_rpos(sr_blob_reader *r)
{
    size_t at = r->off;
    uint32_t v = sr_r32(r);
    if (v > 0x7FFFFFFFu) {
        sr_rd_fail(r, SR_ERR_BLOB, at, "bad line or column", 0);
        return 0;
    }
    return (int)v;
}

static void sr_read_settings(sr_blob_reader *r, sr_context *ctx)
{
    size_t at = r->off;
    uint32_t v = sr_r8(r);
    if (v > 1)
        sr_rd_fail(r, SR_ERR_BLOB, at, "bad gamma flag", 0);
    ctx->linear_output = (int)v;
    sr_rzero(r, 1);
    at = r->off;
    v = sr_r16(r);
    if (v < 1)
        sr_rd_fail(r, SR_ERR_RANGE, at, "max_trace_level below 1", 0);
    else if (v > SR_MAX_TRACE_LEVEL)
        sr_rd_fail(r, SR_ERR_LIMIT, at, "max_trace_level above SR_MAX_TRACE_LEVEL (sr_config.h)", 0);
    ctx->max_trace_level = (int)v;
    at = r->off;
    ctx->adc_bailout = sr_rreal(r);
    if (ctx->adc_bailout < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "adc_bailout must not be negative", 0);
    at = r->off;
    ctx->assumed_gamma = sr_rreal(r);   /* 0: none given (1.0); else 0.1..10, as the parser */
    if (ctx->assumed_gamma != 0 && !(ctx->assumed_gamma >= SR_R(0.1) && ctx->assumed_gamma <= SR_R(10)))
        sr_rd_fail(r, SR_ERR_RANGE, at, "assumed_gamma must be in 0.1..10", 0);
    ctx->background = sr_rrgb(r);
    ctx->ambient_light = sr_rrgb(r);
    ctx->lossy_line = sr_rpos(r);
    ctx->lossy_col = sr_rpos(r);
#if SR_FIXED
    if (r->math != SR_BLOB_MATH_FIXED)
        ctx->lossy_line = ctx->lossy_col = 0;   /* float's rounding says nothing of ours */
#endif
}

static void sr_read_camera(sr_blob_reader *r, sr_camera *c)
{
    size_t at = r->off;
    c->location = sr_rvec(r);
    c->direction = sr_rvec(r);
    c->right = sr_rvec(r);
    c->up = sr_rvec(r);
    if (!(sr_v3_len(c->right) > 0) || !(sr_v3_len(c->direction) > 0) || !(sr_v3_len(c->up) > 0))
        sr_rd_fail(r, SR_ERR_RANGE, at, "camera right, up and direction must not be zero", 0);
    at = r->off;
    c->aperture = sr_rreal(r);
    if (c->aperture < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "aperture must not be negative", 0);
    at = r->off;
    /* a length of a difference of two scene vectors: up to 2 x the range */
    c->focal_distance = sr_rreal_within(r, SR_PARSE_VALUE_MAX * 2);
    if (c->focal_distance < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "focal distance must not be negative", 0);
    at = r->off;
    c->confidence = sr_rreal(r);
    if (!(c->confidence >= 0 && c->confidence < SR_R(1)))
        sr_rd_fail(r, SR_ERR_RANGE, at, "confidence must be in [0, 1)", 0);
    at = r->off;
    c->variance = sr_rreal(r);
    if (!(c->variance >= 0 && c->variance <= SR_R(1)))
        sr_rd_fail(r, SR_ERR_RANGE, at, "variance must be in [0, 1]", 0);
    at = r->off;
    c->blur_samples = (int)sr_r16(r);
    c->blur_min = (int)sr_r16(r);
    if (c->blur_samples > SR_MAX_BLUR_SAMPLES || c->blur_min > c->blur_samples)
        sr_rd_fail(r, SR_ERR_RANGE, at, "bad blur_samples", 0);
    if (c->aperture > 0 && c->blur_samples > 1) {
#if !SR_ENABLE_DOF
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "focal blur was compiled out (SR_ENABLE_DOF=0)", 0);
#endif
        if (!(c->focal_distance > SR_R(1e-4)))
            sr_rd_fail(r, SR_ERR_RANGE, at, "camera focal_point is at the camera location", 0);
    }
    sr_camera_derive(c);
}

static void sr_read_light(sr_blob_reader *r, sr_light *l)
{
    size_t at = r->off, at_n;
    uint32_t flags, adaptive;
    sr_memzero(l, sizeof *l);
    l->pos = sr_rvec(r);
    l->colour = sr_rrgb(r);
    l->axis1 = sr_rvec(r);
    l->axis2 = sr_rvec(r);
    l->fade_distance = sr_rreal(r);
    l->fade_power = sr_rreal(r);
    at_n = r->off;
    l->n1 = (int)sr_r16(r);
    l->n2 = (int)sr_r16(r);
    adaptive = sr_r8(r);
    flags = sr_r8(r);
    l->warned = sr_r8(r);
    sr_rzero(r, 1);
    l->line = sr_rpos(r);
    l->col = sr_rpos(r);
    l->adaptive = (int)adaptive - 1;
    l->shadowless = (flags & SR_BLOB_L_SHADOWLESS) != 0;
    l->area = (flags & SR_BLOB_L_AREA) != 0;
    l->jitter = (flags & SR_BLOB_L_JITTER) != 0;
    l->circular = (flags & SR_BLOB_L_CIRCULAR) != 0;
    l->orient = (flags & SR_BLOB_L_ORIENT) != 0;
    l->area_illumination = (flags & SR_BLOB_L_AREA_ILLUMINATION) != 0;
    if (l->fade_distance < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "fade_distance must not be negative", l->line);
    if (l->fade_power < 0 || l->fade_power > SR_R(64))
        sr_rd_fail(r, SR_ERR_RANGE, at, "fade_power must be in 0..64", l->line);
    if (l->n1 < 1 || l->n2 < 1 || l->n1 > SR_MAX_AREA_SIZE || l->n2 > SR_MAX_AREA_SIZE ||
        (!l->area && (l->n1 != 1 || l->n2 != 1)))
        sr_rd_fail(r, SR_ERR_RANGE, at_n, "bad area_light size", l->line);
    if (adaptive > 17 || (flags & ~SR_BLOB_L_ALL) || l->warned > 0x7Fu)
        sr_rd_fail(r, SR_ERR_BLOB, at_n + 4, "bad light flags", l->line);
    if (l->circular && (l->n1 <= 1 || l->n2 <= 1))
        sr_rd_fail(r, SR_ERR_RANGE, at_n, "a circular area light needs more than 1 point per axis", l->line);
#if !SR_ENABLE_AREA_LIGHTS
    if (l->area)
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at_n, "area lights were compiled out (SR_ENABLE_AREA_LIGHTS=0)",
                   l->line);
#endif
}

static void sr_read_geometry(sr_blob_reader *r, sr_object *o, size_t at)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        o->g.sphere.centre = sr_rvec(r);
        o->g.sphere.radius = sr_rreal(r);
        sr_rzero(r, 4);
        sr_rzero(r, 4);
        if (!(o->g.sphere.radius > 0))
            sr_rd_fail(r, SR_ERR_RANGE, at, "sphere radius must be positive", o->line);
        break;
    case SR_OBJ_PLANE: {
        sr_real len;
        o->g.plane.normal = sr_rvec(r);
        o->g.plane.dist = sr_rreal(r);
        sr_rzero(r, 4);
        sr_rzero(r, 4);
        /* the parser stores the normal normalised */
        len = sr_v3_len(o->g.plane.normal);
        if (!(len > SR_R(0.999) && len < SR_R(1.001)))
            sr_rd_fail(r, SR_ERR_RANGE, at, "plane normal must be a unit vector", o->line);
        break;
    }
    case SR_OBJ_BOX:
        o->g.box.lo = sr_rvec(r);
        o->g.box.hi = sr_rvec(r);
        if (!(o->g.box.lo.x <= o->g.box.hi.x && o->g.box.lo.y <= o->g.box.hi.y &&
              o->g.box.lo.z <= o->g.box.hi.z))
            sr_rd_fail(r, SR_ERR_RANGE, at, "box corners not sorted", o->line);
        break;
    case SR_OBJ_DISC:        /* not in the format: sr_read_object refuses the type */
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED: /* refused by the type bound in sr_read_object */
        break;
    }
}

static void sr_read_object(sr_blob_reader *r, sr_object *o, sr_material *m)
{
    size_t at = r->off;
    sr_finish *f = &m->finish;
    uint32_t type = sr_r8(r), no_shadow = sr_r8(r);
    sr_rzero(r, 2);
    o->line = sr_rpos(r);
    if (type > SR_OBJ_BOX || no_shadow > 1) {
        sr_rd_fail(r, SR_ERR_BLOB, at, "bad object type", o->line);
        return;
    }
    o->type = (uint8_t)type;
    o->no_shadow = (uint8_t)no_shadow;
    sr_read_geometry(r, o, at);
    m->pigment = sr_rrgb(r);
    f->ambient = sr_rrgb(r);
    f->diffuse = sr_rreal(r);
    f->brilliance = sr_rreal(r);
    f->phong = sr_rreal(r);
    f->phong_size = sr_rreal(r);
    f->specular = sr_rreal(r);
    f->roughness = sr_rreal(r);
    f->reflection = sr_rrgb(r);
    if (f->brilliance < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "brilliance must not be negative", o->line);
    if (f->phong_size < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "phong_size must not be negative", o->line);
    if (!(f->roughness > SR_R(0.0005)))
        sr_rd_fail(r, SR_ERR_RANGE, at, "roughness must be above 0.0005", o->line);
#if !SR_ENABLE_REFLECTION
    if (sr_rgb_maxc(f->reflection) > 0)
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "reflection was compiled out (SR_ENABLE_REFLECTION=0)", o->line);
#endif
}

sr_status sr_blob_read(sr_context *ctx, const unsigned char *blob, size_t sec_off, size_t sec_len,
                       int math, sr_error *err)
{
    sr_blob_reader r;
    size_t at;
    uint32_t nl, no, i;
    r.b = blob;
    r.off = sec_off;
    r.end = sec_off + sec_len;
    r.math = math;
    r.err = err;
    r.st = SR_OK;
    sr_read_settings(&r, ctx);
    sr_read_camera(&r, &ctx->cam);
    at = r.off;
    nl = sr_r16(&r);
    no = sr_r16(&r);
    if (r.st != SR_OK)
        return r.st;
    if (nl > SR_MAX_LIGHTS)
        sr_rd_fail(&r, SR_ERR_LIMIT, at, "more light sources than SR_MAX_LIGHTS allows (sr_config.h)", 0);
    else if (r.end - r.off != (size_t)nl * SR_BLOB_LIGHT_BYTES + (size_t)no * SR_BLOB_OBJECT_BYTES)
        sr_rd_fail(&r, SR_ERR_BLOB, at, "the light and object counts do not match the section's length", 0);
    if (r.st != SR_OK)
        return r.st;
    ctx->nlights = (int)nl;
    if (nl) {                    /* lights by count, as the parser leaves them */
        ctx->lights = (sr_light *)sr_arena_alloc(&ctx->arena, sizeof(sr_light) * (size_t)nl);
        if (!ctx->lights) {
            if (err) {
                err->status = SR_ERR_NOMEM;
                err->line = err->col = 0;
                err->msg[0] = '\0';
            }
            return SR_ERR_NOMEM;
        }
    }
    for (i = 0; i < nl && r.st == SR_OK; i++)
        sr_read_light(&r, &ctx->lights[i]);
    ctx->nobjects = ctx->nmaterials = (int)no;
    if (no && r.st == SR_OK) {
        ctx->objects = (sr_object *)sr_arena_alloc(&ctx->arena, sizeof(sr_object) * (size_t)no);
        ctx->materials = (sr_material *)sr_arena_alloc(&ctx->arena, sizeof(sr_material) * (size_t)no);
        if (!ctx->objects || !ctx->materials) {
            if (err) {
                err->status = SR_ERR_NOMEM;
                err->line = err->col = 0;
                err->msg[0] = '\0';
            }
            return SR_ERR_NOMEM;
        }
    }
    for (i = 0; i < no && r.st == SR_OK; i++) {
        ctx->objects[i].material = (uint16_t)i;
        sr_read_object(&r, &ctx->objects[i], &ctx->materials[i]);
    }
    return r.st;
}
