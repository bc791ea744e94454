/* render.c - a scanline: pixels -> samples -> trace -> encode. */
#include "blur.h"
#include "camera.h"
#include "encode.h"
#include "rng.h"
#include "sample.h"
#include "shade.h"
#include "util.h"

#if SR_ENABLE_DOF
/* A focal-blur pixel: samples in POV-Ray's batches until its adaptive stop
 * (blur.c) or blur_samples. With variance 0 it never stops early, and takes
 * Hammersley lens points stratified over exactly blur_samples; otherwise
 * any prefix must cover the lens, so the points are progressive (Halton:
 * bases 2, 3 on the lens, 5, 7 in the pixel). Both under per-pixel
 * Cranley-Patterson shifts: a pixel's samples and count depend only on the
 * pixel. */
static sr_rgb sr_pixel_blur(const sr_context *ctx, sr_worker *w, int x, int y)
{
    const sr_config *cfg = &ctx->cfg;
    const sr_camera *cam = &ctx->cam;
    int n = ctx->plan.blur_samples, k = 0, level = 0;
    int adaptive = cam->variance > 0;
    sr_sample_key key;
    sr_ray r;
    sr_blur_stat st;
    /* the sum of up to SR_MAX_BLUR_SAMPLES colours leaves Q16.16's
     * range (4000 samples of 10): kept in sr_acc, the mean fits again */
    sr_acc sum_r = 0, sum_g = 0, sum_b = 0;
    uint32_t lens_u, lens_v, sub_u, sub_v;
    key.x = (uint32_t)x;
    key.y = (uint32_t)y;
    key.sample = 0;
    key.level = 0;
    lens_u = sr_hash4(key.x, key.y, 0, SR_RNG_LENS);
    lens_v = sr_hash4(key.x, key.y, 1, SR_RNG_LENS);
    sub_u = sr_hash4(key.x, key.y, 0, SR_RNG_SUBPIXEL);
    sub_v = sr_hash4(key.x, key.y, 1, SR_RNG_SUBPIXEL);
    sr_memzero(&st, sizeof st);
    do {
        int batch = sr_blur_batch(cam, level++), i;
        for (i = 0; i < batch && k < n; i++, k++) {
            uint32_t uk, vk, pu, pv;
            sr_real lu, lv, px, py;
            if (adaptive) {
                uk = sr_radical_inverse2((uint32_t)k);
                vk = sr_radical_inverse3((uint32_t)k);
                pu = sr_blur_radical((uint32_t)k, 5u);
                pv = sr_blur_radical((uint32_t)k, 7u);
            } else {
                uk = (uint32_t)(((uint64_t)(2u * (uint32_t)k + 1u) << 31) / (uint32_t)n);
                vk = sr_radical_inverse2((uint32_t)k);
                pu = sr_radical_inverse2((uint32_t)k + 1u);
                pv = sr_radical_inverse3((uint32_t)k + 1u);
            }
            lu = sr_from_u32_unit(uk + lens_u) - SR_R(0.5);
            lv = sr_from_u32_unit(vk + lens_v) - SR_R(0.5);
            px = sr_from_int(x) + sr_from_u32_unit(pu + sub_u);
            py = sr_from_int(y) + sr_from_u32_unit(pv + sub_v);
            key.sample = (uint32_t)k;
            sr_camera_lens_ray(cam, cfg, px, py, lu, lv, &r);
            {
                sr_rgb c = sr_trace(ctx, w, &r, &key);
                sum_r = sr_acc_add(sum_r, c.r);
                sum_g = sr_acc_add(sum_g, c.g);
                sum_b = sr_acc_add(sum_b, c.b);
                if (adaptive)
                    sr_blur_stat_add(&st, c);
            }
        }
    } while (k < n && !(adaptive && sr_blur_done(cam, &st, k)));
    w->stats.primary_rays += (uint64_t)k;
    return sr_rgb3(sr_acc_mean(sum_r, k), sr_acc_mean(sum_g, k), sr_acc_mean(sum_b, k));
}
#endif

/* row: sr_camera_row of the pixel's row */
static sr_rgb sr_pixel(const sr_context *ctx, sr_worker *w, int x, int y, sr_vec3 row)
{
    const sr_config *cfg = &ctx->cfg;
    sr_sample_key key;
    sr_ray r;
    key.x = (uint32_t)x;
    key.y = (uint32_t)y;
    key.sample = 0;
    key.level = 0;
    w->stats.pixels++;
#if SR_ENABLE_DOF
    if (ctx->plan.blur_samples > 1)
        return sr_pixel_blur(ctx, w, x, y);
#endif
    sr_camera_ray_row(&ctx->cam, cfg, row, sr_from_int(x) + SR_R(0.5), &r);
    w->stats.primary_rays++;
    return sr_trace(ctx, w, &r, &key);
}

sr_status sr_worker_init_checked(sr_worker *w, size_t size, uint32_t layout)
{
    if (!w)
        return SR_ERR_ARG;
    if (size != sizeof *w || layout != SR_WORKER_LAYOUT) {
        /* the caller's sr_worker is not the core's: write only the field
         * every layout has at the same offset */
        w->layout = 0;
        return SR_ERR_ARG;
    }
    sr_memzero(w, sizeof *w);
    w->layout = SR_WORKER_LAYOUT;
    w->fresh = 1;
    return SR_OK;
}

size_t sr_worker_bytes(const sr_context *ctx)
{
    return ctx ? ctx->worker_bytes : 0;
}

/* A worker the context can render with: accepted by sr_worker_init, its slot
 * one of the context's; its first render resets the slot's state. */
static int sr_worker_ready(const sr_context *ctx, sr_worker *w)
{
    if (w->layout != SR_WORKER_LAYOUT || w->slot >= (uint32_t)ctx->nworkers)
        return 0;
    if (w->fresh) {
        if (ctx->worker_bytes)
            sr_memzero(sr_worker_occluders(ctx, w), ctx->worker_bytes);
        w->fresh = 0;
    }
    return 1;
}

sr_status sr_render_line(const sr_context *ctx, sr_worker *w, int y, uint8_t *rgb)
{
    int x;
    sr_vec3 row;
    if (!ctx || !w || !rgb || y < 0 || y >= ctx->cfg.height || !sr_worker_ready(ctx, w))
        return SR_ERR_ARG;
    row = sr_camera_row(&ctx->cam, &ctx->cfg, sr_from_int(y) + SR_R(0.5));
    for (x = 0; x < ctx->cfg.width; x++) {
        sr_rgb c = sr_pixel(ctx, w, x, y, row);
        rgb[3 * x + 0] = sr_encode(&ctx->encoding, c.r);
        rgb[3 * x + 1] = sr_encode(&ctx->encoding, c.g);
        rgb[3 * x + 2] = sr_encode(&ctx->encoding, c.b);
    }
    return SR_OK;
}

sr_status sr_render(const sr_context *ctx, sr_worker *w, uint8_t *row, const sr_sink *sink,
                    int y0, int y1)
{
    sr_status st = SR_OK;
    int y;
    if (!ctx || !w || !row || !sink || y0 < 0 || y1 > ctx->cfg.height || y0 > y1 ||
        !sr_worker_ready(ctx, w))
        return SR_ERR_ARG;
    if (sink->begin && sink->begin(sink->user, ctx->cfg.width, ctx->cfg.height, y0, y1))
        st = SR_ERR_ABORTED;
    for (y = y0; y < y1 && st == SR_OK; y++) {
        st = sr_render_line(ctx, w, y, row);
        if (st == SR_OK && sink->lines && sink->lines(sink->user, y, 1, row))
            st = SR_ERR_ABORTED;
        if (st == SR_OK && sink->progress)
            sink->progress(sink->user, y - y0 + 1, y1 - y0);
    }
    if (sink->end)
        sink->end(sink->user, st);
    return st;
}
