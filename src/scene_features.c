/* scene_features.c - the feature switches a loaded scene calls for (sr_plan's
 * features): what a firmware that loads its compiled form must keep. */
#include "scene_features.h"
#include "geom.h"

unsigned sr_scene_features(const sr_context *ctx)
{
    unsigned f = 0;
    int i, bounded = 0;
    /* as the blob loader refuses them (scene_blob_read.c): the light's
     * area flag as written, focal blur only with more than one sample */
    for (i = 0; i < ctx->nlights; i++)
        if (ctx->lights[i].area)
            f |= SR_FEATURE_AREA_LIGHTS;
    if (ctx->cam.aperture > 0 && ctx->cam.blur_samples > 1)
        f |= SR_FEATURE_DOF;
    for (i = 0; i < ctx->nmaterials; i++) {
        if (sr_rgb_maxc(ctx->materials[i].finish.reflection) > 0)
            f |= SR_FEATURE_REFLECTION;
        if (ctx->materials[i].pattern)
            f |= SR_FEATURE_PATTERNS;
    }
    if (ctx->sky)
        f |= SR_FEATURE_PATTERNS;
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        if (sr_object_bounded(o))
            bounded++;
        if (sr_is_transformed(o))
            f |= SR_FEATURE_TRANSFORMS;
        switch (sr_object_shape(o)) {
        case SR_OBJ_DISC:
        case SR_OBJ_CONE:
            f |= SR_FEATURE_SHAPES;
            break;
        case SR_OBJ_TRIANGLE:
            f |= SR_FEATURE_TRIANGLES;
            break;
        case SR_OBJ_SPHERE:
        case SR_OBJ_PLANE:
        case SR_OBJ_BOX:
        case SR_OBJ_TRANSFORMED:
            break;
        }
    }
    if (bounded >= SR_BVH_MIN_OBJECTS)      /* as sr_scene_prepare builds one */
        f |= SR_FEATURE_BVH;
    return f;
}
