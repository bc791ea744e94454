/* test_worker_layout.c - the sr_worker contract (include/scanray/scanray.h):
 * SR_WORKER_LAYOUT stamps SR_MAX_LIGHTS, SR_ENABLE_AREA_LIGHTS and
 * SR_MAX_ADAPTIVE_SIZE, so a program compiled with other values than the
 * core has another stamp (the worker's render state is in the block, sized
 * to the scene, so sr_worker itself is the same few dozen bytes in every
 * configuration). This file is built with the core's flags;
 * worker_app.c is built three times with other -D flags (Makefile) and
 * linked with the public archive, like an application. Asserted: the
 * core's sr_worker_init accepts this unit's worker and refuses each other
 * one with SR_ERR_ARG, writing nothing but w->layout; sr_render_line and
 * sr_render then refuse the worker; a slot the context has not got
 * (cfg.workers) is refused too, and each slot renders the same bytes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "worker_app.h"

static unsigned char block[64 * 1024] __attribute__((aligned(8)));

static const char scene[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0, 1, -4> look_at <0, 0.5, 0> }\n"
    "light_source { <-3, 6, -4> color rgb 1 area_light 2*x, 2*z, 3, 3 adaptive 1 }\n"
    "plane { y, 0 pigment { color rgb 0.8 } }\n"
    "sphere { <0, 0.5, 0>, 0.5 pigment { color rgb <1, 0.2, 0.1> } }\n";

static const sr_context *make_ctx(void)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    cfg.width = SR_APP_MAX_WIDTH;
    cfg.height = 4;
    assert_int_equal(sr_create(&ctx, block, sizeof block, &cfg, scene, sizeof scene - 1, "t.pov", &err), SR_OK);
    return ctx;
}

static void test_same_flags_accepted(void **state)
{
    const sr_context *ctx = make_ctx();
    sr_worker w;
    uint8_t row[SR_APP_MAX_WIDTH * 3];
    (void)state;
    memset(&w, 0xAB, sizeof w);
    assert_int_equal(sr_worker_init(&w), SR_OK);
    assert_int_equal(w.layout, SR_WORKER_LAYOUT);
    assert_int_equal(w.stats.pixels, 0);                     /* zeroed */
    assert_int_equal(sr_render_line(ctx, &w, 0, row), SR_OK);
    assert_int_equal(w.stats.pixels, SR_APP_MAX_WIDTH);
}

static void check_refused(sr_app_result r)
{
    /* the premise: this application really sees another worker */
    assert_true(r.layout != SR_WORKER_LAYOUT);
    assert_int_equal(r.init, SR_ERR_ARG);
    assert_int_equal(r.bytes_changed, 0);
    assert_int_equal(r.line, SR_ERR_ARG);
}

struct align_u64 { char c; uint64_t u; };

/* one light fewer: with the default limits and 8-byte aligned uint64_t
 * (x86-64, ARM EABI) sizeof(sr_worker) stays the same (the padding absorbs
 * the 4 bytes) while the fields after last_occluder move, so only the
 * layout stamp tells */
static void test_other_max_lights_refused(void **state)
{
    sr_app_result r = app_lights_try(make_ctx());
    (void)state;
    if (SR_MAX_LIGHTS == 16 && SR_ENABLE_AREA_LIGHTS && SR_MAX_ADAPTIVE_SIZE == 129 &&
        offsetof(struct align_u64, u) == 8)
        assert_int_equal(r.size, sizeof(sr_worker));
    check_refused(r);
}

/* no area lights: the same size of worker, another stamp */
static void test_area_lights_off_refused(void **state)
{
    sr_app_result r = app_noarea_try(make_ctx());
    (void)state;
    assert_int_equal(r.size, sizeof(sr_worker));
    check_refused(r);
}

/* cfg.workers areas: slots 0..workers-1 render the same bytes, any other
 * slot is refused before anything is written */
static void test_slots(void **state)
{
    static unsigned char blk2[64 * 1024] __attribute__((aligned(8)));
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *one, *three;
    sr_error err;
    sr_worker w;
    uint8_t row0[SR_APP_MAX_WIDTH * 3], row[SR_APP_MAX_WIDTH * 3];
    uint32_t s;
    (void)state;
    cfg.width = SR_APP_MAX_WIDTH;
    cfg.height = 4;
    assert_int_equal(sr_create(&one, block, sizeof block, &cfg, scene, sizeof scene - 1, "t.pov", &err), SR_OK);
    cfg.workers = 3;
    assert_int_equal(sr_create(&three, blk2, sizeof blk2, &cfg, scene, sizeof scene - 1, "t.pov", &err), SR_OK);
    /* each area is one light's cache and the 3x3 adaptive memo, twice */
    assert_true(sr_worker_bytes(one) >= sizeof(uint32_t) + 2 * 2);
    /* two more areas, in the room the parse released or above it */
    assert_true(sr_memory_used(three) >= sr_memory_used(one));
    assert_true(sr_memory_used(three) <= sr_memory_used(one) + 2 * sr_worker_bytes(one));
    assert_int_equal(sr_worker_init(&w), SR_OK);
    assert_int_equal(w.slot, 0);
    assert_int_equal(sr_render_line(one, &w, 2, row0), SR_OK);
    for (s = 0; s < 3; s++) {
        assert_int_equal(sr_worker_init(&w), SR_OK);
        w.slot = s;
        memset(row, 0, sizeof row);
        assert_int_equal(sr_render_line(three, &w, 2, row), SR_OK);
        assert_memory_equal(row, row0, sizeof row);
    }
    w.slot = 1;
    assert_int_equal(sr_render_line(one, &w, 2, row), SR_ERR_ARG);
    w.slot = 3;
    assert_int_equal(sr_render_line(three, &w, 2, row), SR_ERR_ARG);
    assert_int_equal(w.stats.pixels, SR_APP_MAX_WIDTH);     /* only slot 2's row */
    cfg.workers = -1;
    assert_int_equal(sr_create(&three, blk2, sizeof blk2, &cfg, scene, sizeof scene - 1, "t.pov", &err), SR_ERR_ARG);
}

static void test_other_adaptive_size_refused(void **state)
{
    (void)state;
    check_refused(app_adaptive_try(make_ctx()));
}

/* a worker sr_worker_init never accepted is refused by sr_render too */
static void test_render_refuses_unchecked_worker(void **state)
{
    const sr_context *ctx = make_ctx();
    sr_worker w;
    uint8_t row[SR_APP_MAX_WIDTH * 3];
    sr_sink sink;
    (void)state;
    memset(&sink, 0, sizeof sink);
    memset(&w, 0, sizeof w);
    assert_int_equal(sr_render(ctx, &w, row, &sink, 0, 4), SR_ERR_ARG);
    assert_int_equal(sr_worker_init_checked(&w, sizeof w + 8, SR_WORKER_LAYOUT), SR_ERR_ARG);
    assert_int_equal(sr_render(ctx, &w, row, &sink, 0, 4), SR_ERR_ARG);
    assert_int_equal(sr_worker_init(&w), SR_OK);
    assert_int_equal(sr_render(ctx, &w, row, &sink, 0, 4), SR_OK);
    assert_int_equal(w.stats.pixels, 4 * SR_APP_MAX_WIDTH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_flags_accepted),
        cmocka_unit_test(test_other_max_lights_refused),
        cmocka_unit_test(test_area_lights_off_refused),
        cmocka_unit_test(test_other_adaptive_size_refused),
        cmocka_unit_test(test_render_refuses_unchecked_worker),
        cmocka_unit_test(test_slots),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
