/* plan.h - the frame's work known at load: worst case, cap and budgets. */
#ifndef SR_PLAN_H
#define SR_PLAN_H

#include "scene.h"

/* Reduce area-light grids, blur samples and reflection depth until the
 * worst case fits cfg.budget_rays / cfg.budget_cycles (no-op without a
 * budget). Runs in sr_scene_prepare after the objects and before the
 * lights and the blur constants are prepared (they read the new values).
 * SR_ERR_LIMIT when even the least settings do not fit. */
sr_status sr_plan_budget(sr_context *ctx, sr_error *err);

/* Fill the plan's worst-case fields from the settings the frame renders
 * with, and refuse (SR_ERR_LIMIT, at the knob that costs most) a frame
 * beyond cfg.max_rays. */
sr_status sr_plan_worst_case(sr_context *ctx, sr_error *err);

#endif
