/* scene_features.h - which compile-time features (sr_config.h) a scene uses. */
#ifndef SR_SCENE_FEATURES_H
#define SR_SCENE_FEATURES_H

#include "scene.h"

/* The SR_FEATURE_* bits (scanray.h) of the scene in ctx as loaded (parsed
 * or read from a blob), before sr_scene_prepare changes it: the same rules
 * by which a core built without a feature refuses the scene. */
unsigned sr_scene_features(const sr_context *ctx);

#endif
