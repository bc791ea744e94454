/* test_order.c - src/order.c: the row orders and sr_render_ordered.
 *
 * Interlaced order must be a permutation of the band whose first eighth
 * (pass 0) already stands for every row, whose spans never reach past the
 * band or over a row drawn in an earlier pass, and whose rows carry exactly
 * the bytes of a top-down render.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <cmocka.h>

#include "sr_test.h"

#define MAXN 200
#define W 24
#define H 70

/* Every order is a permutation of y0..y1-1 for bands of 0..MAXN rows at
 * several offsets; outside the band sr_order_row says -1 and span 0. */
static void test_orders_are_permutations(void **state)
{
    int n, y0, i, o;
    (void)state;
    for (o = 0; o < 2; o++)
        for (y0 = 0; y0 < 20; y0 += 7)
            for (n = 0; n <= MAXN; n++) {
                static int seen[MAXN];
                memset(seen, 0, sizeof seen);
                for (i = 0; i < n; i++) {
                    int y = sr_order_row((sr_order)o, y0, y0 + n, i);
                    assert_true(y >= y0 && y < y0 + n);
                    seen[y - y0]++;
                    if (o == SR_ORDER_TOP_DOWN) {
                        assert_int_equal(y, y0 + i);
                        assert_int_equal(sr_order_span((sr_order)o, y0, y0 + n, i), 1);
                    }
                }
                for (i = 0; i < n; i++)
                    assert_int_equal(seen[i], 1);
                assert_int_equal(sr_order_row((sr_order)o, y0, y0 + n, n), -1);
                assert_int_equal(sr_order_row((sr_order)o, y0, y0 + n, -1), -1);
                assert_int_equal(sr_order_span((sr_order)o, y0, y0 + n, n), 0);
            }
}

/* The passes: rows 0, 8, 16, ... first, then 4 + 8k, 2 + 4k, 1 + 2k, each
 * pass in increasing order. */
static void test_interlaced_passes(void **state)
{
    static const int first[4] = { 0, 4, 2, 1 }, step[4] = { 8, 8, 4, 2 };
    int n;
    (void)state;
    for (n = 1; n <= MAXN; n++) {
        int i = 0, p;
        for (p = 0; p < 4; p++) {
            int r;
            for (r = first[p]; r < n; r += step[p], i++)
                assert_int_equal(sr_order_row(SR_ORDER_INTERLACED, 3, 3 + n, i), 3 + r);
        }
        assert_int_equal(i, n);
    }
}

/* The coarse preview: a row's span covers only rows no earlier pass drew
 * and stays in the band; after pass 0 (ceil(n/8) rows) every row of the
 * band is covered, and after the whole order every row holds its own
 * row (the last write to it is itself). */
static void test_interlaced_spans_cover_the_band(void **state)
{
    int n;
    (void)state;
    for (n = 1; n <= MAXN; n++) {
        static int owner[MAXN], drawn[MAXN];
        int i, r, pass0 = (n + 7) / 8;
        for (r = 0; r < n; r++)
            owner[r] = drawn[r] = -1;
        for (i = 0; i < n; i++) {
            int y = sr_order_row(SR_ORDER_INTERLACED, 0, n, i);
            int span = sr_order_span(SR_ORDER_INTERLACED, 0, n, i);
            assert_true(span >= 1 && y + span <= n);
            for (r = y; r < y + span; r++) {
                assert_int_equal(drawn[r], -1);     /* never over a finished row */
                owner[r] = y;
            }
            drawn[y] = 1;
            if (i == pass0 - 1)
                for (r = 0; r < n; r++)
                    assert_true(owner[r] >= 0 && owner[r] <= r && r - owner[r] < 8);
        }
        for (r = 0; r < n; r++)
            assert_int_equal(owner[r], r);
    }
}

typedef struct order_rec {
    int order, y0, y1, next, bad;
    int begins, ends, progress_last;
    sr_status end_status;
    uint8_t img[H][W * 3];
    int abort_after;           /* abort from lines after this many rows (-1: never) */
} order_rec;

static int or_begin(void *u, int w, int h, int y0, int y1)
{
    order_rec *r = u;
    r->begins++;
    if (w != W || h != H || y0 != r->y0 || y1 != r->y1)
        r->bad++;
    return 0;
}

static int or_lines(void *u, int y, int count, const uint8_t *rgb)
{
    order_rec *r = u;
    if (count != 1 || y != sr_order_row((sr_order)r->order, r->y0, r->y1, r->next))
        r->bad++;
    memcpy(r->img[y], rgb, W * 3);
    r->next++;
    return r->next == r->abort_after;
}

static void or_end(void *u, sr_status st)
{
    order_rec *r = u;
    r->ends++;
    r->end_status = st;
}

static void or_progress(void *u, int done, int total)
{
    order_rec *r = u;
    if (done != r->progress_last + 1 || done != r->next || total != r->y1 - r->y0)
        r->bad++;
    r->progress_last = done;
}

static const char *scene =
    "camera { location <0,1,-4> look_at 0 }\n"
    "light_source { <3,5,-4> rgb 1 area_light x, y, 3, 3 }\n"
    "plane { y, -1 pigment { rgb <0.6,0.7,0.8> } }\n"
    "sphere { 0, 1 pigment { rgb <1,0.4,0.2> } finish { specular 0.5 } }\n";

static sr_status render_into(const sr_context *ctx, order_rec *r, int order, int y0, int y1)
{
    static sr_worker w;
    static uint8_t row[W * 3];
    sr_sink s;
    memset(r, 0, sizeof *r);
    r->order = order;
    r->y0 = y0;
    r->y1 = y1;
    r->abort_after = -1;
    s.user = r;
    s.begin = or_begin;
    s.lines = or_lines;
    s.end = or_end;
    s.progress = or_progress;
    assert_int_equal(sr_worker_init(&w), SR_OK);
    return sr_render_ordered(ctx, &w, row, &s, y0, y1, (sr_order)order);
}

/* Interlaced bytes == top-down bytes == sr_render_line, for the whole
 * image and for bands, and the sink sees the order's rows in sequence. */
static void test_render_ordered_same_bytes(void **state)
{
    static sr_test_block b;
    static order_rec top, inter;
    static const int bands[][2] = { { 0, H }, { 5, 6 }, { 3, 40 }, { 61, H } };
    sr_context *ctx = sr_test_ctx(&b, scene, W, H);
    size_t k;
    (void)state;
    for (k = 0; k < sizeof bands / sizeof bands[0]; k++) {
        int y0 = bands[k][0], y1 = bands[k][1], y;
        assert_int_equal(render_into(ctx, &top, SR_ORDER_TOP_DOWN, y0, y1), SR_OK);
        assert_int_equal(render_into(ctx, &inter, SR_ORDER_INTERLACED, y0, y1), SR_OK);
        assert_int_equal(top.bad, 0);
        assert_int_equal(inter.bad, 0);
        assert_int_equal(inter.next, y1 - y0);
        assert_int_equal(inter.begins, 1);
        assert_int_equal(inter.ends, 1);
        assert_int_equal(inter.end_status, SR_OK);
        for (y = y0; y < y1; y++)
            assert_memory_equal(top.img[y], inter.img[y], W * 3);
    }
    /* and the image is not trivially uniform: rows differ */
    assert_memory_not_equal(top.img[0], top.img[H - 1], W * 3);
}

static void test_render_ordered_abort_and_arguments(void **state)
{
    static sr_test_block b;
    static order_rec r;
    static sr_worker w;
    static uint8_t row[W * 3];
    sr_context *ctx = sr_test_ctx(&b, scene, W, H);
    sr_sink s;
    (void)state;
    memset(&r, 0, sizeof r);
    r.order = SR_ORDER_INTERLACED;
    r.y1 = H;
    r.abort_after = 5;
    s.user = &r;
    s.begin = or_begin;
    s.lines = or_lines;
    s.end = or_end;
    s.progress = or_progress;
    assert_int_equal(sr_worker_init(&w), SR_OK);
    assert_int_equal(sr_render_ordered(ctx, &w, row, &s, 0, H, SR_ORDER_INTERLACED), SR_ERR_ABORTED);
    assert_int_equal(r.next, 5);
    assert_int_equal(r.ends, 1);
    assert_int_equal(r.end_status, SR_ERR_ABORTED);
    assert_int_equal(sr_render_ordered(ctx, &w, row, &s, 0, H, (sr_order)7), SR_ERR_ARG);
    assert_int_equal(sr_render_ordered(ctx, &w, row, &s, 0, H + 1, SR_ORDER_INTERLACED), SR_ERR_ARG);
    assert_int_equal(sr_render_ordered(ctx, &w, row, &s, -1, H, SR_ORDER_INTERLACED), SR_ERR_ARG);
    assert_int_equal(sr_render_ordered(ctx, &w, NULL, &s, 0, H, SR_ORDER_INTERLACED), SR_ERR_ARG);
    w.layout = 0;
    assert_int_equal(sr_render_ordered(ctx, &w, row, &s, 0, H, SR_ORDER_INTERLACED), SR_ERR_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_orders_are_permutations),
        cmocka_unit_test(test_interlaced_passes),
        cmocka_unit_test(test_interlaced_spans_cover_the_band),
        cmocka_unit_test(test_render_ordered_same_bytes),
        cmocka_unit_test(test_render_ordered_abort_and_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
