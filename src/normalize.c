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
 *
 * The range argument. Geometry (objects, the camera, its focal distance and
 * aperture) is brought to |x| < 16, but for planes: they must only lie
 * within SR_ORIGIN_MAX (2048, geom.h), the scale lowered until they do. Lights only need their vectors to the
 * scene to fit, so a light may stay far away: its reach (centre plus its
 * sampled axes, in 64 bits: 3 x 16383 overflows Q16.16) must be at most
 * SR_LIGHT_REACH = 16384 after scaling, and where it is not, the scale is
 * lowered until it is. Then every light-to-point vector is below 16384 + the
 * hit-point bound of geom.h (10240) < 32768. A scene whose geometry that
 * leaves under one unit across (a light over 2^14 times farther away than
 * the scene is large) is refused, naming the light: its objects would keep
 * too few bits. fade_distance is kept wide (fade_w), never shifted.
 */
#include "normalize.h"
#include "shape.h"
#include "util.h"

#if SR_FIXED

/* The sums below are taken in 64 bits: each value is at most 16383 (the
 * parser's limit), but a light's centre plus both axes reaches 3 x 16383. */
static int64_t sr_absmax3(sr_vec3 v)
{
    return sr_max(sr_abs(v.x), sr_max(sr_abs(v.y), sr_abs(v.z)));
}

static int64_t sr_max64(int64_t a, int64_t b) { return a > b ? a : b; }

/* Planes are unbounded: a far floor (plane y, -1000 under a small scene)
 * does not set the scale, it only bounds it (SR_FAR_REACH). A sphere around
 * the camera (a sky sphere) does set it: its inside shades itself, and
 * with its surface at 2000 units a hit point's rounding (2000 x 2^-16)
 * would far exceed the shadow tolerance SR_SHADOW_TMIN (self-shadowing
 * speckles); at 16 units it does not. */
static int sr_far_surface(const sr_object *o)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_PLANE: return 1;
    case SR_OBJ_SPHERE:
    case SR_OBJ_BOX:
    case SR_OBJ_DISC:
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE: return 0;
    case SR_OBJ_TRANSFORMED: return 0;
    }
    return 0;
}

/* How far from the origin an object reaches, per coordinate. */
static int64_t sr_object_reach(const sr_object *o)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE: return sr_absmax3(o->g.sphere.centre) + o->g.sphere.radius;
    case SR_OBJ_PLANE: return sr_abs(o->g.plane.dist);
    case SR_OBJ_BOX: return sr_max64(sr_absmax3(o->g.box.lo), sr_absmax3(o->g.box.hi));
    case SR_OBJ_DISC: return sr_absmax3(o->g.disc->centre) + o->g.disc->radius;
    case SR_OBJ_CONE:
        return sr_max64(sr_absmax3(o->g.cone->base) + o->g.cone->r1, sr_absmax3(o->g.cone->cap) + o->g.cone->r2);
    case SR_OBJ_TRIANGLE:
        return sr_max64(sr_absmax3(o->g.tri->v[0]), sr_max64(sr_absmax3(o->g.tri->v[1]), sr_absmax3(o->g.tri->v[2])));
    case SR_OBJ_TRANSFORMED: {   /* its world box (transform.c) */
        sr_vec3 lo, hi;
        sr_object_bounds(o, &lo, &hi);
        return sr_max64(sr_absmax3(lo), sr_absmax3(hi));
    }
    }
    return 0;
}

/* The largest coordinate or length of the scene's geometry but its
 * planes, in Q16.16 units (may exceed 32767). */
static int64_t sr_geometry_extent(const sr_context *ctx)
{
    int64_t e = sr_absmax3(ctx->cam.location);
    int i;
    e = sr_max64(e, ctx->cam.focal_distance);
    e = sr_max64(e, ctx->cam.aperture);
    for (i = 0; i < ctx->nobjects; i++)
        if (!sr_far_surface(&ctx->objects[i]))
            e = sr_max64(e, sr_object_reach(&ctx->objects[i]));
    return e;
}

/* How far the camera and the bounded objects reach: how small the scene
 * is (the focal distance, |direction| = 1 by default, says nothing of it). */
static int64_t sr_placed_extent(const sr_context *ctx)
{
    int64_t e = sr_absmax3(ctx->cam.location);
    int i;
    for (i = 0; i < ctx->nobjects; i++)
        if (!sr_far_surface(&ctx->objects[i]))
            e = sr_max64(e, sr_object_reach(&ctx->objects[i]));
    return e;
}

static int64_t sr_shift64(int64_t x, int k) { return k >= 0 ? x << k : x >> -k; }

/* How far from the origin a light's samples reach, per coordinate: the
 * centre plus each sampled axis's largest component (a sample is at most
 * half an axis from the centre, plus jitter's half spacing, at most another
 * half); twice that with orient, which turns an axis of largest component m
 * and length up to sqrt(3) m. An axis with one sample is not sampled. */
static int64_t sr_light_reach(const sr_light *l)
{
    int64_t a = (l->n1 > 1 ? sr_absmax3(l->axis1) : 0) + (l->n2 > 1 ? sr_absmax3(l->axis2) : 0);
    return sr_absmax3(l->pos) + (l->orient ? 2 * a : a);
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

static sr_status (sr_normalize_error)(sr_error *err, int line, int col, const char *msg)
{
    if (err) {
        sr_strbuf sb;
        err->status = SR_ERR_RANGE;
        err->line = line;
        err->col = col;
        sr_sb_init(&sb, err->msg, sizeof err->msg);
        sr_sb_message(&sb, SR_ERR_RANGE, msg);
    }
    return SR_ERR_RANGE;
}
#define sr_normalize_error(err, line, col, msg) (sr_normalize_error)(err, line, col, SR_MSG(msg))

/* A plain object's geometry times 2^k. */
static sr_status sr_shift_shape(sr_object *o, int k, sr_error *err)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        o->g.sphere.centre = sr_shift3(o->g.sphere.centre, k);
        o->g.sphere.radius = sr_shift(o->g.sphere.radius, k);
        if (o->g.sphere.radius <= 0)
            return sr_normalize_error(err, o->line, 1,
                                      "sphere radius too small to represent at this scene's size (fixed point)");
        break;
    case SR_OBJ_PLANE:
        o->g.plane.dist = sr_shift(o->g.plane.dist, k);
        break;
    case SR_OBJ_BOX:
        o->g.box.lo = sr_shift3(o->g.box.lo, k);
        o->g.box.hi = sr_shift3(o->g.box.hi, k);
        break;
    case SR_OBJ_DISC:    /* a radius rounded to 0 is an empty disc */
        o->g.disc->centre = sr_shift3(o->g.disc->centre, k);
        o->g.disc->radius = sr_shift(o->g.disc->radius, k);
        o->g.disc->hole = sr_shift(o->g.disc->hole, k);
        break;
    case SR_OBJ_CONE:    /* a zero length: sr_shape_prepare refuses it */
        o->g.cone->base = sr_shift3(o->g.cone->base, k);
        o->g.cone->cap = sr_shift3(o->g.cone->cap, k);
        o->g.cone->r1 = sr_shift(o->g.cone->r1, k);
        o->g.cone->r2 = sr_shift(o->g.cone->r2, k);
        break;
    case SR_OBJ_TRIANGLE: {  /* a zero area: sr_shape_prepare refuses it */
        int j;
        for (j = 0; j < 3; j++)
            o->g.tri->v[j] = sr_shift3(o->g.tri->v[j], k);
        break;
    }
    case SR_OBJ_TRANSFORMED: /* sr_normalize_xform */
        break;
    }
    return SR_OK;
}

/* A transformed object (transform.c's range argument): inv times 2^-j so
 * that no row of it sums above 1 in absolute value, fwd times 2^j, the base
 * times 2^(k-j) (the world object stays where it was, then scales by 2^k
 * with the scene), t times 2^k. Refused: |det inv| below 2^-10 after that
 * (a transform too flat to keep the ray's direction), or t past
 * SR_ORIGIN_MAX (object-space values would leave geom.h's range). */
static sr_status sr_normalize_xform(sr_object *o, int k, sr_error *err)
{
    sr_xform *xf = o->g.xf;
    int64_t rowmax = 0, det;
    int a, b, j = 0;
    for (a = 0; a < 3; a++) {
        int64_t s = 0;
        for (b = 0; b < 3; b++)
            s += sr_abs(xf->inv[a][b]);
        rowmax = sr_max64(rowmax, s);
    }
    if (rowmax <= 0)
        return sr_normalize_error(err, o->line, 1, "transform is degenerate (fixed point)");
    while (rowmax > SR_R(1) && j < 24) {
        rowmax = (rowmax + 1) / 2;
        j++;
    }
    while (rowmax * 2 <= SR_R(1) && j > -24) {
        rowmax *= 2;
        j--;
    }
    for (a = 0; a < 3; a++)
        for (b = 0; b < 3; b++) {
            int64_t f = j >= 0 ? (int64_t)xf->fwd[a][b] * ((int64_t)1 << j) : sr_shift(xf->fwd[a][b], j);
            xf->inv[a][b] = sr_shift(xf->inv[a][b], -j);
            if (f > SR_REAL_MAX || f < -SR_REAL_MAX)
                return sr_normalize_error(err, o->line, 1,
                                          "transform too flat for fixed point (a scale ratio above ~1000): use float");
            xf->fwd[a][b] = (sr_real)f;
        }
    {
        /* in raw steps: each minor below 2^34, det below 2^52, in 2^-48 units */
        sr_real (*m)[3] = xf->inv;
        det = (int64_t)m[0][0] * ((int64_t)m[1][1] * m[2][2] - (int64_t)m[1][2] * m[2][1]) -
              (int64_t)m[0][1] * ((int64_t)m[1][0] * m[2][2] - (int64_t)m[1][2] * m[2][0]) +
              (int64_t)m[0][2] * ((int64_t)m[1][0] * m[2][1] - (int64_t)m[1][1] * m[2][0]);
        if (det < ((int64_t)1 << 38) && det > -((int64_t)1 << 38))
            return sr_normalize_error(err, o->line, 1,
                                      "transform too flat for fixed point (a scale ratio above ~1000): use float");
    }
    xf->t = sr_shift3(xf->t, k);
    if (sr_absmax3(xf->t) > SR_ORIGIN_MAX)
        return sr_normalize_error(err, o->line, 1,
                                  "transformed object's origin too far from the scene for fixed point: use float");
    return sr_shift_shape(&xf->base, k - j, err);
}

#define SR_LIGHT_REACH ((int64_t)(SR_FX_SCENE_MAX + 1) << SR_FX_FRAC_BITS)   /* 16384 */
#define SR_FAR_REACH ((int64_t)SR_ORIGIN_MAX)

/* The largest k' <= k with reach * 2^k' <= limit; an error naming the
 * item when the geometry would then be under one unit across. */
static sr_status sr_lower_scale(const sr_context *ctx, int64_t reach, int64_t limit, int *k,
                                int line, int col, const char *msg, sr_error *err)
{
    int kl = *k;
    while (kl > -14 && sr_shift64(reach, kl) > limit)
        kl--;
    if (kl < *k) {
        int64_t g = sr_geometry_extent(ctx);
        if (g > 0 && sr_shift64(g, kl) < SR_R(1))
            return sr_normalize_error(err, line, col, msg);
        *k = kl;
    }
    return SR_OK;
}

sr_status sr_scene_normalize(sr_context *ctx, sr_error *err)
{
    int64_t e = sr_geometry_extent(ctx);
    int k = 0, i;
    /* bring e into [8, 16) (e < 2^16 * 32766 < 2^31: at most 11 halvings) */
    while (e > 0 && e < SR_R(8) && k < 14) {
        e = e * 2;
        k++;
    }
    while (e >= SR_R(16) && k > -14) {
        e = e / 2;
        k--;
    }
    /* then lower the scale until every light and far surface fits */
    for (i = 0; i < ctx->nlights; i++) {
        sr_status st = sr_lower_scale(ctx, sr_light_reach(&ctx->lights[i]), SR_LIGHT_REACH, &k,
                                      ctx->lights[i].line, ctx->lights[i].col,
                                      "light too far from the scene for fixed point (more than "
                                      "16384 times the scene's size): move it closer or use float", err);
        if (st != SR_OK)
            return st;
    }
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        sr_status st = sr_far_surface(o)
            ? sr_lower_scale(ctx, sr_object_reach(o), SR_FAR_REACH, &k, o->line, 1,
                             "plane too far from the scene for fixed point (more than 2048 "
                             "times the scene's size): move it closer or use float", err)
            : SR_OK;
        if (st != SR_OK)
            return st;
    }
    /* A scene under 1/64 unit across (camera and objects): a value the
     * parser rounded there (real.h, sr_real_op_lossy) is off by over 1/2048
     * of itself, a fraction of a pixel at the scene's scale, before any
     * scaling can help, and silhouettes move (the balls at 0.001 were 39 dB
     * from float). Refused where it happened; a tiny scene of exact values
     * (multiples of 2^-16) is not. */
    if (ctx->lossy_line && sr_placed_extent(ctx) < SR_FX_SMALL)
        return sr_normalize_error(err, ctx->lossy_line, ctx->lossy_col,
                                  "value rounded in a scene too small for fixed point (under 1/64 "
                                  "unit across, steps of 1/65536): scale the scene up or use float");
    ctx->scale_log2 = k;
    for (i = 0; i < ctx->nlights; i++) {
        sr_light *l = &ctx->lights[i];
        l->fade_w = (sr_wide)l->fade_distance << (SR_FX_FRAC_BITS + k);
    }
    if (ctx->fog)
        ctx->fog->distance_w = (sr_wide)ctx->fog->distance << (SR_FX_FRAC_BITS + k);
    if (k == 0) {                /* transformed objects are normalized even so */
        for (i = 0; i < ctx->nobjects; i++) {
            sr_object *o = &ctx->objects[i];
            sr_status st = sr_is_transformed(o) ? sr_normalize_xform(o, 0, err) : SR_OK;
            if (st != SR_OK)
                return st;
        }
        return SR_OK;
    }
    ctx->cam.location = sr_shift3(ctx->cam.location, k);
    if (ctx->cam.orthographic) {         /* its right and up are lengths in the scene */
        ctx->cam.right = sr_shift3(ctx->cam.right, k);
        ctx->cam.up = sr_shift3(ctx->cam.up, k);
    }
    ctx->cam.focal_distance = sr_shift(ctx->cam.focal_distance, k);
    ctx->cam.aperture = sr_shift(ctx->cam.aperture, k);
    ctx->cam.lens_radius = sr_shift(ctx->cam.lens_radius, k);
    for (i = 0; i < ctx->nobjects; i++) {
        sr_object *o = &ctx->objects[i];
        sr_status st = sr_is_transformed(o) ? sr_normalize_xform(o, k, err) : sr_shift_shape(o, k, err);
        if (st != SR_OK)
            return st;
    }
    for (i = 0; i < ctx->nlights; i++) {
        sr_light *l = &ctx->lights[i];
        l->pos = sr_shift3(l->pos, k);
        l->axis1 = sr_shift3(l->axis1, k);
        l->axis2 = sr_shift3(l->axis2, k);
    }
    return SR_OK;
}

#else

sr_status sr_scene_normalize(sr_context *ctx, sr_error *err)
{
    int i;
    ctx->scale_log2 = 0;
    for (i = 0; i < ctx->nlights; i++)
        ctx->lights[i].fade_w = ctx->lights[i].fade_distance;
    if (ctx->fog)
        ctx->fog->distance_w = ctx->fog->distance;
    (void)err;
    return SR_OK;
}

#endif
