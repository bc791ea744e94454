/* fuzz_blob.c - libFuzzer target: any bytes as a compiled scene.
 * sr_create_from_blob must return a status (never crash, never read or
 * write out of bounds), and a blob that loads must render a few rows. Each
 * input is tried twice: as it is (the header and CRC-32 checks), and with
 * its length and CRC made good, so mutations reach the field checks behind
 * them. Built by `make fuzz` with clang -fsanitize=fuzzer,address,undefined
 * for each math; seeded with the bundled scenes compiled by scanray. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scanray/scanray.h"

#define SR_FUZZ_BLOCK (4u << 20)
#define SR_FUZZ_MAX (64u << 10)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static uint32_t sr_fuzz_crc(const uint8_t *p, size_t n, uint32_t crc)
{
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        crc ^= p[i];
        for (k = 0; k < 8; k++)
            crc = crc & 1u ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return crc;
}

static void sr_fuzz_load(const uint8_t *data, size_t size)
{
    static uint64_t block[SR_FUZZ_BLOCK / 8];
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    sr_status st;
    cfg.width = 8;               /* one row of 8 pixels below */
    cfg.height = 2;
    st = sr_create_from_blob(&ctx, block, sizeof block, &cfg, data, size, "fuzz.srb", &err);
    if (st == SR_OK) {
        uint8_t row[8 * 3];
        sr_plan plan;
        sr_worker *w;
        int y;
        sr_get_plan(ctx, &plan);
        if (plan.blur_samples > 64)   /* valid but slow: the load was the point */
            return;
        if (!(w = malloc(sizeof *w)))
            return;
        sr_worker_init(w);
        for (y = 0; y < cfg.height; y++)
            if (sr_render_line(ctx, w, y, row) != SR_OK)
                abort();
        free(w);
    } else if (err.status != st || err.msg[0] == '\0' || ctx) {
        abort();   /* every failure must explain itself, and leave no context */
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static uint8_t fixed[SR_FUZZ_MAX];
    uint32_t crc;
    sr_fuzz_load(data, size);
    if (size < 16 || size > sizeof fixed)
        return 0;
    memcpy(fixed, data, size);
    fixed[8] = (uint8_t)size;
    fixed[9] = (uint8_t)(size >> 8);
    fixed[10] = (uint8_t)(size >> 16);
    fixed[11] = (uint8_t)(size >> 24);
    crc = ~sr_fuzz_crc(fixed + 16, size - 16, sr_fuzz_crc(fixed, 12, 0xFFFFFFFFu));
    fixed[12] = (uint8_t)crc;
    fixed[13] = (uint8_t)(crc >> 8);
    fixed[14] = (uint8_t)(crc >> 16);
    fixed[15] = (uint8_t)(crc >> 24);
    sr_fuzz_load(fixed, size);
    return 0;
}
