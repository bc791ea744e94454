/* test_plan.c - src/plan.c: the frame's worst case known at load, the cap
 * on it and the budgets.
 *
 * The worst case is checked against an independent count (the formula of
 * plan.c's header), the
 * counters of real renders never exceed it, its saturation at UINT64_MAX on
 * the largest frame every knob allows, the refusal's text and position, and
 * budgets: worst <= budget, settings that only grow with the budget, a
 * budget below the least refused, a cycle budget weighed per kind.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"

static sr_test_block blk;

/* 16 area lights of 257x257, blur_samples 16383, a perfect mirror and
 * max_trace_level 256: every knob at its cap. The lights start on line 3. */
static char hostile[4096];
static const char *hostile_scene(void)
{
    size_t n = 0;
    int i;
    n += (size_t)snprintf(hostile + n, sizeof hostile - n,
                          "global_settings { max_trace_level 256 }\n"
                          "camera { location <0, 1, -5> look_at 0 aperture 0.5 focal_point 0 blur_samples 16383 }\n");
    for (i = 0; i < 16; i++)
        n += (size_t)snprintf(hostile + n, sizeof hostile - n,
                              "light_source { <%d, 5, -3> color rgb 0.1 area_light 2*x, 2*z, 257, 257 }\n", i - 8);
    snprintf(hostile + n, sizeof hostile - n,
             "sphere { 0, 1 finish { reflection 1 } }\nplane { y, -1 finish { reflection 1 } }\n");
    return hostile;
}

static sr_config cfg_of(int w, int h)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = w;
    cfg.height = h;
    return cfg;
}

static void test_worst_case_saturates(void **state)
{
    sr_config cfg = cfg_of(SR_MAX_IMAGE_SIZE, SR_MAX_IMAGE_SIZE);
    sr_context *ctx = NULL;
    sr_error err;
    sr_plan plan;
    /* the independent count: P (1 + (D - 1) + D S), D = 256 (reflection 1
     * never falls below the bailout), S = 16 x 257^2: 4.4e12 a pixel fits
     * 64 bits, the frame (x 16384^2) does not */
    uint64_t p = 16383, d = 256, s = 16u * 257u * 257u;
    uint64_t per_pixel = p * (1 + (d - 1) + d * s);
    double frame = (double)per_pixel * SR_MAX_IMAGE_SIZE * SR_MAX_IMAGE_SIZE;
    (void)state;
    cfg.max_rays = UINT64_MAX;       /* no limit: load it, never render it */
    assert_int_equal(sr_test_create_cfg(&blk, hostile_scene(), &cfg, &ctx, &err), SR_OK);
    sr_get_plan(ctx, &plan);
    assert_true(frame > 1.9e19);
    assert_true(plan.worst_rays == UINT64_MAX);
    assert_true(plan.worst_rays_per_pixel == per_pixel);
    assert_true(plan.worst_primary_per_pixel == 16383u);
    assert_true(plan.worst_reflection_per_pixel == 16383u * 255u);
    assert_true(plan.worst_shadow_per_pixel == p * d * s);
    assert_int_equal(plan.budget_reduced, 0);
    assert_int_equal(plan.budget_grid_n1, 257);
    assert_int_equal(plan.budget_blur, 16383);
    assert_int_equal(plan.budget_depth, 256);
}

static void test_hostile_refused_with_knobs(void **state)
{
    sr_config cfg = cfg_of(1, 1);
    sr_context *ctx = NULL;
    sr_error err;
    (void)state;
    /* default limit (max_rays 0 = SR_DEFAULT_MAX_RAYS) */
    assert_int_equal(sr_test_create_cfg(&blk, hostile_scene(), &cfg, &ctx, &err), SR_ERR_LIMIT);
    assert_null(ctx);
    SR_ASSERT_CONTAINS(err.msg, "the frame needs up to 4.4e12 rays (1x1 pixels, 16 area lights of 257x257, "
                                "blur_samples 16383, 255 reflections (max_trace_level 256)); the limit is 1e9");
    assert_int_equal(err.line, 3);   /* the first of the largest lights */
    assert_int_equal(err.col, 1);
    /* the limit written with two significant digits, rounded half up */
    cfg.max_rays = 1250000;
    assert_int_equal(sr_test_create_cfg(&blk, hostile_scene(), &cfg, &ctx, &err), SR_ERR_LIMIT);
    SR_ASSERT_CONTAINS(err.msg, "the limit is 1.3e6 (");
    cfg.max_rays = 99999;
    assert_int_equal(sr_test_create_cfg(&blk, hostile_scene(), &cfg, &ctx, &err), SR_ERR_LIMIT);
    SR_ASSERT_CONTAINS(err.msg, "the limit is 99999 (");
    cfg.max_rays = 996000;
    assert_int_equal(sr_test_create_cfg(&blk, hostile_scene(), &cfg, &ctx, &err), SR_ERR_LIMIT);
    SR_ASSERT_CONTAINS(err.msg, "the limit is 1e6 (");
}

/* Scenes whose counters meet their worst case in different ways. */
static const char *const scenes[] = {
    "camera { location <0, 2.5, -9> look_at <0, 1, 0> }\n"
    "light_source { <-5, 9, -5> color rgb 1 area_light 4*x, 4*z, 5, 3 jitter }\n"
    "light_source { <5, 9, -5> color rgb 0.5 area_light 2*x, 2*z, 9, 9 adaptive 0 }\n"
    "light_source { <0, 9, 5> color rgb 0.3 shadowless }\n"
    "plane { y, 0 pigment { color rgb 0.8 } finish { reflection 0.3 } }\n"
    "sphere { <-1.9, 1, -3>, 1 pigment { color rgb <0.85, 0.12, 0.08> } finish { reflection 0.9 } }\n"
    "box { <2, 0, -1>, <3, 2, 0> pigment { color rgb <0.2, 0.3, 0.9> } }\n",
    "camera { location <0, 2, -6> look_at <0, 0.5, 0> aperture 0.6 blur_samples 19 focal_point <0, 0.5, 0> }\n"
    "light_source { <-3, 6, -4> color rgb 1 area_light 2*x, 2*z, 4, 4 circular orient }\n"
    "plane { y, 0 pigment { color rgb 0.8 } }\n"
    "sphere { <0, 1, 0>, 1 pigment { color rgb 1 } finish { reflection 0.5 } }\n",
};

#define W 16
#define H 12

static void render_all(const sr_context *ctx, sr_stats *st)
{
    static sr_worker w;
    uint8_t row[W * 3];
    int y;
    assert_int_equal(sr_worker_init(&w), SR_OK);
    for (y = 0; y < H; y++)
        assert_int_equal(sr_render_line(ctx, &w, y, row), SR_OK);
    *st = w.stats;
}

static void expect_within(const sr_plan *p, const sr_stats *st)
{
    uint64_t px = (uint64_t)W * H;
    assert_true(st->primary_rays <= p->worst_primary_per_pixel * px);
    assert_true(st->shadow_rays <= p->worst_shadow_per_pixel * px);
    assert_true(st->reflection_rays <= p->worst_reflection_per_pixel * px);
    assert_true(st->primary_rays + st->shadow_rays + st->reflection_rays <= p->worst_rays);
    assert_true(p->worst_rays == p->worst_rays_per_pixel * px);
    assert_true(p->least_rays <= p->worst_rays);
}

static void test_counted_never_above_worst(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        sr_context *ctx = sr_test_ctx(&blk, scenes[i], W, H);
        sr_plan p;
        sr_stats st;
        sr_get_plan(ctx, &p);
        render_all(ctx, &st);
        expect_within(&p, &st);
        assert_true(st.shadow_rays > 0 && st.reflection_rays > 0);
    }
}

static void test_budgets_fit_and_grow(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        sr_config cfg = cfg_of(W, H);
        sr_context *ctx = sr_test_ctx(&blk, scenes[i], W, H);
        sr_plan full, p, last;
        uint64_t b;
        int steps = 0;
        sr_get_plan(ctx, &full);
        memset(&last, 0, sizeof last);
        for (b = full.least_rays; b <= full.worst_rays + full.worst_rays / 4; b += full.worst_rays / 16 + 1) {
            sr_stats st;
            sr_error err;
            cfg.budget_rays = b;
            assert_int_equal(sr_test_create_cfg(&blk, scenes[i], &cfg, &ctx, &err), SR_OK);
            sr_get_plan(ctx, &p);
            assert_true(p.worst_rays <= b);
            assert_int_equal(p.budget_reduced, b < full.worst_rays);
            /* the same steps whatever the budget: a larger one never has less */
            assert_true(p.budget_blur >= last.budget_blur && p.budget_depth >= last.budget_depth);
            assert_true(p.budget_grid_n1 * p.budget_grid_n2 >= last.budget_grid_n1 * last.budget_grid_n2);
            render_all(ctx, &st);
            expect_within(&p, &st);
            last = p;
            steps++;
        }
        assert_true(steps >= 16);
        assert_int_equal(last.budget_blur, full.budget_blur);
        assert_int_equal(last.budget_depth, full.budget_depth);
    }
}

static void test_budget_below_least_refused(void **state)
{
    sr_config cfg = cfg_of(W, H);
    sr_context *ctx = sr_test_ctx(&blk, scenes[0], W, H);
    sr_error err;
    sr_plan full;
    (void)state;
    sr_get_plan(ctx, &full);
    /* two shadowed lights: the least is a pinhole ray and 2 shadow rays */
    assert_true(full.least_rays == (uint64_t)W * H * 3u);
    cfg.budget_rays = full.least_rays - 1;
    assert_int_equal(sr_test_create_cfg(&blk, scenes[0], &cfg, &ctx, &err), SR_ERR_LIMIT);
    SR_ASSERT_CONTAINS(err.msg, "at its least settings; the budget is");
    assert_true(err.line > 0);
}

static void test_cycle_budget(void **state)
{
    sr_config cfg = cfg_of(W, H);
    sr_context *ctx;
    sr_error err;
    sr_plan full, p;
    (void)state;
    cfg.cycles_per_ray[SR_RAY_PRIMARY] = 3000;
    cfg.cycles_per_ray[SR_RAY_SHADOW] = 1000;
    cfg.cycles_per_ray[SR_RAY_REFLECTION] = 2000;
    assert_int_equal(sr_test_create_cfg(&blk, scenes[1], &cfg, &ctx, &err), SR_OK);
    sr_get_plan(ctx, &full);
    assert_true(full.worst_cycles == (uint64_t)W * H * (3000u * full.worst_primary_per_pixel +
                                                         1000u * full.worst_shadow_per_pixel +
                                                         2000u * full.worst_reflection_per_pixel));
    cfg.budget_cycles = full.worst_cycles / 3;
    assert_int_equal(sr_test_create_cfg(&blk, scenes[1], &cfg, &ctx, &err), SR_OK);
    sr_get_plan(ctx, &p);
    assert_true(p.worst_cycles <= cfg.budget_cycles);
    assert_int_equal(p.budget_reduced, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_worst_case_saturates),
        cmocka_unit_test(test_hostile_refused_with_knobs),
        cmocka_unit_test(test_counted_never_above_worst),
        cmocka_unit_test(test_budgets_fit_and_grow),
        cmocka_unit_test(test_budget_below_least_refused),
        cmocka_unit_test(test_cycle_budget),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
