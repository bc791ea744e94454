/* sr_core_select.c - float or fixed core, chosen at run time. */
#include "sr_core_select.h"
#include "sr_fixed_api.h"

static const sr_core sr_core_float = {
    "float", sr_create, sr_worker_init_checked, sr_render_line, sr_memory_used, sr_get_plan
};

static const sr_core sr_core_fixed = {
    "fixed", sr_fx_create, sr_fx_worker_init_checked, sr_fx_render_line, sr_fx_memory_used,
    sr_fx_get_plan
};

const sr_core *sr_core_select(int fixed)
{
    return fixed ? &sr_core_fixed : &sr_core_float;
}
