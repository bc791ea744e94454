/* test_png.c - port/host/sr_png.c: rows are compressed and handed on as
 * they arrive (the image is never held whole), the stream decodes to the
 * rows given, write errors and a wrong row count fail cleanly.
 * Built with libpng (png.mk: SR_HAVE_PNG, -lpng16); without it, the stub's
 * refusal naming libpng-dev is what is tested. */
// links: port/host/sr_png.c
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "sr_png.h"

#define W 256
#define H 256

typedef struct sink {
    uint8_t *data;
    size_t len, cap;
    size_t fail_after;        /* refuse the write that would pass this many bytes (0: never) */
} sink;

static int to_sink(void *user, const void *data, size_t n)
{
    sink *k = user;
    if (k->fail_after && k->len + n > k->fail_after)
        return -1;
    if (k->len + n > k->cap) {
        k->cap = (k->len + n) * 2;
        k->data = realloc(k->data, k->cap);
        assert_non_null(k->data);
    }
    memcpy(k->data + k->len, data, n);
    k->len += n;
    return 0;
}

#ifdef SR_HAVE_PNG
#include <png.h>

/* incompressible rows: xorshift32 noise, the same every run */
static void noise_row(uint8_t *row, uint32_t *s)
{
    int i;
    for (i = 0; i < W * 3; i++) {
        *s ^= *s << 13;
        *s ^= *s >> 17;
        *s ^= *s << 5;
        row[i] = (uint8_t)(*s >> 24);
    }
}

/* the PNG in k, decoded by libpng's reader into rgb (W*H*3) */
static void decode(const sink *k, uint8_t *rgb)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    assert_true(png_image_begin_read_from_memory(&img, k->data, k->len));
    assert_int_equal(img.width, W);
    assert_int_equal(img.height, H);
    img.format = PNG_FORMAT_RGB;
    assert_true(png_image_finish_read(&img, NULL, rgb, W * 3, NULL));
}

/* After every row, all but a bounded tail of the compressed stream has
 * already gone to the writer: zlib's window and libpng's 8 KB output buffer
 * hold a few tens of KB, never the image (192 KB of noise here). */
static void test_streams_rows(void **state)
{
    static uint8_t rows[H][W * 3], back[H * W * 3];
    sink k = { 0 };
    uint32_t s = 12345;
    size_t max_lag = 0;
    char err[160];
    int y;
    sr_png *p;
    (void)state;
    p = sr_png_open(W, H, 0, to_sink, &k, err, sizeof err);
    assert_non_null(p);
    for (y = 0; y < H; y++) {
        size_t fed = (size_t)(y + 1) * W * 3, lag;
        noise_row(rows[y], &s);
        assert_int_equal(sr_png_row(p, rows[y]), 0);
        lag = fed > k.len ? fed - k.len : 0;
        if (lag > max_lag)
            max_lag = lag;
    }
    print_message("largest lag of the output behind the rows: %zu of %d bytes\n", max_lag, H * W * 3);
    assert_true(max_lag < 64u * 1024u);
    assert_true(k.len > (size_t)H * W * 3 / 2);   /* noise does not compress */
    assert_int_equal(sr_png_close(p, 1), 0);
    decode(&k, back);
    assert_memory_equal(back, rows, sizeof rows);
    free(k.data);
}

/* the writer refusing bytes mid-image: a row fails, closing frees */
static void test_write_error(void **state)
{
    static uint8_t row[W * 3];
    sink k = { 0 };
    uint32_t s = 7;
    char err[160];
    int y, failed_at = -1;
    sr_png *p;
    (void)state;
    k.fail_after = 40000;
    p = sr_png_open(W, H, 1000, to_sink, &k, err, sizeof err);
    assert_non_null(p);
    for (y = 0; y < H && failed_at < 0; y++) {
        noise_row(row, &s);
        if (sr_png_row(p, row) != 0)
            failed_at = y;
    }
    assert_true(failed_at > 0);
    assert_true(k.len <= k.fail_after);
    assert_int_equal(sr_png_close(p, 0), 0);
    free(k.data);
}

/* a header that cannot be written: open fails with a message */
static void test_open_write_error(void **state)
{
    sink k = { 0 };
    char err[160] = "";
    (void)state;
    k.fail_after = 4;
    assert_null(sr_png_open(W, H, 0, to_sink, &k, err, sizeof err));
    assert_non_null(strstr(err, "write failed"));
    free(k.data);
}

/* rows short of the height: finishing fails; one row too many is refused */
static void test_row_count(void **state)
{
    static uint8_t row[W * 3];
    sink k = { 0 };
    char err[160];
    int y;
    sr_png *p;
    (void)state;
    p = sr_png_open(W, 2, 0, to_sink, &k, err, sizeof err);
    assert_non_null(p);
    assert_int_equal(sr_png_row(p, row), 0);
    assert_int_equal(sr_png_close(p, 1), -1);
    p = sr_png_open(W, 2, 0, to_sink, &k, err, sizeof err);
    assert_non_null(p);
    for (y = 0; y < 2; y++)
        assert_int_equal(sr_png_row(p, row), 0);
    assert_int_equal(sr_png_row(p, row), -1);
    assert_int_equal(sr_png_close(p, 1), 0);
    free(k.data);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_streams_rows),
        cmocka_unit_test(test_write_error),
        cmocka_unit_test(test_open_write_error),
        cmocka_unit_test(test_row_count),
    };
    assert_int_equal(sr_png_built(), 1);
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#else /* built without libpng */

static void test_not_built(void **state)
{
    sink k = { 0 };
    char err[160] = "";
    (void)state;
    assert_int_equal(sr_png_built(), 0);
    assert_null(sr_png_open(W, H, 0, to_sink, &k, err, sizeof err));
    assert_non_null(strstr(err, "libpng-dev"));
    assert_int_equal(k.len, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_not_built),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#endif
