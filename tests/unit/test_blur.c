/* test_blur.c - the adaptive stop of focal blur (src/blur.c): POV-Ray 3.7's
 * batches and its confidence/variance test (TracePixel::
 * TraceRayWithFocalBlur), made on integer sums.
 *
 * The rule: batches 7, 6, 6, 4, 4, 4, 4, 2 (blur_samples >= 37), 7, 6, 6
 * (>= 19), 7 (>= 7), then 4; after each, stop once n >= the minimum and every
 * channel's (S2/n - (S1/n)^2)/n < variance * chi2inv(n) / chi2inv(N - 1),
 * chi2inv(k) the quantile with upper tail `confidence`. The quantiles below
 * are the exact ones (standard chi-square tables, lower tail 0.1), not our
 * approximation. Built twice: test_blur (float core) and test_blur_fx
 * (fixed), whose decisions must agree with the same tolerance.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "blur.h"

static sr_test_block blk;

#if SR_FIXED
static double to_d(sr_real a) { return (double)a / 65536.0; }
#else
static double to_d(sr_real a) { return (double)a; }
#endif

static const char *cam24 =
    "camera { location <0,0,-5> look_at <0,0,0> aperture 1 blur_samples 24 variance 1/1024 focal_point <0,0,3> }";

static void test_batches(void **state)
{
    static const int want37[10] = { 7, 6, 6, 4, 4, 4, 4, 2, 4, 4 };
    sr_camera cam;
    int i;
    (void)state;
    memset(&cam, 0, sizeof cam);
    cam.blur_samples = 40;
    for (i = 0; i < 10; i++)
        assert_int_equal(sr_blur_batch(&cam, i), want37[i]);
    cam.blur_samples = 24;
    assert_int_equal(sr_blur_batch(&cam, 0), 7);
    assert_int_equal(sr_blur_batch(&cam, 1), 6);
    assert_int_equal(sr_blur_batch(&cam, 2), 6);
    assert_int_equal(sr_blur_batch(&cam, 3), 4);
    cam.blur_samples = 7;
    assert_int_equal(sr_blur_batch(&cam, 0), 7);
    assert_int_equal(sr_blur_batch(&cam, 1), 4);
    cam.blur_samples = 6;
    assert_int_equal(sr_blur_batch(&cam, 0), 4);
}

/* A stat whose channels all have D = n S2 - S1^2 = d (S1 = 0, S2 = d / n). */
static void stat_with_d(sr_blur_stat *s, uint64_t d, int n)
{
    int i;
    for (i = 0; i < 3; i++) {
        s->s1[i] = 0;
        s->s2[i] = d / (uint64_t)n;
    }
}

/* The threshold at n samples, as D = T(n) n^3 in 2^-24 colour^2. */
static double bound_of(double variance, double chi_n, double chi_last, int n)
{
    return variance * chi_n / chi_last * (double)n * n * n * 16777216.0;
}

static void test_threshold_is_povrays(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk, cam24, 8, 6);
    const sr_camera *c = &ctx->cam;
    sr_blur_stat s;
    /* chi2inv(k) with lower tail 0.1: k = 7, 13, 19, 23 */
    const double chi7 = 2.833107, chi13 = 7.041505, chi19 = 11.650910, chi23 = 14.847932;
    const int ns[3] = { 7, 13, 19 };
    const double chis[3] = { chi7, chi13, chi19 };
    int i;
    (void)state;
    SR_ASSERT_NEAR(to_d(c->confidence), 0.9, 2e-5);
    SR_ASSERT_NEAR(to_d(c->variance), 1.0 / 1024, 1e-9);   /* exact in Q16.16 too */
    for (i = 0; i < 3; i++) {
        double b = bound_of(1.0 / 1024, chis[i], chi23, ns[i]);
        stat_with_d(&s, (uint64_t)(b * 0.97) / (uint64_t)ns[i] * (uint64_t)ns[i], ns[i]);
        assert_true(sr_blur_done(c, &s, ns[i]));
        stat_with_d(&s, ((uint64_t)(b * 1.03) / (uint64_t)ns[i] + 1) * (uint64_t)ns[i], ns[i]);
        assert_false(sr_blur_done(c, &s, ns[i]));
    }
    /* one noisy channel is enough to go on */
    stat_with_d(&s, 0, 7);
    assert_true(sr_blur_done(c, &s, 7));
    s.s2[1] = (uint64_t)(bound_of(1.0 / 1024, chi7, chi23, 7) * 1.03 / 7) + 1;
    assert_false(sr_blur_done(c, &s, 7));
}

static void test_variance_0_never_stops(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk,
        "camera { location <0,0,-5> look_at <0,0,0> aperture 1 blur_samples 24 variance 0 }", 8, 6);
    sr_blur_stat s;
    int n;
    (void)state;
    memset(&s, 0, sizeof s);
    for (n = 7; n < 24; n++)
        assert_false(sr_blur_done(&ctx->cam, &s, n));
    assert_true(sr_blur_done(&ctx->cam, &s, 24));
}

static void test_minimum(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk,
        "camera { location <0,0,-5> look_at <0,0,0> aperture 1 blur_samples 15, 30 }", 8, 6);
    sr_blur_stat s;
    (void)state;
    memset(&s, 0, sizeof s);      /* zero variance */
    assert_int_equal(ctx->cam.blur_min, 15);
    assert_int_equal(ctx->cam.blur_samples, 30);
    assert_false(sr_blur_done(&ctx->cam, &s, 7));
    assert_false(sr_blur_done(&ctx->cam, &s, 13));
    assert_true(sr_blur_done(&ctx->cam, &s, 19));
}

/* Renders: rays per row, and per-row counts do not depend on the order. */
static uint64_t render_rays(sr_context *ctx, int h, uint64_t *per_row, int reverse, uint8_t *img, int w)
{
    sr_worker wk;
    uint64_t total = 0;
    int i;
    sr_worker_init(&wk);
    for (i = 0; i < h; i++) {
        int y = reverse ? h - 1 - i : i;
        uint64_t before = wk.stats.primary_rays;
        assert_int_equal(sr_render_line(ctx, &wk, y, img + (size_t)y * (size_t)w * 3), SR_OK);
        per_row[y] = wk.stats.primary_rays - before;
        total += per_row[y];
    }
    return total;
}

#define W 16
#define H 12

static void test_render_variance_0_exact(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk,
        "camera { location <0,0,-5> look_at <0,0,0> aperture 0.8 blur_samples 24 variance 0 focal_point <0,0,3> }\n"
        "light_source { <-5, 5, -5> color rgb 1 }\n"
        "sphere { 0, 1 pigment { color rgb <1, 0.5, 0.2> } }\n", W, H);
    uint64_t rows[H];
    uint8_t img[W * H * 3];
    (void)state;
    assert_int_equal(render_rays(ctx, H, rows, 0, img, W), (uint64_t)W * H * 24);
}

/* A flat colour everywhere (ambient only, seen through the lens at every
 * sample): each pixel stops after its first batch. */
static void test_render_flat_stops_at_first_batch(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk,
        "camera { location <0,0,-5> look_at <0,0,0> aperture 0.8 blur_samples 24 focal_point <0,0,3> }\n"
        "plane { z, 2 pigment { color rgb <0.3, 0.6, 0.9> } finish { ambient 1 diffuse 0 } }\n", W, H);
    uint64_t rows[H];
    uint8_t img[W * H * 3];
    (void)state;
    assert_int_equal(render_rays(ctx, H, rows, 0, img, W), (uint64_t)W * H * 7);
}

/* The edge of a defocused bright ball: those pixels need more samples than
 * the flat background around it, and a row through it costs more than the
 * flat row at the top. Row order changes neither bytes nor counts. */
static void test_render_edges_take_more(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk,
        "camera { location <0,0,-5> look_at <0,0,0> aperture 1.5 blur_samples 40 focal_point <0,0,6> }\n"
        "sphere { 0, 1.2 pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n", W, H);
    uint64_t fwd[H], rev[H], total;
    uint8_t a[W * H * 3], b[W * H * 3];
    int y, busiest = 0;
    (void)state;
    total = render_rays(ctx, H, fwd, 0, a, W);
    assert_true(total > (uint64_t)W * H * 7);
    assert_true(total < (uint64_t)W * H * 40);
    assert_int_equal(fwd[0], (uint64_t)W * 7);    /* the top row sees only the black background */
    for (y = 0; y < H; y++)
        if (fwd[y] > fwd[busiest])
            busiest = y;
    assert_true(fwd[busiest] > (uint64_t)W * 7 + 2 * 4);
    assert_int_equal(render_rays(ctx, H, rev, 1, b, W), total);
    for (y = 0; y < H; y++)
        assert_int_equal(fwd[y], rev[y]);
    assert_memory_equal(a, b, sizeof a);
}

static void test_radical(void **state)
{
    (void)state;
    assert_int_equal(sr_blur_radical(0, 5), 0);
    /* 1/5, 2/5, then 1/25 + 1/5 = 6/25 for k = 6 = 11 in base 5 */
    SR_ASSERT_NEAR(sr_blur_radical(1, 5) / 4294967296.0, 0.2, 1e-9);
    SR_ASSERT_NEAR(sr_blur_radical(2, 5) / 4294967296.0, 0.4, 1e-9);
    SR_ASSERT_NEAR(sr_blur_radical(6, 5) / 4294967296.0, 6.0 / 25, 1e-9);
    SR_ASSERT_NEAR(sr_blur_radical(8, 7) / 4294967296.0, 8.0 / 49, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_batches),
        cmocka_unit_test(test_threshold_is_povrays),
        cmocka_unit_test(test_variance_0_never_stops),
        cmocka_unit_test(test_minimum),
        cmocka_unit_test(test_render_variance_0_exact),
        cmocka_unit_test(test_render_flat_stops_at_first_batch),
        cmocka_unit_test(test_render_edges_take_more),
        cmocka_unit_test(test_radical),
    };
    return cmocka_run_group_tests_name(SR_FIXED ? "blur (fixed)" : "blur (float)", tests, NULL, NULL);
}
