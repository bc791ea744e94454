/* test_render.c - src/render.c (scanlines, the sink protocol, the output
 * encoding) and, through one-pixel renders, the shading model of
 * src/shade.c.
 *
 * Determinism: a row's bytes depend only on the scene, the config and y -
 * not on the order rows are rendered in, nor on the worker (its counters and
 * last-occluder cache). The sink: begin, the rows in order, end (also after
 * an abort). Encoding and shading follow POV-Ray 3.7 as measured
 * (tests/parity/POVRAY-FACTS.md, "Output encoding", "Finish defaults and
 * shading"): byte =
 * floor(255 clamp(c) + 1/2) linear, sRGB by default; colour = ambient *
 * pigment * ambient_light + sum of lights (diffuse (N.L)^brilliance, phong,
 * Blinn specular) + reflection * mirrored ray; nothing clamped until output.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <pthread.h>

#include <cmocka.h>

#include "sr_test.h"

static sr_test_block blk;

#define MAXW 40
#define MAXH 30

/* Scenes that use everything order could disturb: jittered and adaptive
 * area lights (random streams, memo, occluder cache), reflection, focal
 * blur (per-pixel sample patterns), a BVH. */
static const char *const scenes[] = {
    "camera { location <0, 2.5, -9> look_at <0, 1, 0> }\n"
    "light_source { <-5, 9, -5> color rgb 1 area_light 4*x, 4*z, 4, 4 jitter }\n"
    "light_source { <5, 9, -5> color rgb 0.5 area_light 2*x, 2*z, 5, 5 adaptive 0 }\n"
    "plane { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } }\n"
    "sphere { <-1.9, 1, -3>, 1 pigment { color rgb <0.85, 0.12, 0.08> } finish { phong 0.8 } }\n"
    "sphere { <0.6, 1, 1>, 1 pigment { color rgb <0.15, 0.7, 0.2> } finish { reflection 0.4 } }\n"
    "box { <2, 0, -1>, <3, 2, 0> pigment { color rgb <0.2, 0.3, 0.9> } finish { specular 0.5 } }\n",

    "camera { location <0, 2.5, -9> look_at <0, 1, 0> aperture 0.8 blur_samples 9 focal_point <0, 1, 1> }\n"
    "light_source { <-5, 9, -5> color rgb 1 area_light 4*x, 4*z, 2, 2 }\n"
    "plane { y, 0 pigment { color rgb <0.8, 0.78, 0.72> } }\n"
    "sphere { <-1.9, 1, -3>, 1 pigment { color rgb <0.85, 0.12, 0.08> } }\n"
    "sphere { <3.4, 1, 6>, 1 pigment { color rgb <0.15, 0.3, 0.9> } finish { reflection 0.3 } }\n",

    "camera { location <0, 6, -12> look_at <0, 0, 0> }\n"
    "light_source { <3, 10, -6> color rgb 1 area_light 2*x, 2*z, 3, 3 circular orient }\n"
    "plane { y, -1 pigment { color rgb 0.6 } finish { reflection 0.2 } }\n"
    "sphere { <-4, 0, -2>, 0.8 pigment { color rgb <1, 0, 0> } }\n"
    "sphere { <-2, 0, -1>, 0.8 pigment { color rgb <1, 1, 0> } }\n"
    "sphere { <0, 0, 0>, 0.8 pigment { color rgb <0, 1, 0> } }\n"
    "sphere { <2, 0, 1>, 0.8 pigment { color rgb <0, 1, 1> } }\n"
    "sphere { <4, 0, 2>, 0.8 pigment { color rgb <0, 0, 1> } }\n"
    "sphere { <-3, 0, 3>, 0.8 pigment { color rgb <1, 0, 1> } }\n"
    "sphere { <-1, 0, 4>, 0.8 pigment { color rgb <1, 1, 1> } }\n"
    "box { <1, -1, 3>, <2, 1, 4> pigment { color rgb <0.5, 0.2, 0> } }\n"
    "box { <3, -1, 4>, <4, 0.5, 5> pigment { color rgb <0.2, 0.5, 0> } }\n"
    "sphere { <0, 3, 2>, 0.5 pigment { color rgb 1 } finish { reflection 0.9 } }\n",
};

static uint8_t img_a[MAXW * MAXH * 3], img_b[MAXW * MAXH * 3];

/* every context has 4 worker areas (cfg.workers): the threads test gives
 * each of its threads its own slot, as the worker contract asks */
static sr_context *ctx_of(const char *text, int w, int h, unsigned gamma_milli)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx = NULL;
    sr_error err;
    cfg.width = w;
    cfg.height = h;
    cfg.gamma_milli = gamma_milli;
    cfg.workers = 4;
    if (sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, text, strlen(text), "render.pov", &err) != SR_OK) {
        print_error("sr_create: %d:%d %s\n", err.line, err.col, err.msg);
        fail();
    }
    return ctx;
}

static uint8_t *row_of(uint8_t *img, int w, int y)
{
    return img + (size_t)y * (size_t)w * 3u;
}

/* ---- determinism ------------------------------------------------------- */

static void render_in_order(const sr_context *ctx, uint8_t *img, const int *order, int fresh_worker)
{
    sr_worker w;
    int i, h = ctx->cfg.height;
    sr_worker_init(&w);
    for (i = 0; i < h; i++) {
        if (fresh_worker)
            sr_worker_init(&w);
        assert_int_equal(sr_render_line(ctx, &w, order[i], row_of(img, ctx->cfg.width, order[i])), SR_OK);
    }
}

static void test_rows_do_not_depend_on_order_or_worker(void **state)
{
    size_t s;
    (void)state;
    for (s = 0; s < sizeof scenes / sizeof scenes[0]; s++) {
        const int w = MAXW, h = MAXH;
        sr_context *ctx = ctx_of(scenes[s], w, h, 0);
        int order[MAXH], i;
        sr_test_rng g = { 100u + s };
        size_t n = (size_t)w * (size_t)h * 3u;
        for (i = 0; i < h; i++)
            order[i] = i;
        render_in_order(ctx, img_a, order, 0);                 /* top to bottom */
        for (i = 0; i < h; i++)
            order[i] = h - 1 - i;
        memset(img_b, 0, n);
        render_in_order(ctx, img_b, order, 0);                 /* bottom to top */
        assert_memory_equal(img_a, img_b, n);
        memset(img_b, 0, n);
        render_in_order(ctx, img_b, order, 1);                 /* a fresh worker per row */
        assert_memory_equal(img_a, img_b, n);
        for (i = h - 1; i > 0; i--) {                          /* shuffled */
            int j = (int)(sr_test_next(&g) % (uint64_t)(i + 1)), t = order[i];
            order[i] = order[j];
            order[j] = t;
        }
        memset(img_b, 0, n);
        render_in_order(ctx, img_b, order, 0);
        assert_memory_equal(img_a, img_b, n);
        /* the same row twice in a row */
        {
            uint8_t row[MAXW * 3];
            sr_worker wk;
            sr_worker_init(&wk);
            for (i = 0; i < 3; i++) {
                assert_int_equal(sr_render_line(ctx, &wk, h / 2, row), SR_OK);
                assert_memory_equal(row, row_of(img_a, w, h / 2), sizeof row);
            }
        }
        /* and the image is not trivially flat */
        for (i = 1; i < (int)n && img_a[i] == img_a[0]; i++)
            ;
        assert_true(i < (int)n);
    }
}

/* A context rebuilt from the same text renders the same bytes. */
static void test_rebuilt_context_same_bytes(void **state)
{
    int order[MAXH], i;
    (void)state;
    for (i = 0; i < MAXH; i++)
        order[i] = i;
    render_in_order(ctx_of(scenes[0], MAXW, MAXH, 0), img_a, order, 0);
    memset(blk.bytes, 0x77, sizeof blk.bytes);       /* whatever was in the block */
    render_in_order(ctx_of(scenes[0], MAXW, MAXH, 0), img_b, order, 0);
    assert_memory_equal(img_a, img_b, sizeof img_a);
}

/* sr_render_line is reentrant: threads rendering interleaved rows of one
 * context, each with its own worker, produce the serial image. */
typedef struct thread_job {
    const sr_context *ctx;
    uint8_t *img;
    int first, step;
    sr_status st;
} thread_job;

static void *render_rows(void *arg)
{
    thread_job *j = arg;
    sr_worker w;
    int y;
    sr_worker_init(&w);
    w.slot = (uint32_t)j->first;     /* its own worker area of the block */
    j->st = SR_OK;
    for (y = j->first; y < j->ctx->cfg.height && j->st == SR_OK; y += j->step)
        j->st = sr_render_line(j->ctx, &w, y, row_of(j->img, j->ctx->cfg.width, y));
    return NULL;
}

static void test_threads_render_the_serial_image(void **state)
{
    enum { NT = 4 };
    size_t s;
    (void)state;
    for (s = 0; s < sizeof scenes / sizeof scenes[0]; s++) {
        sr_context *ctx = ctx_of(scenes[s], MAXW, MAXH, 0);
        pthread_t th[NT];
        thread_job jobs[NT];
        int order[MAXH], i;
        for (i = 0; i < MAXH; i++)
            order[i] = i;
        render_in_order(ctx, img_a, order, 0);
        memset(img_b, 0, sizeof img_b);
        for (i = 0; i < NT; i++) {
            jobs[i].ctx = ctx;
            jobs[i].img = img_b;
            jobs[i].first = i;
            jobs[i].step = NT;
            assert_int_equal(pthread_create(&th[i], NULL, render_rows, &jobs[i]), 0);
        }
        for (i = 0; i < NT; i++) {
            assert_int_equal(pthread_join(th[i], NULL), 0);
            assert_int_equal(jobs[i].st, SR_OK);
        }
        assert_memory_equal(img_a, img_b, sizeof img_a);
    }
}

/* ---- the sink ---------------------------------------------------------- */

typedef struct rec {
    int begins, ends, lines, progresses;
    int order_ok;              /* callbacks came begin, lines..., end */
    int w, h, y0, y1;
    int next_y;
    sr_status end_status;
    int abort_begin, abort_at; /* abort from begin, or from lines at y (-1: never) */
    int last_done, total;
    uint8_t *img;
} rec;

static int rec_begin(void *u, int w, int h, int y0, int y1)
{
    rec *r = u;
    if (r->begins || r->lines || r->ends)
        r->order_ok = 0;
    r->begins++;
    r->w = w;
    r->h = h;
    r->y0 = y0;
    r->y1 = y1;
    r->next_y = y0;
    return r->abort_begin;
}

static int rec_lines(void *u, int y, int count, const uint8_t *rgb)
{
    rec *r = u;
    if (!r->begins || r->ends || y != r->next_y || count != 1)
        r->order_ok = 0;
    r->lines++;
    r->next_y = y + count;
    memcpy(row_of(r->img, r->w, y), rgb, (size_t)r->w * 3u * (size_t)count);
    return y == r->abort_at;
}

static void rec_end(void *u, sr_status st)
{
    rec *r = u;
    if (!r->begins || r->ends)
        r->order_ok = 0;
    r->ends++;
    r->end_status = st;
}

static void rec_progress(void *u, int done, int total)
{
    rec *r = u;
    if (done != r->last_done + 1 || done != r->lines)
        r->order_ok = 0;
    r->last_done = done;
    r->total = total;
    r->progresses++;
}

static rec rec_new(uint8_t *img)
{
    rec r;
    memset(&r, 0, sizeof r);
    r.order_ok = 1;
    r.abort_at = -1;
    r.img = img;
    return r;
}

static sr_sink sink_of(rec *r)
{
    sr_sink s;
    s.user = r;
    s.begin = rec_begin;
    s.lines = rec_lines;
    s.end = rec_end;
    s.progress = rec_progress;
    return s;
}

/* sr_render with a fresh worker and row buffer; *st (if not NULL) gets the
 * worker's counters afterwards */
static sr_status render_band(const sr_context *ctx, const sr_sink *s, int y0, int y1, sr_stats *st)
{
    static sr_worker w;
    static uint8_t row[MAXW * 3];
    sr_status rc;
    assert_int_equal(sr_worker_init(&w), SR_OK);
    rc = sr_render(ctx, &w, row, s, y0, y1);
    if (st)
        *st = w.stats;
    return rc;
}

static void test_sink_gets_rows_in_order(void **state)
{
    sr_context *ctx = ctx_of(scenes[0], MAXW, MAXH, 0);
    rec r = rec_new(img_b);
    sr_sink s = sink_of(&r);
    sr_stats st;
    int order[MAXH], i;
    (void)state;
    for (i = 0; i < MAXH; i++)
        order[i] = i;
    render_in_order(ctx, img_a, order, 1);
    memset(&st, 0xff, sizeof st);
    assert_int_equal(render_band(ctx, &s, 0, MAXH, &st), SR_OK);
    assert_true(r.order_ok);
    assert_int_equal(r.begins, 1);
    assert_int_equal(r.ends, 1);
    assert_int_equal(r.end_status, SR_OK);
    assert_int_equal(r.lines, MAXH);
    assert_int_equal(r.progresses, MAXH);
    assert_int_equal(r.total, MAXH);
    assert_true(r.w == MAXW && r.h == MAXH && r.y0 == 0 && r.y1 == MAXH);
    assert_memory_equal(img_a, img_b, sizeof img_a);          /* the same bytes as sr_render_line */
    assert_int_equal(st.pixels, MAXW * MAXH);
    assert_int_equal(st.primary_rays, MAXW * MAXH);
    assert_true(st.shadow_rays > 0 && st.reflection_rays > 0);
}

static void test_sink_sub_range_and_empty_range(void **state)
{
    sr_context *ctx = ctx_of(scenes[2], MAXW, MAXH, 0);
    rec r = rec_new(img_b);
    sr_sink s = sink_of(&r);
    sr_stats st;
    int order[MAXH], i;
    (void)state;
    for (i = 0; i < MAXH; i++)
        order[i] = i;
    render_in_order(ctx, img_a, order, 0);
    memset(img_b, 0, sizeof img_b);
    assert_int_equal(render_band(ctx, &s, 7, 12, &st), SR_OK);
    assert_true(r.order_ok);
    assert_true(r.y0 == 7 && r.y1 == 12 && r.lines == 5 && r.ends == 1 && r.total == 5);
    assert_memory_equal(row_of(img_b, MAXW, 7), row_of(img_a, MAXW, 7), (size_t)MAXW * 3 * 5);
    assert_int_equal(img_b[0], 0);                             /* row 0 untouched */
    assert_int_equal(st.pixels, MAXW * 5);
    /* y0 == y1: begin and end, no rows */
    r = rec_new(img_b);
    s = sink_of(&r);
    assert_int_equal(render_band(ctx, &s, 4, 4, &st), SR_OK);
    assert_true(r.order_ok && r.begins == 1 && r.ends == 1 && r.lines == 0 && r.end_status == SR_OK);
    assert_int_equal(st.pixels, 0);
    /* the last row alone */
    r = rec_new(img_b);
    s = sink_of(&r);
    assert_int_equal(render_band(ctx, &s, MAXH - 1, MAXH, NULL), SR_OK);
    assert_int_equal(r.lines, 1);
    assert_memory_equal(row_of(img_b, MAXW, MAXH - 1), row_of(img_a, MAXW, MAXH - 1), (size_t)MAXW * 3);
}

static void test_sink_abort(void **state)
{
    sr_context *ctx = ctx_of(scenes[0], MAXW, MAXH, 0);
    rec r = rec_new(img_b);
    sr_sink s = sink_of(&r);
    sr_stats st;
    (void)state;
    /* lines returns non-zero at row 5: aborted, nothing after it, end told */
    r.abort_at = 5;
    assert_int_equal(render_band(ctx, &s, 0, MAXH, &st), SR_ERR_ABORTED);
    assert_true(r.order_ok);
    assert_int_equal(r.lines, 6);
    assert_int_equal(r.ends, 1);
    assert_int_equal(r.end_status, SR_ERR_ABORTED);
    assert_true(r.progresses <= 6);
    assert_int_equal(st.pixels, 6 * MAXW);
    /* begin returns non-zero: no rows, end still called */
    r = rec_new(img_b);
    r.abort_begin = 1;
    s = sink_of(&r);
    assert_int_equal(render_band(ctx, &s, 0, MAXH, &st), SR_ERR_ABORTED);
    assert_true(r.begins == 1 && r.lines == 0 && r.ends == 1 && r.end_status == SR_ERR_ABORTED);
    assert_int_equal(st.pixels, 0);
    /* aborting on the last row still reports the abort */
    r = rec_new(img_b);
    r.abort_at = MAXH - 1;
    s = sink_of(&r);
    assert_int_equal(render_band(ctx, &s, 0, MAXH, NULL), SR_ERR_ABORTED);
    assert_true(r.lines == MAXH && r.ends == 1 && r.end_status == SR_ERR_ABORTED);
    /* the context renders normally afterwards */
    r = rec_new(img_b);
    s = sink_of(&r);
    assert_int_equal(render_band(ctx, &s, 0, MAXH, NULL), SR_OK);
    assert_int_equal(r.end_status, SR_OK);
}

static void test_sink_null_callbacks(void **state)
{
    sr_context *ctx = ctx_of(scenes[1], 8, 6, 0);
    sr_sink s;
    sr_stats st;
    (void)state;
    memset(&s, 0, sizeof s);
    assert_int_equal(render_band(ctx, &s, 0, 6, &st), SR_OK);
    assert_int_equal(st.pixels, 48);
    {
        /* blur_samples 9 stops adaptively (blur.c): the same count as the
         * rows rendered one by one, between the first batch (7) and 9 */
        sr_worker w;
        uint8_t row[8 * 3];
        int y;
        sr_worker_init(&w);
        for (y = 0; y < 6; y++)
            assert_int_equal(sr_render_line(ctx, &w, y, row), SR_OK);
        assert_int_equal(st.primary_rays, w.stats.primary_rays);
        assert_in_range(st.primary_rays, 48 * 7, 48 * 9);
    }
}

static void test_bad_render_arguments(void **state)
{
    sr_context *ctx = ctx_of(scenes[0], 8, 6, 0);
    rec r = rec_new(img_b);
    sr_sink s = sink_of(&r);
    sr_worker w;
    uint8_t row[8 * 3];
    (void)state;
    assert_int_equal(render_band(NULL, &s, 0, 6, NULL), SR_ERR_ARG);
    assert_int_equal(render_band(ctx, NULL, 0, 6, NULL), SR_ERR_ARG);
    assert_int_equal(render_band(ctx, &s, -1, 6, NULL), SR_ERR_ARG);
    assert_int_equal(render_band(ctx, &s, 0, 7, NULL), SR_ERR_ARG);
    assert_int_equal(render_band(ctx, &s, 4, 3, NULL), SR_ERR_ARG);
    /* no worker, no row buffer, a worker sr_worker_init never accepted */
    memset(&w, 0, sizeof w);
    assert_int_equal(sr_render(ctx, NULL, row, &s, 0, 6), SR_ERR_ARG);
    assert_int_equal(sr_render(ctx, &w, row, &s, 0, 6), SR_ERR_ARG);
    assert_int_equal(sr_render_line(ctx, &w, 0, row), SR_ERR_ARG);
    assert_int_equal(sr_worker_init(&w), SR_OK);
    assert_int_equal(sr_render(ctx, &w, NULL, &s, 0, 6), SR_ERR_ARG);
    assert_int_equal(r.begins + r.lines + r.ends, 0);       /* nothing called */
    assert_int_equal(sr_worker_init(NULL), SR_ERR_ARG);
    assert_int_equal(sr_render_line(ctx, &w, -1, row), SR_ERR_ARG);
    assert_int_equal(sr_render_line(ctx, &w, 6, row), SR_ERR_ARG);
    assert_int_equal(sr_render_line(ctx, &w, 0, NULL), SR_ERR_ARG);
    assert_int_equal(sr_render_line(ctx, NULL, 0, row), SR_ERR_ARG);
    assert_int_equal(sr_render_line(NULL, &w, 0, row), SR_ERR_ARG);
    assert_int_equal(w.stats.pixels, 0);
    assert_int_equal(sr_render_line(ctx, &w, 5, row), SR_OK);
    assert_int_equal(w.stats.pixels, 8);
}

/* ---- output encoding --------------------------------------------------- */

static uint8_t one_pixel(const char *text, unsigned gamma_milli, int channel)
{
    sr_context *ctx = ctx_of(text, 1, 1, gamma_milli);
    sr_worker w;
    uint8_t rgb[3];
    sr_worker_init(&w);
    assert_int_equal(sr_render_line(ctx, &w, 0, rgb), SR_OK);
    return rgb[channel];
}

static uint8_t background_byte(double c, unsigned gamma_milli)
{
    char text[128];
    snprintf(text, sizeof text, "#version 3.7; global_settings { assumed_gamma 1.0 } background { rgb <%.9g, 0, 0> }", c);
    return one_pixel(text, gamma_milli, 0);
}

/* byte = floor(255 v + 1/2), v the encoded clamped value; where 255 v is
 * within 1e-3 of a rounding boundary either neighbour is accepted (float). */
static void check_byte(uint8_t got, double v, double c)
{
    double x = 255 * (v < 0 ? 0 : v > 1 ? 1 : v);
    int lo = (int)floor(x + 0.5 - 1e-3), hi = (int)floor(x + 0.5 + 1e-3);
    if (got < lo || got > hi) {
        print_error("linear %.9g: byte %d, expected %d (255 v = %.6f)\n", c, got, (int)floor(x + 0.5), x);
        fail();
    }
}

static double srgb(double x)
{
    x = x < 0 ? 0 : x > 1 ? 1 : x;
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
}

static void test_encoding_linear(void **state)
{
    int i;
    (void)state;
    assert_int_equal(background_byte(0, 1000), 0);
    assert_int_equal(background_byte(1, 1000), 255);
    assert_int_equal(background_byte(0.2, 1000), 51);
    assert_int_equal(background_byte(1.5, 1000), 255);       /* clamped at output */
    assert_int_equal(background_byte(-0.5, 1000), 0);
    assert_int_equal(background_byte(0.25, 1000), 64);       /* 63.75 rounds up */
    assert_int_equal(background_byte(0.24, 1000), 61);       /* 61.2 rounds down */
    for (i = 0; i <= 1000; i++) {
        double c = i / 1000.0;
        check_byte(background_byte(c, 1000), c, c);
    }
}

static void test_encoding_srgb_and_gamma(void **state)
{
    int i;
    (void)state;
    assert_int_equal(background_byte(0, 0), 0);
    assert_int_equal(background_byte(1, 0), 255);
    assert_int_equal(background_byte(2, 0), 255);
    /* 0.5 linear is 0.7354 in sRGB: byte 188 */
    assert_int_equal(background_byte(0.5, 0), 188);
    /* the linear segment: 0.001 -> 12.92e-3 * 255 = 3.29 -> 3 */
    assert_int_equal(background_byte(0.001, 0), 3);
    for (i = 0; i <= 1000; i++) {
        double c = pow(i / 1000.0, 2.2);
        check_byte(background_byte(c, 0), srgb(c), c);
        check_byte(background_byte(c, 2200), pow(c, 1 / 2.2), c);
        check_byte(background_byte(c, 1800), pow(c, 1 / 1.8), c);
    }
}

/* ---- shading, one pixel at a time ------------------------------------- */

/* Camera at (0,0,-5) looking along +z; a 1x1 image's single ray goes
 * straight down the axis and hits the unit sphere at p = (0,0,-1) with
 * normal n = (0,0,-1). A light at the camera has N.L = 1 there. */
#define CAM "camera { location <0,0,-5> look_at <0,0,0> }\n"

static void shade3(const char *body, unsigned char r, unsigned char g, unsigned char b)
{
    char text[1024];
    sr_context *ctx;
    sr_worker w;
    uint8_t rgb[3];
    snprintf(text, sizeof text, CAM "%s", body);
    ctx = ctx_of(text, 1, 1, 1000u);
    sr_worker_init(&w);
    assert_int_equal(sr_render_line(ctx, &w, 0, rgb), SR_OK);
    if (rgb[0] != r || rgb[1] != g || rgb[2] != b) {
        print_error("%s\n  got %d %d %d, expected %d %d %d\n", body, rgb[0], rgb[1], rgb[2], r, g, b);
        fail();
    }
}

static void test_shade_ambient_and_diffuse(void **state)
{
    (void)state;
    /* ambient only: 0.3 * <0.8,0.4,0.2> = <0.24,0.12,0.06> -> 61.2, 30.6, 15.3 */
    shade3("sphere { 0, 1 pigment { rgb <0.8,0.4,0.2> } finish { ambient 0.3 diffuse 0 } }", 61, 31, 15);
    /* ambient_light scales it: 0.5 * 0.24 = 0.12 -> 30.6 */
    shade3("global_settings { ambient_light rgb 0.5 }\n"
           "sphere { 0, 1 pigment { rgb <0.8,0.4,0.2> } finish { ambient 0.3 diffuse 0 } }", 31, 15, 8);
    /* + diffuse 0.5 * N.L = 1 with a white light: 0.6 * pigment */
    shade3("light_source { <0,0,-5> color rgb 1 }\n"
           "sphere { 0, 1 pigment { rgb <0.8,0.4,0.2> } finish { ambient 0.1 diffuse 0.5 } }", 122, 61, 31);
    /* the light's colour multiplies the diffuse term: 0.5*0.8*0.5 = 0.2 */
    shade3("light_source { <0,0,-5> color rgb <0.5,1,2> }\n"
           "sphere { 0, 1 pigment { rgb <0.8,0.4,0.2> } finish { ambient 0 diffuse 0.5 } }", 51, 51, 51);
    /* N.L = 1/2 (the light 60 degrees off the normal), brilliance 1 and 2:
     * 0.8 * 0.5 = 0.4 -> 102; 0.8 * 0.25 = 0.2 -> 51 */
    shade3("light_source { <8.660254,0,-6> color rgb 1 }\n"
           "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0 diffuse 0.8 } }", 102, 102, 102);
    shade3("light_source { <8.660254,0,-6> color rgb 1 }\n"
           "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0 diffuse 0.8 brilliance 2 } }", 51, 51, 51);
    /* a light behind the surface adds nothing */
    shade3("light_source { <0,0,5> color rgb 1 }\n"
           "sphere { 0, 0.5 pigment { rgb 1 } finish { ambient 0 diffuse 1 } translate <0,0,-0.5> }", 0, 0, 0);
}

static void test_shade_highlights(void **state)
{
    (void)state;
    /* phong: the mirrored view ray is -z, toward the light: c = 1, so
     * phong * light; a black pigment leaves only it: 0.2 -> 51 */
    shade3("light_source { <0,0,-5> color rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 phong 0.2 } }", 51, 51, 51);
    /* the light's colour, not the pigment's */
    shade3("light_source { <0,0,-5> color rgb <1,0.6,0> }\n"
           "sphere { 0, 1 pigment { rgb <0,0,1> } finish { ambient 0 diffuse 0 phong 0.2 } }", 51, 31, 0);
    /* Blinn specular: H = (L + V)/2 = n, c = 1: specular 0.4 -> 102 */
    shade3("light_source { <0,0,-5> color rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 specular 0.4 } }", 102, 102, 102);
    /* off the mirror direction the phong lobe falls as c^phong_size: with
     * the light 60 degrees off n, c = cos 60 and 0.5^40 ~ 1e-12 */
    shade3("light_source { <8.660254,0,-6> color rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 phong 1 } }", 0, 0, 0);
    /* ... and Blinn: H at 30 degrees from n, c = cos 30, 1/roughness = 2:
     * 0.8 * 0.75 = 0.6 -> 153 */
    shade3("light_source { <8.660254,0,-6> color rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 specular 0.8 roughness 0.5 } }", 153, 153, 153);
}

static void test_shade_shadows_and_fade(void **state)
{
    (void)state;
    /* an occluder between the point and the light: ambient only */
    shade3("light_source { <0,5,-5> color rgb 1 }\n"
           "box { <-1,2,-4>, <1,2.5,-2> }\n"
           "sphere { 0, 1 pigment { rgb <0.8,0.4,0.2> } finish { ambient 0.3 diffuse 0.5 } }", 61, 31, 15);
    /* fade: 2 / (1 + (d / fade_distance)^fade_power), d = 4, 5, 2:
     * 2 / 1.64 = 1.2195; 0.5 * 0.4 * 1.2195 = 0.2439 -> 62.2 */
    shade3("light_source { <0,0,-5> color rgb 1 fade_distance 5 fade_power 2 }\n"
           "sphere { 0, 1 pigment { rgb 0.4 } finish { ambient 0 diffuse 0.5 } }", 62, 62, 62);
    /* without fade_power, no falloff */
    shade3("light_source { <0,0,-5> color rgb 1 fade_distance 5 }\n"
           "sphere { 0, 1 pigment { rgb 0.4 } finish { ambient 0 diffuse 0.5 } }", 51, 51, 51);
}

/* Lights are summed and nothing is clamped until output: +0.8 and -0.4
 * give 0.4 (clamping per light would give 0.8). */
static void test_shade_no_clamp_per_light(void **state)
{
    (void)state;
    shade3("light_source { <0,0,-5> color rgb 1 }\n"
           "light_source { <0,0,-5> color rgb -0.5 }\n"
           "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0 diffuse 0.8 } }", 102, 102, 102);
    /* and a total above one clamps at output only: 0.7 + 0.7 -> 255 */
    shade3("light_source { <0,0,-5> color rgb 1 }\n"
           "light_source { <0,0,-5> color rgb 1 }\n"
           "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0 diffuse 0.7 } }", 255, 255, 255);
}

static void test_shade_reflection(void **state)
{
    (void)state;
    /* the mirrored ray goes back to -z and hits nothing: the background.
     * 0.4 * <0.2,0.4,0.6> = <0.08,0.16,0.24> -> 20.4, 40.8, 61.2 */
    shade3("background { rgb <0.2,0.4,0.6> }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 reflection 0.4 } }", 20, 41, 61);
    /* local terms are not scaled by (1 - reflection): ambient adds on top */
    shade3("background { rgb <0.2,0.4,0.6> }\n"
           "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.2 diffuse 0 reflection 0.4 } }", 71, 92, 112);
    /* reflection colour per channel */
    shade3("background { rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 reflection rgb <0.4,0.2,0> } }", 102, 51, 0);
    /* max_trace_level 1: the mirrored ray is not traced and is black, not
     * the background */
    shade3("global_settings { max_trace_level 1 }\nbackground { rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 reflection 0.4 } }", 0, 0, 0);
    shade3("global_settings { max_trace_level 2 }\nbackground { rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 reflection 0.4 } }", 102, 102, 102);
    /* adc_bailout: a reflected ray weighing less than it is not traced */
    shade3("global_settings { adc_bailout 0.5 }\nbackground { rgb 1 }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 reflection 0.4 } }", 0, 0, 0);
    /* a mirror facing a lit wall: the wall's colour, times the reflection.
     * The wall z = -10 behind the camera, facing it, ambient 1 white. */
    shade3("plane { z, -10 pigment { rgb <1,0.5,0.3> } finish { ambient 1 diffuse 0 } }\n"
           "sphere { 0, 1 finish { ambient 0 diffuse 0 reflection 0.4 } }", 102, 51, 31);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_do_not_depend_on_order_or_worker),
        cmocka_unit_test(test_rebuilt_context_same_bytes),
        cmocka_unit_test(test_threads_render_the_serial_image),
        cmocka_unit_test(test_sink_gets_rows_in_order),
        cmocka_unit_test(test_sink_sub_range_and_empty_range),
        cmocka_unit_test(test_sink_abort),
        cmocka_unit_test(test_sink_null_callbacks),
        cmocka_unit_test(test_bad_render_arguments),
        cmocka_unit_test(test_encoding_linear),
        cmocka_unit_test(test_encoding_srgb_and_gamma),
        cmocka_unit_test(test_shade_ambient_and_diffuse),
        cmocka_unit_test(test_shade_highlights),
        cmocka_unit_test(test_shade_shadows_and_fade),
        cmocka_unit_test(test_shade_no_clamp_per_light),
        cmocka_unit_test(test_shade_reflection),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
