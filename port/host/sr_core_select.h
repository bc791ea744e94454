/* sr_core_select.h - the CLI links the float core and, when built, the
 * fixed-point core (the same sources compiled with SR_FIXED=1, their
 * symbols renamed sr_fx_*); --math picks one at run time. */
#ifndef SR_CORE_SELECT_H
#define SR_CORE_SELECT_H

#include "scanray/scanray.h"

typedef struct sr_core {
    const char *name;     /* "float" or "fixed" */
    /* sr_create, or sr_create_from_blob when the input is a compiled scene */
    sr_status (*create)(sr_context **out, void *mem, size_t mem_size, const sr_config *cfg,
                        const char *text, size_t len, const char *file, sr_error *err);
    /* sr_worker_init's checked form: call it with sizeof(sr_worker), SR_WORKER_LAYOUT */
    sr_status (*worker_init)(sr_worker *w, size_t size, uint32_t layout);
    sr_status (*render_line)(const sr_context *ctx, sr_worker *w, int y, uint8_t *rgb);
    size_t (*memory_used)(const sr_context *ctx);
    void (*get_plan)(const sr_context *ctx, sr_plan *plan);
    /* sr_compile of this core's math */
    sr_status (*compile)(void *mem, size_t mem_size, const sr_config *cfg, const char *text, size_t len,
                         const char *file, const void *prev, size_t prev_len,
                         const unsigned char **blob, size_t *blob_len, sr_error *err);
} sr_core;

const sr_core *sr_core_select(int fixed);

#endif
