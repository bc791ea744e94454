/* sr_core_select.c - float or fixed core, chosen at run time. A scene
 * file that starts with a compiled scene's magic is loaded as one. */
#include "sr_core_select.h"
#include "sr_fixed_api.h"

static sr_status sr_create_any(sr_context **out, void *mem, size_t mem_size, const sr_config *cfg,
                               const char *text, size_t len, const char *file, sr_error *err)
{
    if (sr_blob_probe(text, len))
        return sr_create_from_blob(out, mem, mem_size, cfg, text, len, file, err);
    return sr_create(out, mem, mem_size, cfg, text, len, file, err);
}

static sr_status sr_fx_create_any(sr_context **out, void *mem, size_t mem_size, const sr_config *cfg,
                                  const char *text, size_t len, const char *file, sr_error *err)
{
    if (sr_blob_probe(text, len))
        return sr_fx_create_from_blob(out, mem, mem_size, cfg, text, len, file, err);
    return sr_fx_create(out, mem, mem_size, cfg, text, len, file, err);
}

static const sr_core sr_core_float = {
    "float", sr_create_any, sr_worker_init_checked, sr_render_line, sr_memory_used, sr_get_plan,
    sr_compile
};

static const sr_core sr_core_fixed = {
    "fixed", sr_fx_create_any, sr_fx_worker_init_checked, sr_fx_render_line, sr_fx_memory_used,
    sr_fx_get_plan, sr_fx_compile
};

const sr_core *sr_core_select(int fixed)
{
    return fixed ? &sr_core_fixed : &sr_core_float;
}
