/* fuzz_parse.c - libFuzzer target: any bytes as a scene. sr_create must
 * return a status (never crash, never read or write out of bounds), and a
 * scene that loads must render a few rows. Built by `make fuzz` with clang
 * -fsanitize=fuzzer,address,undefined; seeded with the bundled scenes. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "scanray/scanray.h"

#define SR_FUZZ_BLOCK (4u << 20)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static uint64_t block[SR_FUZZ_BLOCK / 8];
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    sr_status st;
    cfg.width = 8;               /* one row of 8 pixels below */
    cfg.height = 2;
    cfg.gamma_milli = 0;
    st = sr_create(&ctx, block, sizeof block, &cfg, (const char *)data, size, "fuzz.pov", &err);
    if (st == SR_OK) {
        uint8_t row[8 * 3];
        sr_plan plan;
        sr_get_plan(ctx, &plan);
        if (plan.blur_samples > 64)   /* valid but slow: the parse was the point */
            return 0;
        sr_worker *w = malloc(sizeof *w);
        int y;
        if (!w)
            return 0;
        sr_worker_init(w);
        for (y = 0; y < cfg.height; y++)
            if (sr_render_line(ctx, w, y, row) != SR_OK)
                abort();
        free(w);
    } else if (err.status != st || err.msg[0] == '\0') {
        abort();   /* every failure must explain itself */
    }
    return 0;
}
