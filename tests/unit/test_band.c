/* test_band.c - port/common/sr_band.c: rows gathered into N-row bands in
 * caller-owned buffers (LVGL's partial-buffer contract), through a real
 * sr_render: the bytes flushed equal row-by-row conversion for any band
 * height and one or two buffers; bands arrive in order with a short last
 * band; a buffer is never written while its transfer may run, and at most
 * one transfer runs; a buffer too small or a failing flush aborts.
 * Link: port/common/sr_band.c port/common/sr_pixfmt.c (-Iport/common -lcmocka) */
// links: port/common/sr_band.c port/common/sr_pixfmt.c
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sr_band.h"
#include "sr_test.h"

#define W 21
#define H 13
#define MAX_BUF (W * H * 3)

static const char *const scene =
    "camera { location <0, 2.5, -9> look_at <0, 1, 0> }\n"
    "light_source { <-5, 9, -5> color rgb 1 }\n"
    "plane { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } }\n"
    "sphere { <-1.9, 1, -3>, 1 pigment { color rgb <0.85, 0.12, 0.08> } finish { phong 0.8 } }\n"
    "sphere { <0.6, 1, 1>, 1 pigment { color rgb <0.15, 0.7, 0.2> } }\n";

/* A display with a DMA channel: flush only records the band; its bytes are
 * copied out at wait (as a transfer reads memory while it runs). */
typedef struct fake_display {
    uint8_t image[MAX_BUF];
    size_t got;                 /* bytes received so far */
    const uint8_t *running;     /* the band in transfer, or NULL */
    size_t running_len;
    int next_y;                 /* the first row the next band must start at */
    int bands, overlaps, out_of_order, bpp, fail_at_band;
} fake_display;

static int fake_flush(void *user, int y, int rows, const uint8_t *band)
{
    fake_display *d = user;
    if (d->running)
        d->overlaps++;
    if (y != d->next_y)
        d->out_of_order++;
    d->next_y = y + rows;
    if (++d->bands == d->fail_at_band)
        return 1;
    d->running = band;
    d->running_len = (size_t)rows * W * (size_t)d->bpp;
    return 0;
}

static void fake_wait(void *user, const uint8_t *band)
{
    fake_display *d = user;
    if (d->running != band)
        return;
    assert_true(d->got + d->running_len <= sizeof d->image);
    memcpy(d->image + d->got, band, d->running_len);
    d->got += d->running_len;
    d->running = NULL;
}

/* The reference: sr_render's rows converted one at a time as they come
 * (only the public sink API, so it holds whatever the worker contract). */
typedef struct ref_sink {
    sr_band_convert_fn conv;
    int bpp;
    uint8_t *out;
} ref_sink;

static int ref_lines(void *user, int y, int count, const uint8_t *rgb)
{
    ref_sink *r = user;
    int i;
    for (i = 0; i < count; i++, y++, rgb += W * 3) {
        uint8_t *dst = r->out + (size_t)y * W * (size_t)r->bpp;
        if (r->conv)
            r->conv(rgb, W, y, SR_DITHER_BAYER4, dst);
        else
            memcpy(dst, rgb, W * 3);
    }
    return 0;
}

/* sr_render with a worker and a row of this test's own */
static sr_status render_all(sr_context *ctx, const sr_sink *sink)
{
    static sr_worker w;
    static uint8_t row[W * 3];
    if (sr_worker_init(&w) != SR_OK)
        return SR_ERR_ARG;
    return sr_render(ctx, &w, row, sink, 0, H);
}

static void reference(sr_context *ctx, sr_band_convert_fn conv, int bpp, uint8_t *out)
{
    ref_sink r;
    sr_sink sink = { 0, 0, ref_lines, 0, 0 };
    r.conv = conv;
    r.bpp = bpp;
    r.out = out;
    sink.user = &r;
    assert_int_equal(render_all(ctx, &sink), SR_OK);
}

static sr_status render_banded(sr_context *ctx, fake_display *d, uint8_t (*bufs)[MAX_BUF], int nbuf,
                               size_t buf_size, int rows, sr_band_convert_fn conv, int bpp,
                               sr_band_sink *band)
{
    sr_sink sink;
    memset(band, 0, sizeof *band);
    band->buf[0] = bufs[0];
    band->buf[1] = nbuf == 2 ? bufs[1] : NULL;
    band->buf_size = buf_size;
    band->rows_per_band = rows;
    band->bytes_per_pixel = bpp;
    band->convert = conv;
    band->dither = SR_DITHER_BAYER4;
    band->flush = fake_flush;
    band->wait = fake_wait;
    band->user = d;
    d->bpp = bpp;
    sr_band_sink_bind(band, &sink);
    return render_all(ctx, &sink);
}

static void test_bands_equal_rows(void **state)
{
    static sr_test_block blk;
    static uint8_t bufs[2][MAX_BUF], want[MAX_BUF];
    static fake_display d;
    static const struct { sr_band_convert_fn conv; int bpp; } fmts[] = {
        { sr_pixfmt_rgb565be, 2 }, { sr_pixfmt_gray8, 1 }, { NULL, 3 },
    };
    sr_context *ctx = sr_test_ctx(&blk, scene, W, H);
    size_t f;
    (void)state;
    for (f = 0; f < sizeof fmts / sizeof fmts[0]; f++) {
        int rows, nbuf;
        reference(ctx, fmts[f].conv, fmts[f].bpp, want);
        for (rows = 1; rows <= H + 2; rows++) {
            for (nbuf = 1; nbuf <= 2; nbuf++) {
                sr_band_sink band;
                memset(&d, 0, sizeof d);
                memset(bufs, 0xa5, sizeof bufs);
                assert_int_equal(render_banded(ctx, &d, bufs, nbuf,
                                               sr_band_bytes(W, rows, fmts[f].bpp), rows,
                                               fmts[f].conv, fmts[f].bpp, &band), SR_OK);
                assert_false(band.failed);
                /* every band flushed, waited for, in order, one at a time */
                assert_int_equal(d.bands, (H + rows - 1) / rows);
                assert_int_equal(band.bands, d.bands);
                assert_int_equal(d.overlaps, 0);
                assert_int_equal(d.out_of_order, 0);
                assert_null(d.running);
                assert_int_equal(d.got, (size_t)W * H * (size_t)fmts[f].bpp);
                assert_memory_equal(d.image, want, d.got);
            }
        }
    }
}

static void test_buffer_too_small(void **state)
{
    static sr_test_block blk;
    static uint8_t bufs[2][MAX_BUF];
    static fake_display d;
    sr_context *ctx = sr_test_ctx(&blk, scene, W, H);
    sr_band_sink band;
    (void)state;
    memset(&d, 0, sizeof d);
    assert_int_equal(render_banded(ctx, &d, bufs, 2, sr_band_bytes(W, 4, 2) - 1, 4,
                                   sr_pixfmt_rgb565be, 2, &band), SR_ERR_ABORTED);
    assert_true(band.failed);
    assert_int_equal(d.bands, 0);
    /* RGB888 rows copied need 3 bytes a pixel */
    memset(&d, 0, sizeof d);
    assert_int_equal(render_banded(ctx, &d, bufs, 1, MAX_BUF, 4, NULL, 2, &band), SR_ERR_ABORTED);
    assert_true(band.failed);
}

static void test_flush_failure_aborts(void **state)
{
    static sr_test_block blk;
    static uint8_t bufs[2][MAX_BUF];
    static fake_display d;
    sr_context *ctx = sr_test_ctx(&blk, scene, W, H);
    sr_band_sink band;
    (void)state;
    memset(&d, 0, sizeof d);
    d.fail_at_band = 2;
    assert_int_equal(render_banded(ctx, &d, bufs, 2, sr_band_bytes(W, 3, 2), 3,
                                   sr_pixfmt_rgb565be, 2, &band), SR_ERR_ABORTED);
    assert_true(band.failed);
    assert_int_equal(d.bands, 2);                 /* nothing after the failure */
    assert_int_equal(d.got, (size_t)W * 3 * 2);   /* the first band was still waited for */
    assert_null(d.running);
}

static void test_band_bytes(void **state)
{
    (void)state;
    assert_int_equal(sr_band_bytes(320, 10, 2), 6400);
    assert_int_equal(sr_band_bytes(0, 10, 2), 0);
    assert_int_equal(sr_band_bytes(320, 0, 2), 0);
    assert_int_equal(sr_band_bytes(320, 10, -1), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bands_equal_rows),
        cmocka_unit_test(test_buffer_too_small),
        cmocka_unit_test(test_flush_failure_aborts),
        cmocka_unit_test(test_band_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
