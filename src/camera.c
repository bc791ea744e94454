/* camera.c - POV-Ray's perspective camera and its focal blur.
 *
 * Image point (px, py) maps to x0 = px/W - 1/2, y0 = 1/2 - py/H and the
 * (unnormalised) direction D + x0 R + y0 U. The focal surface is the plane
 * perpendicular to the view axis at the focal distance; the lens is a disc
 * of diameter aperture/2 in the right/up plane (POV-Ray's measure).
 */
#include "camera.h"
#include "sample.h"

static sr_vec3 sr_pinhole_dir(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py)
{
    sr_real x0 = sr_div(px, sr_from_int(cfg->width)) - SR_R(0.5);
    sr_real y0 = SR_R(0.5) - sr_div(py, sr_from_int(cfg->height));
    return sr_v3_add(cam->direction, sr_v3_add(sr_v3_scale(cam->right, x0), sr_v3_scale(cam->up, y0)));
}

void sr_camera_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py, sr_ray *r)
{
    sr_ray_init(r, cam->location, sr_v3_norm(sr_pinhole_dir(cam, cfg, px, py)));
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
    sr_ray_init(r, origin, sr_v3_norm(sr_v3_sub(focus, origin)));
}
