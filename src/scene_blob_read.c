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
#include "pattern.h"
#include "scene_blob.h"
#include "shape.h"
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

/* a unit vector, as the parser stores normals */
static sr_vec3 sr_runit(sr_blob_reader *r, const char *what, int line)
{
    size_t at = r->off;
    sr_vec3 v = sr_rvec(r);
    sr_real len = sr_v3_len(v);
    if (!(len > SR_R(0.999) && len < SR_R(1.001)))
        (sr_rd_fail)(r, SR_ERR_RANGE, at, what, line);
    return v;
}

static void sr_rmatrix(sr_blob_reader *r, sr_real m[3][3])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            m[i][j] = sr_rreal(r);
}

/* the block the object's parameters live in (shape.h), zeroed */
static void *sr_rd_alloc(sr_blob_reader *r, sr_context *ctx, size_t bytes)
{
    void *p = sr_arena_alloc(&ctx->arena, bytes);
    if (!p) {
        if (r->st == SR_OK) {
            r->st = SR_ERR_NOMEM;
            if (r->err) {
                r->err->status = SR_ERR_NOMEM;
                r->err->line = r->err->col = 0;
                r->err->msg[0] = '\0';
            }
        }
        return 0;
    }
    sr_memzero(p, bytes);
    return p;
}

#if SR_ENABLE_TRANSFORMS
/* fwd and inv of a transformed object: one the inverse of the other up to
 * the rounding the parser's compositions leave. No entry of fwd inv may be
 * further from the identity's than 1/8 plus a bound on that rounding from
 * the sizes of fwd's row and inv's column. A singular pair (the parser
 * refuses a singular matrix) fails it; so does a fwd whose bounds would
 * not be the object's. (normalize.c then refuses a pair too flat for
 * fixed point, as for text.) */
static int sr_rd_xform_ok(const sr_xform *xf)
{
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
#if SR_FIXED
            /* raw steps: entries below 2^31, products below 2^62, in 2^-32 */
            int64_t p = 0, rowsum = 0, colsum = 0, dev, tol;
            for (k = 0; k < 3; k++) {
                p += (int64_t)xf->fwd[i][k] * xf->inv[k][j];
                rowsum += sr_abs((int64_t)xf->fwd[i][k]);
                colsum += sr_abs((int64_t)xf->inv[k][j]);
            }
            dev = p - (i == j ? (int64_t)1 << 32 : 0);
            dev = dev < 0 ? -dev : dev;
            tol = ((int64_t)1 << 29) + (rowsum / 8) * (colsum / 8) + (rowsum << 6);
#else
            sr_real p = 0, rowsum = 0, colsum = 0, dev, tol;
            for (k = 0; k < 3; k++) {
                p += xf->fwd[i][k] * xf->inv[k][j];
                rowsum += sr_abs(xf->fwd[i][k]);
                colsum += sr_abs(xf->inv[k][j]);
            }
            dev = sr_abs(p - (i == j ? SR_R(1) : 0));
            tol = SR_R(0.125) + rowsum * colsum / 64 + rowsum / 1024;
#endif
            if (!(dev <= tol))
                return 0;
        }
    return 1;
}
#endif

/* The triangle's corners on a line, exactly (fixed point: coordinates
 * within the parse range, below 2^30 steps, so each product of two
 * differences is below 2^62) */
static int sr_rd_flat(const sr_tri *tr)
{
#if SR_FIXED
    int64_t a[3], b[3];
    const sr_real *v0 = &tr->v[0].x, *v1 = &tr->v[1].x, *v2 = &tr->v[2].x;
    int i;
    for (i = 0; i < 3; i++) {
        a[i] = (int64_t)v1[i] - v0[i];
        b[i] = (int64_t)v2[i] - v0[i];
    }
    return a[1] * b[2] == a[2] * b[1] && a[2] * b[0] == a[0] * b[2] && a[0] * b[1] == a[1] * b[0];
#else
    sr_vec3 c = sr_v3_cross(sr_v3_sub(tr->v[1], tr->v[0]), sr_v3_sub(tr->v[2], tr->v[0]));
    return c.x == 0 && c.y == 0 && c.z == 0;
#endif
}

static void sr_read_geometry(sr_blob_reader *r, sr_context *ctx, sr_object *o, size_t at, int depth)
{
    int i;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        o->g.sphere.centre = sr_rvec(r);
        o->g.sphere.radius = sr_rreal(r);
        if (!(o->g.sphere.radius > 0))
            sr_rd_fail(r, SR_ERR_RANGE, at, "sphere radius must be positive", o->line);
        break;
    case SR_OBJ_PLANE:
        o->g.plane.normal = sr_runit(r, SR_MSG("plane normal must be a unit vector"), o->line);
        o->g.plane.dist = sr_rreal(r);
        break;
    case SR_OBJ_BOX:
        o->g.box.lo = sr_rvec(r);
        o->g.box.hi = sr_rvec(r);
        if (!(o->g.box.lo.x <= o->g.box.hi.x && o->g.box.lo.y <= o->g.box.hi.y &&
              o->g.box.lo.z <= o->g.box.hi.z))
            sr_rd_fail(r, SR_ERR_RANGE, at, "box corners not sorted", o->line);
        break;
    case SR_OBJ_DISC: {
#if !SR_ENABLE_SHAPES   /* refused: the rest is never reached (and not in the image) */
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "'disc' was compiled out (SR_ENABLE_SHAPES=0)", o->line);
        return;
#endif
        sr_disc *dc = (sr_disc *)sr_rd_alloc(r, ctx, sizeof *dc);
        o->g.disc = dc;
        if (!dc)
            return;
        dc->centre = sr_rvec(r);
        dc->normal = sr_runit(r, SR_MSG("disc normal must be a unit vector"), o->line);
        dc->radius = sr_rreal(r);
        dc->hole = sr_rreal(r);
        if (dc->radius < 0 || dc->hole < 0)     /* the parser keeps |radius|, |hole| */
            sr_rd_fail(r, SR_ERR_RANGE, at, "disc radius and hole must not be negative", o->line);
        break;
    }
    case SR_OBJ_CONE: {
#if !SR_ENABLE_SHAPES   /* refused: the rest is never reached (and not in the image) */
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "'cone' was compiled out (SR_ENABLE_SHAPES=0)", o->line);
        return;
#endif
        sr_cone *c = (sr_cone *)sr_rd_alloc(r, ctx, sizeof *c);
        size_t at_flags;
        uint32_t open, cyl;
        o->g.cone = c;
        if (!c)
            return;
        c->base = sr_rvec(r);
        c->cap = sr_rvec(r);
        c->r1 = sr_rreal(r);
        c->r2 = sr_rreal(r);
        at_flags = r->off;
        open = sr_r8(r);
        cyl = sr_r8(r);
        sr_rzero(r, 2);
        if (open > 1 || cyl > 1 || (cyl && c->r1 != c->r2) || (!cyl && c->r1 == c->r2))
            sr_rd_fail(r, SR_ERR_BLOB, at_flags, "bad cone flags", o->line);
        c->open = (uint8_t)open;
        c->cylinder = (uint8_t)cyl;
        if (c->r1 < 0 || c->r2 < 0 || (c->r1 == 0 && c->r2 == 0))
            sr_rd_fail(r, SR_ERR_RANGE, at, "cone radii must be >= 0 and not both 0", o->line);
        if (c->base.x == c->cap.x && c->base.y == c->cap.y && c->base.z == c->cap.z)
            sr_rd_fail(r, SR_ERR_RANGE, at, "degenerate cone: the base point is the cap point", o->line);
        break;
    }
    case SR_OBJ_TRIANGLE: {
#if !SR_ENABLE_TRIANGLES   /* refused: the rest is never reached (and not in the image) */
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "'triangle' was compiled out (SR_ENABLE_TRIANGLES=0)", o->line);
        return;
#endif
        sr_tri *tr = (sr_tri *)sr_rd_alloc(r, ctx, sizeof *tr);
        size_t at_flags = r->off;
        uint32_t smooth;
        o->g.tri = tr;
        if (!tr)
            return;
        smooth = sr_r8(r);
        sr_rzero(r, 1);
        sr_rzero(r, 2);
        if (smooth > 1)
            sr_rd_fail(r, SR_ERR_BLOB, at_flags, "bad triangle flags", o->line);
        tr->smooth = (uint8_t)(smooth & 1u);
        for (i = 0; i < 3; i++)
            tr->v[i] = sr_rvec(r);
        for (i = 0; tr->smooth && i < 3; i++) {
            /* unit, or (a mesh's non-uniform transform) the longest of the
             * three unit and none zero */
            size_t at_n = r->off;
            sr_real len;
            tr->vn[i] = sr_rvec(r);
            len = sr_v3_len(tr->vn[i]);
            if (!(len > 0 && len < SR_R(1.001)))
                sr_rd_fail(r, SR_ERR_RANGE, at_n, "smooth_triangle normal must be a unit vector", o->line);
        }
        /* the parser drops a flat triangle (exactly flat: so is its rounded
         * cross product, the parser's test) */
        if (r->st == SR_OK && sr_rd_flat(tr))
            sr_rd_fail(r, SR_ERR_RANGE, at, "degenerate triangle (its corners are on a line)", o->line);
        break;
    }
    case SR_OBJ_TRANSFORMED: {
        sr_xform *xf;
        size_t at_base;
        uint32_t type;
        if (depth > 0) {              /* the parser never nests them */
            sr_rd_fail(r, SR_ERR_BLOB, at, "bad object type", o->line);
            return;
        }
        xf = (sr_xform *)sr_rd_alloc(r, ctx, sizeof *xf);
        o->g.xf = xf;
        if (!xf)
            return;
        sr_rmatrix(r, xf->inv);
        sr_rmatrix(r, xf->fwd);
        xf->t = sr_rvec(r);
        at_base = r->off;
        type = sr_r8(r);
        sr_rzero(r, 1);
        sr_rzero(r, 2);
        if (r->st != SR_OK)
            return;
#if SR_ENABLE_TRANSFORMS
        if (!sr_rd_xform_ok(xf))
            sr_rd_fail(r, SR_ERR_RANGE, at, "transform is singular or not its own inverse's inverse", o->line);
#else
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "transforms were compiled out (SR_ENABLE_TRANSFORMS=0)", o->line);
#endif
        if (type >= SR_OBJ_TRANSFORMED) {
            sr_rd_fail(r, SR_ERR_BLOB, at_base, "bad object type", o->line);
            return;
        }
        /* the base as the parser leaves it: the object's line and flags */
        xf->base.type = (uint8_t)type;
        xf->base.no_shadow = o->no_shadow;
        xf->base.material = 0;
        xf->base.line = o->line;
        sr_read_geometry(r, ctx, &xf->base, at_base, depth + 1);
        break;
    }
    }
}

#if SR_ENABLE_PATTERNS
static void sr_read_pattern(sr_blob_reader *r, sr_context *ctx, sr_pattern *pt)
{
    size_t at = r->off;
    uint32_t kind = sr_r8(r), wave = sr_r8(r), nmap = sr_r16(r);
    sr_map_entry *map = 0;
    int i;
    pt->line = sr_rpos(r);
    pt->col = sr_rpos(r);
    if (kind > SR_PAT_BRICK || wave > 1 || nmap > SR_MAX_COLOR_MAP || (nmap && kind != SR_PAT_GRADIENT)) {
        sr_rd_fail(r, SR_ERR_BLOB, at, "bad pattern kind, flags or color_map count", pt->line);
        return;
    }
    pt->kind = (uint8_t)kind;
    pt->wave = (uint8_t)wave;
    sr_rmatrix(r, pt->m);
    pt->t = sr_rvec(r);
    for (i = 0; i < 3; i++)
        pt->colour[i] = sr_rrgb(r);
    pt->u.brick.size = sr_rvec(r);
    pt->u.brick.mortar = sr_rreal(r);
    pt->gradient = sr_rvec(r);
    pt->frequency = sr_rreal(r);
    pt->phase = sr_rreal(r);
    if (!(pt->u.brick.size.x > 0 && pt->u.brick.size.y > 0 && pt->u.brick.size.z > 0))
        sr_rd_fail(r, SR_ERR_RANGE, at, "brick_size must be positive", pt->line);
    if (pt->u.brick.mortar < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "mortar must not be negative", pt->line);
    if (kind == SR_PAT_GRADIENT && !(sr_v3_len(pt->gradient) > SR_R(0.999) && sr_v3_len(pt->gradient) < SR_R(1.001)))
        sr_rd_fail(r, SR_ERR_RANGE, at, "gradient vector must be a unit vector", pt->line);
    if (r->st != SR_OK)
        return;
    /* the entries' bytes are there before their room is taken */
    if (r->end - r->off < (size_t)nmap * SR_BLOB_MAP_ENTRY_BYTES) {
        sr_rd_fail(r, SR_ERR_BLOB, at, "truncated section", pt->line);
        return;
    }
    if (nmap) {
        map = (sr_map_entry *)sr_rd_alloc(r, ctx, sizeof *map * nmap);
        if (!map)
            return;
    }
    for (i = 0; i < (int)nmap; i++) {
        size_t at_e = r->off;
        map[i].value = sr_rreal(r);
        map[i].colour = sr_rrgb(r);
        if (i && map[i].value < map[i - 1].value)
            sr_rd_fail(r, SR_ERR_RANGE, at_e, "color_map values must not decrease", pt->line);
    }
    pt->map = map;
    pt->nmap = (uint16_t)nmap;
    if (r->st == SR_OK && sr_pattern_finish(pt) < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "pattern out of range after its transforms", pt->line);
}
#endif

static void sr_read_material(sr_blob_reader *r, sr_material *m, const sr_pattern *patterns, uint32_t npat)
{
    size_t at = r->off;
    sr_finish *f = &m->finish;
    uint32_t pat = sr_r16(r);
    sr_rzero(r, 2);
    sr_memzero(m, sizeof *m);
    if (pat > npat)
        sr_rd_fail(r, SR_ERR_BLOB, at, "bad pattern index", 0);
    m->pattern = pat && pat <= npat ? &patterns[pat - 1] : 0;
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
        sr_rd_fail(r, SR_ERR_RANGE, at, "brilliance must not be negative", 0);
    if (f->phong_size < 0)
        sr_rd_fail(r, SR_ERR_RANGE, at, "phong_size must not be negative", 0);
    if (!(f->roughness > SR_R(0.0005)))
        sr_rd_fail(r, SR_ERR_RANGE, at, "roughness must be above 0.0005", 0);
#if !SR_ENABLE_REFLECTION
    if (sr_rgb_maxc(f->reflection) > 0)
        sr_rd_fail(r, SR_ERR_UNSUPPORTED, at, "reflection was compiled out (SR_ENABLE_REFLECTION=0)", 0);
#endif
#if SR_ENABLE_PATTERNS
    if (m->pattern)   /* as the parser: the colour bounds what the pattern gives (fixed_range.c) */
        m->pigment = sr_pattern_bound(m->pattern);
#endif
}

static void sr_read_object(sr_blob_reader *r, sr_context *ctx, sr_object *o, sr_material *m,
                           const sr_material *table, uint32_t nmat)
{
    size_t at = r->off;
    uint32_t type = sr_r8(r), no_shadow = sr_r8(r), mat = sr_r16(r);
    o->line = sr_rpos(r);
    if (type > SR_OBJ_TRANSFORMED || no_shadow > 1) {
        sr_rd_fail(r, SR_ERR_BLOB, at, "bad object type", o->line);
        return;
    }
    if (mat >= nmat) {
        sr_rd_fail(r, SR_ERR_BLOB, at + 2, "bad material index", o->line);
        return;
    }
    *m = table[mat];
    o->type = (uint8_t)type;
    o->no_shadow = (uint8_t)no_shadow;
    sr_read_geometry(r, ctx, o, at, 0);
}

static sr_status sr_rd_nomem(sr_error *err)
{
    if (err) {
        err->status = SR_ERR_NOMEM;
        err->line = err->col = 0;
        err->msg[0] = '\0';
    }
    return SR_ERR_NOMEM;
}

sr_status sr_blob_read(sr_context *ctx, const unsigned char *blob, size_t sec_off, size_t sec_len,
                       int math, sr_error *err)
{
    sr_blob_reader r;
    size_t at, need;
    uint32_t nl, np, nm, no, sky, i;
    sr_pattern *patterns = 0;
    sr_material *table = 0;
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
    np = sr_r16(&r);
    nm = sr_r16(&r);
    no = sr_r16(&r);
    sky = sr_r16(&r);
    sr_rzero(&r, 2);
    if (r.st != SR_OK)
        return r.st;
    /* every count against the bytes left, before anything is allocated */
    need = (size_t)nl * SR_BLOB_LIGHT_BYTES + (size_t)np * SR_BLOB_PATTERN_BYTES +
           (size_t)nm * SR_BLOB_MATERIAL_BYTES + (size_t)no * SR_BLOB_OBJECT_MIN_BYTES;
    if (nl > SR_MAX_LIGHTS)
        sr_rd_fail(&r, SR_ERR_LIMIT, at, "more light sources than SR_MAX_LIGHTS allows (sr_config.h)", 0);
    else if (r.end - r.off < need || (no && !nm) || nm > no || sky > np)
        sr_rd_fail(&r, SR_ERR_BLOB, at, "the counts do not match the section's length", 0);
#if !SR_ENABLE_PATTERNS
    else if (np)
        sr_rd_fail(&r, SR_ERR_UNSUPPORTED, at, "pattern pigments were compiled out (SR_ENABLE_PATTERNS=0)", 0);
#endif
    if (r.st != SR_OK)
        return r.st;
    ctx->nlights = (int)nl;
    if (nl) {                    /* lights by count, as the parser leaves them */
        ctx->lights = (sr_light *)sr_arena_alloc(&ctx->arena, sizeof(sr_light) * (size_t)nl);
        if (!ctx->lights)
            return sr_rd_nomem(err);
    }
    for (i = 0; i < nl && r.st == SR_OK; i++)
        sr_read_light(&r, &ctx->lights[i]);
    if (np && r.st == SR_OK) {
        patterns = (sr_pattern *)sr_arena_alloc(&ctx->arena, sizeof(sr_pattern) * (size_t)np);
        if (!patterns)
            return sr_rd_nomem(err);
        sr_memzero(patterns, sizeof(sr_pattern) * (size_t)np);
    }
#if SR_ENABLE_PATTERNS
    for (i = 0; i < np && r.st == SR_OK; i++)
        sr_read_pattern(&r, ctx, &patterns[i]);
    if (sky && patterns && r.st == SR_OK)   /* none: a light's error came first */
        ctx->sky = &patterns[sky - 1];
#endif
    if (nm && r.st == SR_OK) {   /* the table, while the objects are read */
        table = (sr_material *)sr_arena_alloc_temp(&ctx->arena, sizeof(sr_material) * (size_t)nm);
        if (!table)
            return sr_rd_nomem(err);
    }
    for (i = 0; i < nm && r.st == SR_OK; i++)
        sr_read_material(&r, &table[i], patterns, np);
    ctx->nobjects = ctx->nmaterials = (int)no;
    if (no && r.st == SR_OK) {
        ctx->objects = (sr_object *)sr_arena_alloc(&ctx->arena, sizeof(sr_object) * (size_t)no);
        ctx->materials = (sr_material *)sr_arena_alloc(&ctx->arena, sizeof(sr_material) * (size_t)no);
        if (!ctx->objects || !ctx->materials) {
            sr_arena_release_temp(&ctx->arena);
            return sr_rd_nomem(err);
        }
        sr_memzero(ctx->objects, sizeof(sr_object) * (size_t)no);
    }
    for (i = 0; i < no && r.st == SR_OK; i++) {
        ctx->objects[i].material = (uint16_t)i;
        sr_read_object(&r, ctx, &ctx->objects[i], &ctx->materials[i], table, nm);
    }
    sr_arena_release_temp(&ctx->arena);
    if (r.st == SR_OK && r.off != r.end)
        sr_rd_fail(&r, SR_ERR_BLOB, r.off, "bytes after the last object", 0);
    if (r.st != SR_OK) {
        ctx->nobjects = ctx->nmaterials = 0;   /* a half-read object is never prepared */
        ctx->sky = 0;
    }
    return r.st;
}
