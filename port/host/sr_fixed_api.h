/* sr_fixed_api.h - the public entry points of the fixed-point core as the
 * host CLI sees them: the Makefile renames the fixed build's sr_* symbols
 * to sr_fx_*, so both cores link into one program. The types are the
 * public ones (no sr_real crosses this interface). */
#ifndef SR_FIXED_API_H
#define SR_FIXED_API_H

#include "scanray/scanray.h"

sr_status sr_fx_create(sr_context **out, void *mem, size_t mem_size,
                       const sr_config *cfg, const char *text, size_t len,
                       const char *file, sr_error *err);
size_t sr_fx_memory_used(const sr_context *ctx);
sr_status sr_fx_worker_init_checked(sr_worker *w, size_t size, uint32_t layout);
sr_status sr_fx_render_line(const sr_context *ctx, sr_worker *w, int y, uint8_t *rgb);
void sr_fx_get_plan(const sr_context *ctx, sr_plan *plan);
sr_status sr_fx_create_from_blob(sr_context **out, void *mem, size_t mem_size,
                                 const sr_config *cfg, const void *blob, size_t len,
                                 const char *file, sr_error *err);
sr_status sr_fx_compile(void *mem, size_t mem_size, const sr_config *cfg,
                        const char *text, size_t len, const char *file,
                        const void *prev, size_t prev_len,
                        const unsigned char **blob, size_t *blob_len, sr_error *err);

#endif
