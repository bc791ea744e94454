/* test_pixfmt.c - port/common/sr_pixfmt.c: 565, gray, fb layouts, dithering.
 * Link: port/common/sr_pixfmt.c  (-Iport/common -lcmocka) */
// links: port/common/sr_pixfmt.c
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sr_pixfmt.h"

static const uint8_t red[3] = { 255, 0, 0 }, green[3] = { 0, 255, 0 },
                     blue[3] = { 0, 0, 255 }, white[3] = { 255, 255, 255 },
                     black[3] = { 0, 0, 0 };

static uint32_t one_pixel(const sr_pixfmt *f, const uint8_t *rgb, sr_dither d)
{
    uint8_t out[4] = { 0, 0, 0, 0 };
    uint16_t h;
    uint32_t w;

    sr_pixfmt_convert(f, rgb, 1, 0, d, out);
    if (f->bits_per_pixel == 16) {
        memcpy(&h, out, 2);
        return h;
    }
    memcpy(&w, out, 4);
    return w;
}

static void test_quantize_ends(void **state)
{
    int bits, x, y;
    (void)state;
    for (bits = 1; bits <= 8; bits++)
        for (y = 0; y < 4; y++)
            for (x = 0; x < 4; x++) {
                assert_int_equal(sr_pixfmt_quantize(0, bits, x, y, SR_DITHER_BAYER4), 0);
                assert_int_equal(sr_pixfmt_quantize(255, bits, x, y, SR_DITHER_BAYER4),
                                 (1u << bits) - 1u);
                assert_int_equal(sr_pixfmt_quantize(0, bits, x, y, SR_DITHER_NONE), 0);
                assert_int_equal(sr_pixfmt_quantize(255, bits, x, y, SR_DITHER_NONE),
                                 (1u << bits) - 1u);
            }
}

static void test_quantize_8bit_identity(void **state)
{
    unsigned v;
    (void)state;
    for (v = 0; v < 256; v++) {
        assert_int_equal(sr_pixfmt_quantize(v, 8, 1, 2, SR_DITHER_BAYER4), v);
        assert_int_equal(sr_pixfmt_quantize(v, 8, 3, 1, SR_DITHER_NONE), v);
    }
}

static void test_quantize_rounds(void **state)
{
    (void)state;
    /* 5 bits: 255/31 = 8.23 per level; 128 -> 15.56 -> 16 */
    assert_int_equal(sr_pixfmt_quantize(128, 5, 0, 0, SR_DITHER_NONE), 16);
    assert_int_equal(sr_pixfmt_quantize(4, 5, 0, 0, SR_DITHER_NONE), 0);
    assert_int_equal(sr_pixfmt_quantize(5, 5, 0, 0, SR_DITHER_NONE), 1);
    /* 6 bits: 128 -> 31.6 -> 32 */
    assert_int_equal(sr_pixfmt_quantize(128, 6, 0, 0, SR_DITHER_NONE), 32);
}

/* Over a 4x4 tile the dithered levels average to the exact level. */
static void test_dither_mean(void **state)
{
    int bits;
    (void)state;
    for (bits = 4; bits <= 6; bits++) {
        unsigned top = (1u << bits) - 1u, v;
        for (v = 0; v < 256; v++) {
            unsigned sum = 0;
            int x, y;
            double exact = 16.0 * v * top / 255.0;
            for (y = 0; y < 4; y++)
                for (x = 0; x < 4; x++)
                    sum += sr_pixfmt_quantize(v, bits, x, y, SR_DITHER_BAYER4);
            assert_true(sum + 1.0 >= exact && sum <= exact + 1.0);
        }
    }
}

/* The dither depends on (x mod 4, y mod 4) only, and it does dither. */
static void test_dither_keyed_by_xy(void **state)
{
    uint8_t rgb[16 * 3], a[16 * 2], b[16 * 2], c[16 * 2];
    int i, differ = 0;
    (void)state;
    for (i = 0; i < 16 * 3; i++)
        rgb[i] = 100;
    sr_pixfmt_rgb565le(rgb, 16, 1, SR_DITHER_BAYER4, a);
    sr_pixfmt_rgb565le(rgb, 16, 5, SR_DITHER_BAYER4, b);   /* y + 4 */
    assert_memory_equal(a, b, sizeof a);
    for (i = 0; i < 4 * 2; i++)                            /* x + 4 */
        assert_int_equal(a[i], a[i + 8]);
    sr_pixfmt_rgb565le(rgb, 16, 2, SR_DITHER_BAYER4, c);
    for (i = 0; i < 16 * 2; i++)
        differ |= a[i] != c[i];
    assert_true(differ);                                   /* rows differ */
    sr_pixfmt_rgb565le(rgb, 16, 1, SR_DITHER_NONE, a);
    sr_pixfmt_rgb565le(rgb, 16, 2, SR_DITHER_NONE, c);
    assert_memory_equal(a, c, sizeof a);                   /* flat without dither */
}

static void test_rgb565be(void **state)
{
    uint8_t o[2];
    (void)state;
    sr_pixfmt_rgb565be(red, 1, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 0xF8); assert_int_equal(o[1], 0x00);
    sr_pixfmt_rgb565be(green, 1, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 0x07); assert_int_equal(o[1], 0xE0);
    sr_pixfmt_rgb565be(blue, 1, 0, SR_DITHER_BAYER4, o);
    assert_int_equal(o[0], 0x00); assert_int_equal(o[1], 0x1F);
    sr_pixfmt_rgb565be(white, 1, 0, SR_DITHER_BAYER4, o);
    assert_int_equal(o[0], 0xFF); assert_int_equal(o[1], 0xFF);
}

static void test_rgb565le(void **state)
{
    const uint8_t grey[3] = { 128, 128, 128 };
    uint8_t o[2];
    (void)state;
    sr_pixfmt_rgb565le(red, 1, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 0x00); assert_int_equal(o[1], 0xF8);
    sr_pixfmt_rgb565le(grey, 1, 0, SR_DITHER_NONE, o);     /* 16,32,16 */
    assert_int_equal(o[0], 0x10); assert_int_equal(o[1], 0x84);
}

static void test_gray8(void **state)
{
    uint8_t o[5];
    uint8_t rgb[15];
    (void)state;
    memcpy(rgb, white, 3); memcpy(rgb + 3, black, 3); memcpy(rgb + 6, red, 3);
    memcpy(rgb + 9, green, 3); memcpy(rgb + 12, blue, 3);
    sr_pixfmt_gray8(rgb, 5, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 255);
    assert_int_equal(o[1], 0);
    assert_int_equal(o[2], 77);    /* (77*255 + 128) >> 8 */
    assert_int_equal(o[3], 149);   /* (150*255 + 128) >> 8 */
    assert_int_equal(o[4], 29);
    sr_pixfmt_gray8(rgb, 5, 3, SR_DITHER_BAYER4, o);
    assert_int_equal(o[0], 255);
    assert_int_equal(o[1], 0);
}

/* gray4: two pixels a byte, left in the high nibble; the levels follow
 * luma * 15 / 65280 (rounded, or floored after the Bayer threshold) */
static void test_gray4(void **state)
{
    uint8_t rgb[16 * 3], o[8];
    unsigned x, y, sum;
    (void)state;
    memcpy(rgb, white, 3); memcpy(rgb + 3, black, 3); memcpy(rgb + 6, red, 3);
    memcpy(rgb + 9, green, 3); memcpy(rgb + 12, blue, 3);
    memset(o, 0xAA, sizeof o);
    sr_pixfmt_gray4(rgb, 5, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 0xF0);              /* white, black */
    /* red: 77*255*15 / 65280 = 4.51 -> 5; green 150*255*15/65280 = 8.79 -> 9;
     * blue 29*255*15/65280 = 1.70 -> 2 (low nibble of o[2] stays 0) */
    assert_int_equal(o[1], 0x59);
    assert_int_equal(o[2], 0x20);
    assert_int_equal(o[3], 0xAA);              /* (5 + 1) / 2 = 3 bytes written */
    assert_int_equal(sr_pixfmt_gray4_bytes(5), 3);
    assert_int_equal(sr_pixfmt_gray4_bytes(128), 64);
    assert_int_equal(sr_pixfmt_gray4_bytes(0), 0);
    /* dithered: black and white stay at the ends for every (x, y) */
    for (y = 0; y < 4; y++) {
        sr_pixfmt_gray4(rgb, 2, (int)y, SR_DITHER_BAYER4, o);
        assert_int_equal(o[0], 0xF0);
    }
    /* a flat mid grey 128 (level 7.53) dithers to 7s and 8s whose mean over
     * the 4x4 tile is the exact level: 16 * 7.53 = 120.5, so 120 or 121 */
    for (x = 0; x < 16; x++)
        rgb[3 * x] = rgb[3 * x + 1] = rgb[3 * x + 2] = 128;
    sum = 0;
    for (y = 0; y < 4; y++) {
        sr_pixfmt_gray4(rgb, 4, (int)y, SR_DITHER_BAYER4, o);
        for (x = 0; x < 2; x++) {
            assert_true((o[x] >> 4) == 7 || (o[x] >> 4) == 8);
            assert_true((o[x] & 15) == 7 || (o[x] & 15) == 8);
            sum += (o[x] >> 4) + (o[x] & 15u);
        }
    }
    assert_true(sum == 120 || sum == 121);
}

static void test_fb_layouts(void **state)
{
    const uint8_t c[3] = { 0x12, 0x34, 0x56 };
    sr_pixfmt rgb565 = SR_PIXFMT_RGB565, bgr565 = SR_PIXFMT_BGR565,
              xrgb = SR_PIXFMT_XRGB8888, rgba = SR_PIXFMT_RGBA8888;
    /* vfb at 32 bpp: r 0, g 8, b 16, transp 24 (bytes R,G,B,A in memory) */
    sr_pixfmt abgr = { 32, { 0, 8 }, { 8, 8 }, { 16, 8 }, { 24, 8 }, SR_ORDER_NATIVE };
    /* vfb at 16 bpp with transp: 5551, r 0 */
    sr_pixfmt abgr1555 = { 16, { 0, 5 }, { 5, 5 }, { 10, 5 }, { 15, 1 }, SR_ORDER_NATIVE };
    (void)state;
    assert_int_equal(one_pixel(&rgb565, red, SR_DITHER_BAYER4), 0xF800);
    assert_int_equal(one_pixel(&bgr565, red, SR_DITHER_BAYER4), 0x001F);
    assert_int_equal(one_pixel(&bgr565, blue, SR_DITHER_NONE), 0xF800);
    assert_int_equal(one_pixel(&xrgb, c, SR_DITHER_BAYER4), 0x00123456);
    assert_int_equal(one_pixel(&rgba, c, SR_DITHER_BAYER4), 0x123456FF);
    assert_int_equal(one_pixel(&abgr, c, SR_DITHER_NONE), 0xFF563412);
    assert_int_equal(one_pixel(&abgr1555, white, SR_DITHER_NONE), 0xFFFF);
    assert_int_equal(one_pixel(&abgr1555, black, SR_DITHER_NONE), 0x8000);
    assert_int_equal(one_pixel(&abgr1555, green, SR_DITHER_NONE), 0x83E0);
}

static void test_byte_orders(void **state)
{
    sr_pixfmt be = SR_PIXFMT_XRGB8888, le = SR_PIXFMT_XRGB8888;
    const uint8_t c[3] = { 0x12, 0x34, 0x56 };
    uint8_t o[4];
    (void)state;
    be.order = SR_ORDER_BE;
    le.order = SR_ORDER_LE;
    sr_pixfmt_convert(&be, c, 1, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 0x00); assert_int_equal(o[1], 0x12);
    assert_int_equal(o[2], 0x34); assert_int_equal(o[3], 0x56);
    sr_pixfmt_convert(&le, c, 1, 0, SR_DITHER_NONE, o);
    assert_int_equal(o[0], 0x56); assert_int_equal(o[3], 0x00);
}

static void test_check_rejects(void **state)
{
    sr_pixfmt f = SR_PIXFMT_RGB565;
    uint8_t o[4] = { 0xAA, 0xAA, 0xAA, 0xAA };
    (void)state;
    assert_null(sr_pixfmt_check(&f));
    f.bits_per_pixel = 24;
    assert_non_null(sr_pixfmt_check(&f));
    f.bits_per_pixel = 8;
    assert_non_null(sr_pixfmt_check(&f));
    f.bits_per_pixel = 16;
    f.green.offset = 4;                           /* overlaps blue 0..4 */
    assert_non_null(sr_pixfmt_check(&f));
    f.green.offset = 5;
    f.red.offset = 12;                            /* 12 + 5 > 16 */
    assert_non_null(sr_pixfmt_check(&f));
    f.red.offset = 11;
    f.red.length = 9;
    assert_non_null(sr_pixfmt_check(&f));
    f.red.length = 0; f.green.length = 0; f.blue.length = 0;
    assert_non_null(sr_pixfmt_check(&f));
    assert_non_null(sr_pixfmt_check(NULL));
    sr_pixfmt_convert(&f, white, 1, 0, SR_DITHER_NONE, o);   /* refused: untouched */
    assert_int_equal(o[0], 0xAA);
}

static void test_names(void **state)
{
    sr_pixfmt rgb565 = SR_PIXFMT_RGB565, bgr565 = SR_PIXFMT_BGR565,
              xrgb = SR_PIXFMT_XRGB8888, rgba = SR_PIXFMT_RGBA8888;
    sr_pixfmt abgr = { 32, { 0, 8 }, { 8, 8 }, { 16, 8 }, { 24, 8 }, SR_ORDER_NATIVE };
    char n[16];
    (void)state;
    sr_pixfmt_name(&rgb565, n, sizeof n); assert_string_equal(n, "RGB565");
    sr_pixfmt_name(&bgr565, n, sizeof n); assert_string_equal(n, "BGR565");
    sr_pixfmt_name(&xrgb, n, sizeof n);   assert_string_equal(n, "XRGB8888");
    sr_pixfmt_name(&rgba, n, sizeof n);   assert_string_equal(n, "RGBA8888");
    sr_pixfmt_name(&abgr, n, sizeof n);   assert_string_equal(n, "ABGR8888");
    assert_int_equal(sr_pixfmt_bytes(&rgb565), 2);
    assert_int_equal(sr_pixfmt_bytes(&xrgb), 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quantize_ends),
        cmocka_unit_test(test_quantize_8bit_identity),
        cmocka_unit_test(test_quantize_rounds),
        cmocka_unit_test(test_dither_mean),
        cmocka_unit_test(test_dither_keyed_by_xy),
        cmocka_unit_test(test_rgb565be),
        cmocka_unit_test(test_rgb565le),
        cmocka_unit_test(test_gray8),
        cmocka_unit_test(test_gray4),
        cmocka_unit_test(test_fb_layouts),
        cmocka_unit_test(test_byte_orders),
        cmocka_unit_test(test_check_rejects),
        cmocka_unit_test(test_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
