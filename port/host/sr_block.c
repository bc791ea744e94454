/* sr_block.c - the core's one memory block, sized by the host.
 *
 * With --mem the block is exactly that size. Without it the host grows
 * it: a first try of 1 MiB + 4 x the scene size, doubled on SR_ERR_NOMEM up
 * to 16 MiB + 64 x the scene size (the old fixed default, now a ceiling).
 * Dense scenes need about 25 bytes per scene byte (65,535 spheres, 18 MB),
 * comments and blanks none. The block is never more than twice what the
 * scene needs (or the first try), a 50 MB scene of comments asks for
 * about 200 MB instead of 3.2 GB, a failed try costs at most one parse,
 * and the core still never allocates: each try is a fresh block and a
 * fresh sr_create (the pixels never depend on the block's size).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sr_cli.h"

#define SR_BLOCK_START (1u << 20)          /* first try: 1 MiB ... */
#define SR_BLOCK_PER_BYTE 4u               /* ... + 4 bytes per scene byte */
#define SR_BLOCK_CAP_BASE (16u << 20)      /* the most: 16 MiB ... */
#define SR_BLOCK_CAP_PER_BYTE 64u          /* ... + 64 bytes per scene byte */

/* base + len * per, saturating at SIZE_MAX (a 32-bit size_t overflows at
 * 64 x 64 MiB). */
static size_t sr_base_plus(size_t base, size_t len, size_t per)
{
    if (len > (SIZE_MAX - base) / per)
        return SIZE_MAX;
    return base + len * per;
}

static sr_status sr_try_block(const sr_core *core, sr_context **ctx, void **block, size_t size,
                              const sr_config *cfg, const char *text, size_t len,
                              const char *file, sr_error *err, int *no_block)
{
    *block = malloc(size);
    *no_block = !*block;
    if (!*block) {
        memset(err, 0, sizeof *err);
        snprintf(err->msg, sizeof err->msg, "cannot allocate a %zu-byte memory block "
                 "(--mem BYTES sets its size)", size);
        return SR_ERR_NOMEM;
    }
    return core->create(ctx, *block, size, cfg, text, len, file, err);
}

sr_status sr_create_in_block(const sr_core *core, sr_context **ctx, void **block,
                             size_t size, const sr_config *cfg, const char *text, size_t len,
                             const char *file, sr_error *err, size_t *block_size)
{
    size_t cap;
    sr_status st;
    int no_block;
    *block = NULL;
    *ctx = NULL;
    if (size) {
        *block_size = size;
        st = sr_try_block(core, ctx, block, size, cfg, text, len, file, err, &no_block);
        if (st != SR_OK) {
            free(*block);
            *block = NULL;
        }
        return st;
    }
    cap = sr_base_plus(SR_BLOCK_CAP_BASE, len, SR_BLOCK_CAP_PER_BYTE);
    size = sr_base_plus(SR_BLOCK_START, len, SR_BLOCK_PER_BYTE);
    for (;;) {
        if (size > cap)
            size = cap;
        *block_size = size;
        st = sr_try_block(core, ctx, block, size, cfg, text, len, file, err, &no_block);
        if (st == SR_OK)
            return st;
        free(*block);
        *block = NULL;
        if (st != SR_ERR_NOMEM || size == cap || no_block)
            break;
        size = size > cap / 2 ? cap : size * 2;
    }
    if (st == SR_ERR_NOMEM && size == cap && !no_block) {
        memset(err, 0, sizeof *err);
        snprintf(err->msg, sizeof err->msg, "needs more than the automatic %zu-byte "
                 "block (16 MiB + 64 x its size): use --mem BYTES", cap);
    }
    return st;
}
