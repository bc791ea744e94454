/* camera.h - primary rays: pinhole and thin lens. */
#ifndef SR_CAMERA_H
#define SR_CAMERA_H

#include "geom.h"

/* ---- the camera's items as the parser records them -------------------- */

/* The items, in the parser's numbering (vector items first). */
typedef enum sr_cam_item {
    SR_CAM_LOCATION, SR_CAM_LOOK_AT, SR_CAM_RIGHT, SR_CAM_UP, SR_CAM_SKY,
    SR_CAM_DIRECTION, SR_CAM_FOCAL_POINT, SR_CAM_ANGLE
} sr_cam_item;

/* The camera's vectors while they are built. */
typedef struct sr_cam_basis {
    sr_vec3 location, direction, up, right, sky;
} sr_cam_basis;

/* What the parser records of a camera block. From 3.5 on the items are
 * applied in POV-Ray's fixed order whatever the file's (sr_camera_build):
 * each one's last value is kept. Below 3.5 POV-Ray applies them as it reads
 * them: sr_camera_apply, into legacy_basis. */
typedef struct sr_camera_items {
    int has_location, has_look_at, has_right, has_up, has_sky, has_direction, has_angle;
    int has_focal_point;
    sr_vec3 location, look_at, right, up, sky, direction, focal_point;
    sr_real angle, aperture, confidence, variance;
    int blur_samples, blur_min;   /* blur_samples [min,] max */
    int line, col;           /* of the camera keyword; 0, 0 without a camera */
    int legacy;
    int orthographic;        /* the camera type given first: orthographic */
    sr_cam_basis legacy_basis;
    sr_real legacy_focal_distance;   /* -1: none given */
} sr_camera_items;

/* A camera block begins: legacy (below 3.5) or not. */
void sr_camera_items_begin(sr_camera_items *c, int legacy, int line, int col);

/* Below 3.5: item (v for a vector item, angle > 0 for SR_CAM_ANGLE) at
 * line:col applied at once, with POV-Ray's warnings and errors there. */
sr_status sr_camera_apply(const sr_context *ctx, sr_camera_items *c, sr_cam_item item, sr_vec3 v,
                          sr_real angle, int line, int col, sr_error *err);

/* The camera basis from the items at the end of the parse (POV-Ray's
 * defaults, then its fixed order or the legacy basis), with its warnings
 * and errors at the camera's line:col; fills ctx->cam. */
sr_status sr_camera_build(sr_context *ctx, const sr_camera_items *items, sr_error *err);

/* The unit vectors and the lens radius from location, direction, right,
 * up and aperture (the parse and a compiled scene's load share it). */
void sr_camera_derive(sr_camera *cam);

/* The pinhole ray through image point (px, py) in pixels: px in [0, W),
 * py in [0, H), y down. Pixel (x, y)'s centre is (x + 1/2, y + 1/2).
 * Both set the ray's o and d only: sr_trace adds 1/d where the scene reads it. */
void sr_camera_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py, sr_ray *r);
/* The same ray in two steps, for a scanline: sr_camera_row once per row
 * (the part of the direction that depends on py only), then
 * sr_camera_ray_row per pixel gives sr_camera_ray's ray to the bit. */
sr_vec3 sr_camera_row(const sr_camera *cam, const sr_config *cfg, sr_real py);
void sr_camera_ray_row(const sr_camera *cam, const sr_config *cfg, sr_vec3 row, sr_real px, sr_ray *r);

/* The thin-lens ray for image point (px, py) through lens point (lu, lv) in
 * [-1/2, 1/2]^2 (mapped onto the lens disc): aimed from the lens point at
 * where the pinhole ray meets the focal plane, so every lens ray of one
 * image point meets there. */
void sr_camera_lens_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py,
                        sr_real lu, sr_real lv, sr_ray *r);

#endif
