/* test_memory.c - the caller's memory block (src/arena.c, src/context.c):
 * every block smaller than what a scene needs fails cleanly with
 * SR_ERR_NOMEM and a message, without writing past the block; exactly the
 * size sr_memory_used reports succeeds; bad arguments give SR_ERR_ARG; the
 * context never allocates or writes outside its block after sr_create, and
 * two contexts in two blocks share nothing.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "sr_test.h"

#define W 24
#define H 16
#define CANARY 0xA5
#define GUARD 256

/* Blocks with room for a guard zone after the part handed to sr_create. */
static sr_test_block blk_a, blk_b, blk_c;

/* A scene that exercises every allocation: declarations, an area light
 * (its weight tables), planes, enough bounded objects for a BVH and
 * materials. */
static const char *scene =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "#include \"colors.inc\"\n"
    "#declare Cam_Pos = <0, 2.5, -9>;\n"
    "#declare Ball_Finish = finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 60 }\n"
    "#declare Floor_Tex = texture { pigment { color rgb <0.8, 0.78, 0.72> } finish { diffuse 0.8 } }\n"
    "camera { location Cam_Pos look_at <0, 1, 0> }\n"
    "background { color rgb <0.05, 0.07, 0.12> }\n"
    "light_source { <-5, 9, -5> color White area_light 4*x, 4*z, 5, 3 }\n"
    "light_source { <5, 9, -5> color rgb 0.3 area_light 2*x, 2*z, 3, 3 adaptive 1 }\n"
    "plane { y, 0 texture { Floor_Tex } }\n"
    "plane { z, 20 pigment { color rgb 0.2 } }\n"
    "sphere { <-1.9, 1, -3>, 1 pigment { color Red } finish { Ball_Finish } }\n"
    "sphere { <0.6, 1, 1>, 1 pigment { color Green } finish { Ball_Finish reflection 0.3 } }\n"
    "sphere { <3.4, 1, 6>, 1 pigment { color Blue } finish { Ball_Finish } }\n"
    "sphere { <-3, 0.3, 0>, 0.3 pigment { color Yellow } }\n"
    "sphere { <-2, 0.3, 1>, 0.3 pigment { color Cyan } }\n"
    "sphere { <-1, 0.3, 2>, 0.3 pigment { color Magenta } }\n"
    "box { <1, 0, -2>, <1.5, 0.5, -1.5> pigment { color Orange } }\n"
    "box { <2, 0, -2>, <2.5, 0.8, -1.5> pigment { color Gold } }\n"
    "box { <3, 0, -2>, <3.5, 1.1, -1.5> pigment { color Gray50 } }\n";

static const char *scene2 =
    "camera { location <1, 3, -6> look_at 0 angle 50 }\n"
    "light_source { <2, 8, -3> color rgb <1, 0.8, 0.6> }\n"
    "plane { y, -1 pigment { color rgb <0.3, 0.5, 0.3> } finish { reflection 0.2 } }\n"
    "box { <-1, -1, -1>, <1, 1, 1> pigment { color rgb <0.9, 0.2, 0.2> } finish { specular 0.6 } }\n";

static sr_config cfg_wh(int w, int h)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = w;
    cfg.height = h;
    return cfg;
}

static sr_status create_in(sr_test_block *b, size_t size, const char *text, sr_context **ctx, sr_error *err)
{
    sr_config cfg = cfg_wh(W, H);
    return sr_create(ctx, b->bytes, size, &cfg, text, strlen(text), "mem.pov", err);
}

static size_t used_by(const char *text)
{
    sr_context *ctx = NULL;
    sr_error err;
    assert_int_equal(create_in(&blk_a, sizeof blk_a.bytes, text, &ctx, &err), SR_OK);
    return sr_memory_used(ctx);
}

static sr_context *ctx_in(sr_test_block *b, const char *text)
{
    sr_context *ctx = NULL;
    sr_error err;
    assert_int_equal(create_in(b, sizeof b->bytes, text, &ctx, &err), SR_OK);
    return ctx;
}

static void fill_guard(sr_test_block *b, size_t from)
{
    memset(b->bytes + from, CANARY, GUARD);
}

static void check_guard(const sr_test_block *b, size_t from)
{
    size_t i;
    for (i = 0; i < GUARD; i++)
        if (b->bytes[from + i] != CANARY) {
            print_error("byte %u past a %u-byte block was written\n", (unsigned)i, (unsigned)from);
            fail();
        }
}

static void render_image(sr_context *ctx, uint8_t *img)
{
    sr_worker w;
    int y;
    sr_worker_init(&w);
    for (y = 0; y < H; y++)
        assert_int_equal(sr_render_line(ctx, &w, y, img + (size_t)y * W * 3), SR_OK);
}

/* ---- the exact size ---------------------------------------------------- */

static void test_used_size_is_enough(void **state)
{
    size_t used = used_by(scene);
    sr_context *ctx = NULL;
    sr_error err;
    static uint8_t a[W * H * 3], b[W * H * 3];
    (void)state;
    assert_true(used > 0 && used < sizeof blk_a.bytes - GUARD);
    assert_int_equal(used % 8, 0);              /* 8-byte allocations from an 8-aligned block */
    render_image(ctx_in(&blk_c, scene), a);
    /* exactly `used` bytes: it works, uses all of it, renders the same */
    fill_guard(&blk_b, used);
    assert_int_equal(create_in(&blk_b, used, scene, &ctx, &err), SR_OK);
    assert_int_equal(sr_memory_used(ctx), used);
    render_image(ctx, b);
    assert_memory_equal(a, b, sizeof a);
    check_guard(&blk_b, used);
    assert_int_equal(sr_memory_used(ctx), used);  /* rendering allocated nothing */
    assert_int_equal(sr_memory_used(NULL), 0);
}

/* A block that does not start on 8 bytes loses up to 7 to alignment. */
static void test_unaligned_block(void **state)
{
    size_t used = used_by(scene);
    int k;
    (void)state;
    for (k = 1; k < 8; k++) {
        sr_config cfg = cfg_wh(W, H);
        sr_context *ctx = NULL;
        sr_error err;
        size_t skip = (size_t)(8 - k);
        unsigned char *mem = blk_b.bytes + k;
        assert_int_equal(sr_create(&ctx, mem, used + skip, &cfg, scene, strlen(scene), "mem.pov", &err), SR_OK);
        assert_int_equal((uintptr_t)ctx % 8, 0);
        assert_int_equal(sr_memory_used(ctx), used + skip);
        ctx = NULL;
        assert_int_equal(sr_create(&ctx, mem, used + skip - 1, &cfg, scene, strlen(scene), "mem.pov", &err),
                         SR_ERR_NOMEM);
        assert_null(ctx);
    }
}

/* ---- every smaller size ------------------------------------------------ */

static void check_too_small(const char *text, size_t used)
{
    size_t size;
    for (size = 0; size < used; size++) {
        sr_context *ctx = (sr_context *)&blk_c;     /* must become NULL */
        sr_error err;
        sr_status st;
        memset(&err, 0x55, sizeof err);
        fill_guard(&blk_b, size);
        st = create_in(&blk_b, size, text, &ctx, &err);
        if (st != SR_ERR_NOMEM && st != SR_ERR_ARG) {
            print_error("%u of %u bytes: %s (%s)\n", (unsigned)size, (unsigned)used, sr_strerror(st),
                        st == SR_OK ? "" : err.msg);
            fail();
        }
        assert_null(ctx);
        assert_int_equal(err.status, st);
        assert_true(memchr(err.msg, '\0', sizeof err.msg) != NULL);
        assert_true(err.msg[0] != '\0');
        SR_ASSERT_CONTAINS(err.msg, "memory");
        assert_string_equal(err.file, "mem.pov");
        check_guard(&blk_b, size);
    }
}

static void test_every_smaller_block_fails_cleanly(void **state)
{
    (void)state;
    check_too_small(scene, used_by(scene));
    check_too_small(scene2, used_by(scene2));
    check_too_small("", used_by(""));
}

/* After a failure the same block is good for a successful create. */
static void test_block_reuse_after_failure(void **state)
{
    size_t used = used_by(scene);
    sr_context *ctx = NULL;
    sr_error err;
    (void)state;
    assert_int_equal(create_in(&blk_b, used / 2, scene, &ctx, &err), SR_ERR_NOMEM);
    assert_null(ctx);
    assert_int_equal(create_in(&blk_b, used, scene, &ctx, &err), SR_OK);
    assert_non_null(ctx);
    assert_int_equal(err.status, SR_OK);
    assert_string_equal(err.msg, "");
}

/* The row sr_render fills is the caller's, not the block's: the block a
 * scene needs does not depend on the image size. */
static void test_used_does_not_depend_on_image_size(void **state)
{
    sr_context *ctx = NULL;
    sr_error err;
    sr_config c1 = cfg_wh(32, 10), c2 = cfg_wh(1001, 10), c3 = cfg_wh(32, 700);
    size_t u1, u2, u3;
    (void)state;
    assert_int_equal(sr_create(&ctx, blk_a.bytes, sizeof blk_a.bytes, &c1, scene, strlen(scene), "m", &err), SR_OK);
    u1 = sr_memory_used(ctx);
    assert_int_equal(sr_create(&ctx, blk_a.bytes, sizeof blk_a.bytes, &c2, scene, strlen(scene), "m", &err), SR_OK);
    u2 = sr_memory_used(ctx);
    assert_int_equal(sr_create(&ctx, blk_a.bytes, sizeof blk_a.bytes, &c3, scene, strlen(scene), "m", &err), SR_OK);
    u3 = sr_memory_used(ctx);
    assert_int_equal(u2, u1);                       /* nor the width */
    assert_int_equal(u3, u1);                       /* the height costs nothing */
}

/* ---- bad arguments ----------------------------------------------------- */

static void expect_arg(sr_status st, const sr_error *err)
{
    assert_int_equal(st, SR_ERR_ARG);
    assert_int_equal(err->status, SR_ERR_ARG);
    assert_true(err->msg[0] != '\0');
}

static void test_bad_arguments(void **state)
{
    sr_config cfg = cfg_wh(W, H), bad;
    sr_context *ctx;
    sr_error err;
    const size_t n = sizeof blk_a.bytes;
    (void)state;
    ctx = (sr_context *)&blk_c;
    expect_arg(sr_create(&ctx, NULL, n, &cfg, scene, strlen(scene), "m", &err), &err);
    assert_null(ctx);
    expect_arg(sr_create(NULL, blk_a.bytes, n, &cfg, scene, strlen(scene), "m", &err), &err);
    ctx = (sr_context *)&blk_c;
    expect_arg(sr_create(&ctx, blk_a.bytes, n, NULL, scene, strlen(scene), "m", &err), &err);
    assert_null(ctx);
    expect_arg(sr_create(&ctx, blk_a.bytes, n, &cfg, NULL, 5, "m", &err), &err);
    bad = cfg_wh(0, H);
    expect_arg(sr_create(&ctx, blk_a.bytes, n, &bad, scene, strlen(scene), "m", &err), &err);
    bad = cfg_wh(W, -1);
    expect_arg(sr_create(&ctx, blk_a.bytes, n, &bad, scene, strlen(scene), "m", &err), &err);
    bad = cfg_wh(SR_MAX_IMAGE_SIZE + 1, H);
    expect_arg(sr_create(&ctx, blk_a.bytes, n, &bad, scene, strlen(scene), "m", &err), &err);
    bad = cfg_wh(W, SR_MAX_IMAGE_SIZE + 1);
    expect_arg(sr_create(&ctx, blk_a.bytes, n, &bad, scene, strlen(scene), "m", &err), &err);
    bad = cfg_wh(W, H);
    bad.gamma_milli = 10001u;
    expect_arg(sr_create(&ctx, blk_a.bytes, n, &bad, scene, strlen(scene), "m", &err), &err);
    /* the largest image is allowed (its line must fit in the block) */
    bad = cfg_wh(SR_MAX_IMAGE_SIZE, SR_MAX_IMAGE_SIZE);
    assert_int_equal(sr_create(&ctx, blk_a.bytes, n, &bad, "", 0, "m", &err), SR_OK);
    /* no error struct: still a clean status, either way */
    assert_int_equal(sr_create(&ctx, NULL, n, &cfg, scene, strlen(scene), "m", NULL), SR_ERR_ARG);
    assert_int_equal(sr_create(&ctx, blk_a.bytes, 16, &cfg, scene, strlen(scene), "m", NULL), SR_ERR_NOMEM);
    assert_int_equal(sr_create(&ctx, blk_a.bytes, n, &cfg, "torus {}", 8, "m", NULL), SR_ERR_UNSUPPORTED);
    assert_int_equal(sr_create(&ctx, blk_a.bytes, n, &cfg, scene, strlen(scene), "m", NULL), SR_OK);
    /* sr_strerror: one message per code, never NULL */
    {
        int s;
        for (s = 0; s <= SR_STATUS_COUNT + 3; s++) {
            assert_non_null(sr_strerror((sr_status)s));
            assert_true(sr_strerror((sr_status)s)[0] != '\0');
        }
        assert_string_equal(sr_strerror(SR_OK), "ok");
        assert_true(strcmp(sr_strerror(SR_ERR_NOMEM), sr_strerror(SR_ERR_ARG)) != 0);
    }
}

/* ---- two contexts ------------------------------------------------------ */

static void test_two_contexts_side_by_side(void **state)
{
    static uint8_t solo1[W * H * 3], solo2[W * H * 3], rowa[W * 3], rowb[W * 3];
    size_t u1 = used_by(scene), u2 = used_by(scene2);
    sr_context *a = NULL, *b = NULL;
    sr_error err;
    sr_worker wa, wb;
    int y;
    (void)state;
    /* reference images, each alone */
    render_image(ctx_in(&blk_c, scene), solo1);
    render_image(ctx_in(&blk_c, scene2), solo2);
    memset(blk_c.bytes, 0, sizeof blk_c.bytes);
    /* two blocks, two scenes, exactly sized, rendered row by row in turn;
     * the guard after each block stays intact */
    fill_guard(&blk_a, u1);
    fill_guard(&blk_b, u2);
    assert_int_equal(create_in(&blk_a, u1, scene, &a, &err), SR_OK);
    assert_int_equal(create_in(&blk_b, u2, scene2, &b, &err), SR_OK);
    sr_worker_init(&wa);
    sr_worker_init(&wb);
    for (y = 0; y < H; y++) {
        assert_int_equal(sr_render_line(a, &wa, y, rowa), SR_OK);
        assert_int_equal(sr_render_line(b, &wb, H - 1 - y, rowb), SR_OK);
        assert_memory_equal(rowa, solo1 + (size_t)y * W * 3, sizeof rowa);
        assert_memory_equal(rowb, solo2 + (size_t)(H - 1 - y) * W * 3, sizeof rowb);
    }
    check_guard(&blk_a, u1);
    check_guard(&blk_b, u2);
    /* the same scene twice: the same bytes; and b's worker in a's render
     * changes nothing either */
    assert_int_equal(create_in(&blk_b, u1, scene, &b, &err), SR_OK);
    for (y = 0; y < H; y++) {
        assert_int_equal(sr_render_line(a, &wb, y, rowa), SR_OK);
        assert_int_equal(sr_render_line(b, &wa, y, rowb), SR_OK);
        assert_memory_equal(rowa, rowb, sizeof rowa);
        assert_memory_equal(rowa, solo1 + (size_t)y * W * 3, sizeof rowa);
    }
}

/* A context does not depend on the scene text after sr_create: the text
 * can be overwritten (or freed) and the render stays the same. */
static void test_context_does_not_keep_the_text(void **state)
{
    static uint8_t a[W * H * 3], b[W * H * 3];
    size_t len = strlen(scene);
    char *copy = malloc(len);
    sr_context *ctx = NULL;
    sr_error err;
    sr_config cfg = cfg_wh(W, H);
    (void)state;
    assert_non_null(copy);
    memcpy(copy, scene, len);                    /* not NUL-terminated */
    assert_int_equal(sr_create(&ctx, blk_a.bytes, sizeof blk_a.bytes, &cfg, copy, len, "mem.pov", &err), SR_OK);
    render_image(ctx, a);
    memset(copy, 'x', len);
    free(copy);
    render_image(ctx, b);
    assert_memory_equal(a, b, sizeof a);
}

/* ---- what the block holds ------------------------------------------------ */

/* text with `lights` point lights, in a malloc'd buffer */
static char *scene_with_lights(int lights, int declares)
{
    size_t cap = 4096 + (size_t)lights * 64 + (size_t)declares * 48;
    char *t = malloc(cap);
    size_t n = 0;
    int i;
    assert_non_null(t);
    for (i = 0; i < declares; i++)
        n += (size_t)snprintf(t + n, cap - n, "#declare V%d = <%d, 1, 2>;\n", i, i);
    n += (size_t)snprintf(t + n, cap - n, "camera { location <0, 2, -6> look_at 0 }\n");
    for (i = 0; i < lights; i++)
        n += (size_t)snprintf(t + n, cap - n, "light_source { <%d, 8, -4> color rgb 0.2 }\n", i - lights / 2);
    snprintf(t + n, cap - n, "plane { y, 0 pigment { color rgb 0.8 } }\nsphere { 0, 1 pigment { color rgb 1 } }\n");
    return t;
}

static size_t used_with(const char *text, int workers)
{
    sr_config cfg = cfg_wh(W, H);
    sr_context *ctx = NULL;
    sr_error err;
    cfg.workers = workers;
    assert_int_equal(sr_create(&ctx, blk_a.bytes, sizeof blk_a.bytes, &cfg, text, strlen(text), "m", &err), SR_OK);
    return sr_memory_used(ctx);
}

/* Lights are allocated by count: each costs about one sr_light (its node
 * while parsing, its entry after), and a scene without lights does not pay
 * for SR_MAX_LIGHTS of them. */
static void test_lights_by_count(void **state)
{
    char *t0 = scene_with_lights(0, 0), *t1 = scene_with_lights(1, 0), *t9 = scene_with_lights(9, 0);
    size_t u0 = used_with(t0, 1), u1 = used_with(t1, 1), u9 = used_with(t9, 1);
    (void)state;
    /* each light costs at least its entry: none are reserved up front
     * (the context alone has long outgrown 16 sr_light, so the absolute
     * size of u0 says nothing) */
    assert_true(u1 - u0 >= sizeof(sr_light));
    assert_true(u9 - u1 >= 8 * sizeof(sr_light));
    /* 8 more lights: 8 nodes, 8 entries, 8 cache words, their text in the
     * declaration table's sizing: well under 3 sr_light each */
    assert_true(u9 - u1 <= 8 * 3 * sizeof(sr_light));
    free(t0);
    free(t1);
    free(t9);
}

/* The parse's state (its #declare table above all) is released when the
 * parse ends: what sr_create allocates after it -- here 200 worker areas --
 * goes into that room, so the block a scene needs does not grow. Areas
 * beyond that room add only what does not fit in it. */
static void test_parser_state_is_released(void **state)
{
    char *plain = scene_with_lights(1, 0), *decl = scene_with_lights(1, 300);
    sr_config cfg = cfg_wh(W, H);
    sr_context *ctx = NULL;
    sr_error err;
    size_t area;
    (void)state;
    assert_int_equal(sr_create(&ctx, blk_a.bytes, sizeof blk_a.bytes, &cfg, plain, strlen(plain), "m", &err), SR_OK);
    area = sr_worker_bytes(ctx);
    assert_true(area >= sizeof(uint32_t));          /* one light's occluder cache */
    /* 300 declarations take far more than 200 areas */
    assert_true(used_with(decl, 1) - used_with(plain, 1) > 200 * area);
    assert_int_equal(used_with(decl, 200), used_with(decl, 1));
    /* 2000 areas outgrow the room: only the part above it is added */
    assert_true(used_with(plain, 2000) > used_with(plain, 1));
    assert_true(used_with(plain, 2000) < used_with(plain, 1) + 1999 * area);
    free(plain);
    free(decl);
}

/* SR_ERR_NOMEM says how many bytes were given and at least how many are
 * needed: more than given, never more than the scene's real need. */
static void test_nomem_names_bytes_needed(void **state)
{
    size_t used = used_by(scene), sizes[3], i;
    (void)state;
    sizes[0] = used - 1;       /* the last allocation is short: "at least `used`" */
    sizes[1] = used / 2;
    sizes[2] = 600;
    for (i = 0; i < 3; i++) {
        sr_context *ctx = NULL;
        sr_error err;
        char given[32];
        const char *at;
        unsigned long need;
        assert_int_equal(create_in(&blk_b, sizes[i], scene, &ctx, &err), SR_ERR_NOMEM);
        snprintf(given, sizeof given, "%lu bytes given", (unsigned long)sizes[i]);
        SR_ASSERT_CONTAINS(err.msg, given);
        at = strstr(err.msg, "at least ");
        assert_non_null(at);
        need = strtoul(at + 9, NULL, 10);
        assert_true(need > sizes[i]);
        assert_true(need <= used);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_used_size_is_enough),
        cmocka_unit_test(test_unaligned_block),
        cmocka_unit_test(test_every_smaller_block_fails_cleanly),
        cmocka_unit_test(test_block_reuse_after_failure),
        cmocka_unit_test(test_used_does_not_depend_on_image_size),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_two_contexts_side_by_side),
        cmocka_unit_test(test_context_does_not_keep_the_text),
        cmocka_unit_test(test_lights_by_count),
        cmocka_unit_test(test_parser_state_is_released),
        cmocka_unit_test(test_nomem_names_bytes_needed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
