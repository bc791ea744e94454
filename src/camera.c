/* camera.c - POV-Ray's perspective camera and its focal blur.
 *
 * Image point (px, py) maps to x0 = px/W - 1/2, y0 = 1/2 - py/H and the
 * (unnormalised) direction D + x0 R + y0 U. The focal surface is the plane
 * perpendicular to the view axis at the focal distance; the lens is a disc
 * of diameter aperture/2 in the right/up plane (POV-Ray's measure).
 */
#include "camera.h"
#include "sample.h"
#include "util.h"
#include "warn.h"

/* ---- the basis, from the parser's record of the items ------------------ */

static sr_status (sr_camera_fail)(const sr_context *ctx, sr_error *err, sr_status st, int line, int col,
                                const char *msg)
{
    if (err) {
        sr_strbuf sb;
        err->status = st;
        err->file = ctx->file;
        err->line = line;
        err->col = col;
        sr_sb_init(&sb, err->msg, sizeof err->msg);
        sr_sb_message(&sb, st, msg);
    }
    return st;
}
#define sr_camera_fail(ctx, err, st, line, col, msg) (sr_camera_fail)(ctx, err, st, line, col, SR_MSG(msg))

#define SR_CAM_TRY(expr) do { sr_status st_ = (expr); if (st_ != SR_OK) return st_; } while (0)

static void sr_camera_defaults(sr_cam_basis *b)
{
    b->location = sr_v3(0, 0, 0);
    b->direction = sr_v3(0, 0, SR_R(1));
    b->up = sr_v3(0, SR_R(1), 0);
    b->right = sr_v3(SR_R(1.33), 0, 0);     /* exactly 1.33, as POV-Ray */
    b->sky = sr_v3(0, SR_R(1), 0);
}

static sr_status sr_camera_nonzero(const sr_context *ctx, sr_error *err, const sr_cam_basis *b,
                                   int line, int col)
{
    if (!(sr_v3_len(b->right) > 0) || !(sr_v3_len(b->direction) > 0) || !(sr_v3_len(b->up) > 0))
        return sr_camera_fail(ctx, err, SR_ERR_RANGE, line, col,
                              "camera right, up and direction must not be zero");
    return SR_OK;
}

/* angle a (> 0): |direction| = |right| / tan(a/2) / 2 */
static sr_status sr_camera_angle(const sr_context *ctx, sr_error *err, sr_cam_basis *b, sr_real angle,
                                 int line, int col)
{
    sr_real half = sr_div(sr_mul(angle, SR_PI), SR_R(360));
    sr_real t = sr_div(sr_sin(half), sr_cos(half));
    SR_CAM_TRY(sr_camera_nonzero(ctx, err, b, line, col));
    b->direction = sr_v3_scale(sr_v3_norm(b->direction), sr_sdiv(sr_v3_len(b->right), t) / 2);
    return SR_OK;
}

/* look_at: keep |D|, |U|, |R| and the handedness of (U x D).R (POV-Ray
 * counts 0 as left-handed); D^ = norm(look_at - location), R^ = norm(sky x D^),
 * U^ = D^ x R^. With sky along the view (a camera looking straight down
 * with the default sky), POV-Ray warns and keeps the right vector's
 * direction instead of sky x D^: the image then equals `sky z` for the
 * default right. */
static sr_status sr_camera_look_at(const sr_context *ctx, sr_error *err, sr_cam_basis *b, sr_vec3 look_at,
                                   int line, int col)
{
    sr_vec3 dh, rh, uh, v;
    sr_real lr, ld, lu, h;
    SR_CAM_TRY(sr_camera_nonzero(ctx, err, b, line, col));
    lr = sr_v3_len(b->right);
    ld = sr_v3_len(b->direction);
    lu = sr_v3_len(b->up);
    h = sr_v3_dot(sr_v3_cross(b->up, b->direction), b->right) > 0 ? SR_R(1) : SR_R(-1);
    v = sr_v3_sub(look_at, b->location);
    if (!(sr_v3_len(v) > 0))
        return sr_camera_fail(ctx, err, SR_ERR_RANGE, line, col, "camera look_at equals its location");
    dh = sr_v3_norm(v);
    rh = sr_v3_cross(b->sky, dh);
    if (!(sr_v3_len(rh) > sr_mul(SR_R(1e-6), sr_v3_len(b->sky)))) {
        sr_warn(ctx, line, col, "camera location to look_at direction and sky direction should be "
                                "different: using the default/supplied right vector instead");
        rh = b->right;
        if (!(sr_v3_len(sr_v3_cross(sr_v3_norm(rh), dh)) > SR_R(1e-6)))
            return sr_camera_fail(ctx, err, SR_ERR_RANGE, line, col,
                                  "camera sky and right are both parallel to the view direction (set sky)");
    }
    rh = sr_v3_norm(rh);
    uh = sr_v3_cross(dh, rh);
    b->direction = sr_v3_scale(dh, ld);
    b->right = sr_v3_scale(rh, sr_mul(h, lr));
    b->up = sr_v3_scale(uh, lu);
    return SR_OK;
}

/* |cos| of the angle between a and b above 1e-3: POV-Ray warns (it tests
 * the dot products against 1e-10 in double; a relative bound suits both
 * maths here and only leaves out skews below 0.06 degrees). */
static int sr_skewed(sr_vec3 a, sr_vec3 b)
{
    return sr_abs(sr_v3_dot(sr_v3_norm(a), sr_v3_norm(b))) > SR_R(1e-3);
}

void sr_camera_items_begin(sr_camera_items *c, int legacy, int line, int col)
{
    c->legacy = legacy;
    c->orthographic = 0;
    c->line = line;
    c->col = col;
    sr_camera_defaults(&c->legacy_basis);
    c->legacy_focal_distance = -1;
    c->confidence = SR_R(0.9);       /* POV-Ray's defaults for the blur's stop */
    c->variance = SR_R(0.0001);
    c->blur_min = 0;
}

sr_status sr_camera_apply(const sr_context *ctx, sr_camera_items *c, sr_cam_item item, sr_vec3 v,
                          sr_real angle, int line, int col, sr_error *err)
{
    sr_cam_basis *b = &c->legacy_basis;
    switch (item) {
    case SR_CAM_LOCATION: b->location = v; break;
    case SR_CAM_LOOK_AT: return sr_camera_look_at(ctx, err, b, v, line, col);
    case SR_CAM_RIGHT: b->right = v; break;
    case SR_CAM_UP: b->up = v; break;
    case SR_CAM_SKY: b->sky = v; break;
    case SR_CAM_DIRECTION: b->direction = v; break;
    case SR_CAM_FOCAL_POINT: c->legacy_focal_distance = sr_v3_len(sr_v3_sub(v, b->location)); break;
    case SR_CAM_ANGLE: return sr_camera_angle(ctx, err, b, angle, line, col);
    }
    return SR_OK;
}

/* From 3.5 on POV-Ray applies camera items in a fixed order, whatever the
 * file's: right, direction, angle, up, sky, location, look_at. Below 3.5
 * they were applied as read (sr_camera_apply). */
void sr_camera_derive(sr_camera *cam)
{
    cam->dir_unit = sr_v3_norm(cam->direction);
    cam->right_unit = sr_v3_norm(cam->right);
    cam->up_unit = sr_v3_norm(cam->up);
    cam->lens_radius = sr_div(cam->aperture, SR_R(4));
}

sr_status sr_camera_build(sr_context *ctx, const sr_camera_items *c, sr_error *err)
{
    sr_camera *cam = &ctx->cam;
    sr_cam_basis b;
    sr_real ld;
    if (c->legacy) {
        b = c->legacy_basis;
    } else {
        sr_camera_defaults(&b);
        if (c->has_right) b.right = c->right;
        if (c->has_direction) b.direction = c->direction;
        if (c->has_up) b.up = c->up;
        if (c->has_sky) b.sky = c->sky;
        if (c->has_location) b.location = c->location;
        if (c->has_angle)
            SR_CAM_TRY(sr_camera_angle(ctx, err, &b, c->angle, c->line, c->col));
        if (c->has_look_at)
            SR_CAM_TRY(sr_camera_look_at(ctx, err, &b, c->look_at, c->line, c->col));
    }
    SR_CAM_TRY(sr_camera_nonzero(ctx, err, &b, c->line, c->col));
    if (c->orthographic && c->has_angle)
        return sr_camera_fail(ctx, err, SR_ERR_UNSUPPORTED, c->line, c->col,
                              "angle with an orthographic camera is not supported (give its size with "
                              "right and up)");
    if (c->orthographic && c->aperture > 0 && c->blur_samples > 1)
        return sr_camera_fail(ctx, err, SR_ERR_UNSUPPORTED, c->line, c->col,
                              "focal blur with an orthographic camera is not supported");
    if (sr_skewed(b.right, b.up) || sr_skewed(b.right, b.direction) || sr_skewed(b.up, b.direction))
        sr_warn(ctx, c->line, c->col,
                "camera vectors are not perpendicular (making look_at the last statement may help)");
    ld = sr_v3_len(b.direction);
    cam->location = b.location;
    cam->direction = b.direction;
    cam->right = b.right;
    cam->up = b.up;
    cam->aperture = c->aperture;
    cam->orthographic = c->orthographic;
    cam->line = c->line;
    cam->col = c->col;
    sr_camera_derive(cam);
    cam->blur_samples = c->blur_samples;
    cam->blur_min = c->blur_min;
    cam->line = c->line;
    cam->col = c->col;
    cam->confidence = c->confidence;
    cam->variance = c->variance;
    if (c->legacy)
        cam->focal_distance = c->legacy_focal_distance >= 0 ? c->legacy_focal_distance : ld;
    else
        cam->focal_distance = c->has_focal_point ? sr_v3_len(sr_v3_sub(c->focal_point, b.location)) : ld;
    if (cam->aperture > 0 && cam->blur_samples > 1) {
#if !SR_ENABLE_DOF
        return sr_camera_fail(ctx, err, SR_ERR_UNSUPPORTED, c->line, c->col,
                              "focal blur was compiled out (SR_ENABLE_DOF=0)");
#endif
        if (!(cam->focal_distance > SR_R(1e-4)))
            return sr_camera_fail(ctx, err, SR_ERR_RANGE, c->line, c->col,
                                  "camera focal_point is at the camera location");
    }
    return SR_OK;
}

/* ---- primary rays ------------------------------------------------------ */

/* sr_div(a, sr_from_int(n)) for 1 <= n <= 16384 (an image size). In fixed
 * point the 16 zero fraction bits of n drop out of sr_fx_div, which leaves
 * one 32-bit division of |a| by n rounded to nearest, ties away from zero:
 * that is done here directly, the same bits without the 64-bit detour. */
static sr_real sr_div_by_size(sr_real a, int32_t n)
{
#if SR_FIXED
    uint32_t m = a < 0 ? 0u - (uint32_t)a : (uint32_t)a, d = (uint32_t)n, q, r;
    q = m / d;
    r = m - q * d;
    q += r >= d - r;                  /* 2r >= d, without overflow */
    return a < 0 ? (sr_real)(0u - q) : (sr_real)q;   /* -2^31 stays itself */
#else
    return sr_div(a, sr_from_int(n));
#endif
}

sr_vec3 sr_camera_row(const sr_camera *cam, const sr_config *cfg, sr_real py)
{
    sr_real y0 = SR_R(0.5) - sr_div_by_size(py, cfg->height);
    return sr_v3_scale(cam->up, y0);
}

/* direction + (right x0 + up y0), with up y0 = row */
static sr_vec3 sr_pinhole_dir_row(const sr_camera *cam, const sr_config *cfg, sr_vec3 row, sr_real px)
{
    sr_real x0 = sr_div_by_size(px, cfg->width) - SR_R(0.5);
    return sr_v3_add(cam->direction, sr_v3_add(sr_v3_scale(cam->right, x0), row));
}

static sr_vec3 sr_pinhole_dir(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py)
{
    return sr_pinhole_dir_row(cam, cfg, sr_camera_row(cam, cfg, py), px);
}

void sr_camera_ray_row(const sr_camera *cam, const sr_config *cfg, sr_vec3 row, sr_real px, sr_ray *r)
{
    if (cam->orthographic) {
        /* POV-Ray's orthographic camera: every ray along the direction,
         * from the image-plane point location + x0 right + y0 up, so the
         * image is |right| by |up| scene units */
        sr_real x0 = sr_div_by_size(px, cfg->width) - SR_R(0.5);
        r->o = sr_v3_add(cam->location, sr_v3_add(sr_v3_scale(cam->right, x0), row));
        r->d = cam->dir_unit;
        return;
    }
    r->o = cam->location;        /* 1/d: sr_trace, where the scene needs it */
    r->d = sr_v3_norm(sr_pinhole_dir_row(cam, cfg, row, px));
}

void sr_camera_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py, sr_ray *r)
{
    sr_camera_ray_row(cam, cfg, sr_camera_row(cam, cfg, py), px, r);
}

void sr_camera_lens_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py,
                        sr_real lu, sr_real lv, sr_ray *r)
{
    sr_vec3 d = sr_pinhole_dir(cam, cfg, px, py);
    /* pinhole ray meets the focal plane where its depth along the axis is
     * the focal distance */
    sr_real along = sr_v3_dot(d, cam->dir_unit);
    sr_vec3 focus = sr_v3_madd(cam->location, d, sr_div(cam->focal_distance, along));
    sr_vec3 origin;
    sr_square_to_disc(&lu, &lv);      /* lu, lv now in the disc of radius 1/2 */
    origin = sr_v3_add(cam->location,
                       sr_v3_add(sr_v3_scale(cam->right_unit, sr_mul(lu, cam->aperture / 2)),
                                 sr_v3_scale(cam->up_unit, sr_mul(lv, cam->aperture / 2))));
    r->o = origin;
    r->d = sr_v3_norm(sr_v3_sub(focus, origin));
}
