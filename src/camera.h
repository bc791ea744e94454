/* camera.h - primary rays: pinhole and thin lens. */
#ifndef SR_CAMERA_H
#define SR_CAMERA_H

#include "geom.h"

/* The pinhole ray through image point (px, py) in pixels: px in [0, W),
 * py in [0, H), y down. Pixel (x, y)'s centre is (x + 1/2, y + 1/2). */
void sr_camera_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py, sr_ray *r);

/* The thin-lens ray for image point (px, py) through lens point (lu, lv) in
 * [-1/2, 1/2]^2 (mapped onto the lens disc): aimed from the lens point at
 * where the pinhole ray meets the focal plane, so every lens ray of one
 * image point meets there. */
void sr_camera_lens_ray(const sr_camera *cam, const sr_config *cfg, sr_real px, sr_real py,
                        sr_real lu, sr_real lv, sr_ray *r);

#endif
