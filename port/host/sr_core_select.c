/* sr_core_select.c - float or fixed core, chosen at run time. */
#include "sr_core_select.h"

static const sr_core sr_core_float = {
    "float", sr_create, sr_render_line, sr_memory_used, sr_get_plan
};

#ifdef SR_HAVE_FIXED_CORE
#include "sr_fixed_api.h"
static const sr_core sr_core_fixed = {
    "fixed", sr_fx_create, sr_fx_render_line, sr_fx_memory_used, sr_fx_get_plan
};
#endif

const sr_core *sr_core_select(int fixed)
{
    if (!fixed)
        return &sr_core_float;
#ifdef SR_HAVE_FIXED_CORE
    return &sr_core_fixed;
#else
    return 0;
#endif
}
