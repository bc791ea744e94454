/* fixed_range.h - fixed point: prove at load that the colours fit. */
#ifndef SR_FIXED_RANGE_H
#define SR_FIXED_RANGE_H

#include "scene.h"

/* Fixed point: bound every colour quantity of the render (light colour x
 * fade, finish terms, the shading sum, the reflection chain) from the
 * scene's values; SR_ERR_RANGE with the culprit's line:col in err when a
 * bound reaches SR_COLOUR_LIMIT. Float: SR_OK. Call after the lights and
 * materials are prepared. */
sr_status sr_check_colour_range(const sr_context *ctx, sr_error *err);

/* Fixed point: with focal blur, the lens rays aim at where each pinhole
 * ray meets the focal plane, location + d x focal_distance / (d . axis)
 * (camera.c). Bound it from the camera's vectors (after normalize.c's
 * scale); SR_ERR_RANGE at the camera when it can leave the scene range
 * (right or up very wide against direction, or a pinhole ray nearly
 * parallel to the focal plane). Float: SR_OK. */
sr_status sr_check_camera_range(const sr_context *ctx, sr_error *err);

#endif
