/* test_blob.c - compiled scenes: sr_compile and sr_create_from_blob.
 *
 * Round trips render the bytes of the text; every truncation and every
 * single-bit flip of a blob is refused (the CRC), and every bit flip with
 * the CRC made good again ends in a clean error or a valid render (the
 * field checks), never a crash (make SANITIZE=1 runs this under ASan and
 * UBSan). Built against the float core and, as test_blob_fx, the fixed one.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <cmocka.h>

#include "sr_test.h"
#include "scene_blob.h"

/* every object kind, an area light with each option, fade, reflection and
 * focal blur: each field of the format carries a value */
static const char *const sr_scene_all =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 max_trace_level 7 adc_bailout 0.01 ambient_light <0.9,1,1> }\n"
    "background { color rgb <0.1, 0.2, 0.3> }\n"
    "camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 aperture 0.2 focal_point <0, 1, 0>\n"
    "         blur_samples 4, 9 confidence 0.8 variance 0.001 }\n"
    "light_source { <4, 6, -3> color rgb <1, 0.9, 0.8> area_light <2, 0, 0>, <0, 0, 2>, 3, 3\n"
    "               adaptive 1 jitter circular orient fade_distance 5 fade_power 2 }\n"
    "light_source { <-3, 5, -2> color rgb 0.4 shadowless }\n"
    "light_source { <0, 8, 2> color rgb 0.3 area_light <1, 0, 0>, <0, 1, 0>, 2, 4 area_illumination on }\n"
    "sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.3, 0.2> }\n"
    "         finish { phong 0.8 phong_size 60 reflection 0.3 ambient 0.2 diffuse 0.7 } }\n"
    "box { <-3, 0, 1>, <-1.5, 1.5, 2.5> pigment { color rgb <0.2, 0.8, 0.3> }\n"
    "      finish { specular 0.5 roughness 0.02 brilliance 2 } no_shadow }\n"
    "plane { <0, 1, 0>, 0 pigment { color rgb 0.8 } }\n";

/* every shape, a mesh, transformed objects, each pattern with its
 * modifiers and a sky_sphere: the version 2 fields */
static const char *const sr_scene_shapes =
    "camera { location <0, 2, -6> look_at <0, 0.8, 0> }\n"
    "light_source { <4, 6, -3> color rgb 1 }\n"
    "sky_sphere { pigment { gradient y color_map { [0 rgb <0.2,0.3,0.9>] [1 rgb 1] } } rotate <10, 0, 0> }\n"
    "disc { <0, 0.01, 0>, y, 3, 0.5 pigment { hexagon rgb 1, rgb <1,0,0>, rgb <0,0,1> scale 0.3 } }\n"
    "cylinder { <-2, 0, 0>, <-2, 1, 0>, 0.3 open pigment { brick rgb 0.5, rgb <0.6,0.2,0.1> brick_size 0.4\n"
    "           mortar 0.05 } }\n"
    "cone { <2, 0, 0>, 0.5, <2, 1.2, 0>, 0.1 pigment { gradient x frequency 2 phase 0.3 } }\n"
    "triangle { <-1, 0, 1>, <1, 0, 1>, <0, 1.5, 1.5> pigment { color rgb <1, 0.5, 0> } }\n"
    "smooth_triangle { <-1, 0, -1>, <0, 1, -1>, <1, 0, -1>, <0, 1, -1>, <0, 1.5, -1>, <0, 1, -1>\n"
    "                  pigment { color rgb 0.7 } }\n"
    "mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } triangle { <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }\n"
    "       pigment { checker rgb 1, rgb 0 scale 0.25 } translate <-0.5, 1.5, 2> }\n"
    "box { <-0.3, 0, -0.3>, <0.3, 0.6, 0.3> rotate <0, 30, 0> translate <1, 0, -1.5>\n"
    "      pigment { checker rgb <0,1,0>, rgb <1,1,0> scale 0.2 rotate <0, 30, 0> } }\n"
    "sphere { <-1, 0.5, -1.5>, 0.3 scale <1, 1.5, 1> pigment { color rgb <0.2, 0.9, 0.4> } }\n"
    "sphere { 0, 0.3 matrix <1, 0, 0, 0.3, 1, 0, 0, 0, 1, 0, 0, 0> translate <0, 2.2, 0> }\n"
    "plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 } }\n";

/* one transformed object with a two-entry color_map (test_v2_field_errors) */
static const char *const sr_scene_turned =
    "camera { location <0, 1, -4> look_at <0, 0.5, 0> }\n"
    "light_source { <2, 4, -2> color rgb 1 }\n"
    "box { <-1, 0, -1>, <1, 1, 1> rotate <0, 30, 0>\n"
    "      pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }\n";

static const char *const sr_scene_small =
    "camera { location <0, 1, -4> look_at <0, 0.5, 0> }\n"
    "light_source { <2, 4, -2> color rgb 1 area_light <1, 0, 0>, <0, 0, 1>, 2, 2 }\n"
    "sphere { <0, 0.5, 0>, 0.5 pigment { color rgb <1, 0, 0> } }\n"
    "plane { y, 0 pigment { color rgb 1 } }\n";

#define SR_W 16
#define SR_H 12

static sr_test_block sr_block_a, sr_block_b;
static unsigned char sr_blob_copy[8192];

/* text -> blob (copied to sr_blob_copy), its length */
static size_t sr_compile_text(const char *text)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    const unsigned char *blob = NULL;
    size_t len = 0;
    sr_error err;
    sr_status st;
    cfg.width = SR_W;
    cfg.height = SR_H;
    st = sr_compile(sr_block_a.bytes, sizeof sr_block_a.bytes, &cfg, text, strlen(text), "t.pov", 0, 0,
                    &blob, &len, &err);
    if (st != SR_OK) {
        print_error("sr_compile: %s: %d:%d %s\n", sr_strerror(st), err.line, err.col, err.msg);
        fail();
    }
    assert_non_null(blob);
    assert_true(len > SR_BLOB_HEADER_BYTES && len <= sizeof sr_blob_copy);
    memcpy(sr_blob_copy, blob, len);
    return len;
}

static sr_status sr_load(const unsigned char *blob, size_t len, void *mem, size_t mem_size, sr_context **ctx,
                         sr_error *err)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = SR_W;
    cfg.height = SR_H;
    return sr_create_from_blob(ctx, mem, mem_size, &cfg, blob, len, "t.srb", err);
}

static void sr_render_all(const sr_context *ctx, uint8_t *img)
{
    static sr_worker w;
    int y;
    assert_int_equal(sr_worker_init(&w), SR_OK);
    for (y = 0; y < SR_H; y++)
        assert_int_equal(sr_render_line(ctx, &w, y, img + (size_t)y * SR_W * 3), SR_OK);
}

/* the blob renders the text's bytes, row by row */
static void sr_check_round_trip(const char *text)
{
    static uint8_t a[SR_W * SR_H * 3], b[SR_W * SR_H * 3];
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ct = NULL, *cb = NULL;
    sr_error err;
    size_t len = sr_compile_text(text);
    cfg.width = SR_W;
    cfg.height = SR_H;
    assert_int_equal(sr_create(&ct, sr_block_b.bytes, sizeof sr_block_b.bytes, &cfg, text, strlen(text),
                               "t.pov", &err), SR_OK);
    sr_render_all(ct, a);
    assert_int_equal(sr_load(sr_blob_copy, len, sr_block_a.bytes, sizeof sr_block_a.bytes, &cb, &err), SR_OK);
    sr_render_all(cb, b);
    assert_memory_equal(a, b, sizeof a);
    /* the blob needs less memory than the parse (no parser state) */
    assert_true(sr_memory_used(cb) < sr_memory_used(ct));
}

static void test_round_trip_all_fields(void **state)
{
    (void)state;
    sr_check_round_trip(sr_scene_all);
}

static void test_round_trip_shapes(void **state)
{
    (void)state;
    sr_check_round_trip(sr_scene_shapes);
}

static void test_round_trip_small(void **state)
{
    (void)state;
    sr_check_round_trip(sr_scene_small);
}

/* the same crc as the format's (zlib's crc32), written again here */
static uint32_t sr_test_crc(const unsigned char *p, size_t n, uint32_t crc)
{
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        crc ^= p[i];
        for (k = 0; k < 8; k++)
            crc = crc & 1u ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return crc;
}

static void sr_fix_crc(unsigned char *b, size_t len)
{
    uint32_t crc = ~sr_test_crc(b + 16, len - 16, sr_test_crc(b, 12, 0xFFFFFFFFu));
    b[12] = (unsigned char)crc;
    b[13] = (unsigned char)(crc >> 8);
    b[14] = (unsigned char)(crc >> 16);
    b[15] = (unsigned char)(crc >> 24);
}

static void test_header_matches_crc32(void **state)
{
    size_t len;
    uint32_t stored;
    (void)state;
    len = sr_compile_text(sr_scene_small);
    stored = (uint32_t)sr_blob_copy[12] | (uint32_t)sr_blob_copy[13] << 8 | (uint32_t)sr_blob_copy[14] << 16 |
             (uint32_t)sr_blob_copy[15] << 24;
    assert_memory_equal(sr_blob_copy, "SRBL", 4);
    assert_int_equal(sr_blob_copy[4] | sr_blob_copy[5] << 8, SR_BLOB_VERSION);
    assert_int_equal(sr_blob_copy[6], 1);                        /* one section: this math */
    assert_int_equal(sr_blob_copy[16], SR_FIXED);
    assert_int_equal((size_t)(sr_blob_copy[8] | sr_blob_copy[9] << 8), len);
    assert_int_equal(stored, ~sr_test_crc(sr_blob_copy + 16, len - 16, sr_test_crc(sr_blob_copy, 12, 0xFFFFFFFFu)));
    assert_int_equal(sr_blob_probe(sr_blob_copy, len), 1);
    assert_int_equal(sr_blob_probe("camera", 6), 0);
}

/* err.msg names the offset */
static void sr_expect(const unsigned char *b, size_t len, sr_status want, const char *offset_text,
                      const char *what)
{
    sr_context *ctx = (sr_context *)1;
    sr_error err;
    sr_status st = sr_load(b, len, sr_block_b.bytes, sizeof sr_block_b.bytes, &ctx, &err);
    if (st != want) {
        print_error("want %s, got %s: %s\n", sr_strerror(want), sr_strerror(st), err.msg);
        fail();
    }
    assert_null(ctx);
    SR_ASSERT_CONTAINS(err.msg, offset_text);
    SR_ASSERT_CONTAINS(err.msg, what);
    assert_int_equal(err.status, want);
}

static void test_header_errors(void **state)
{
    static unsigned char b[8192];
    size_t len;
    (void)state;
    len = sr_compile_text(sr_scene_small);
    memcpy(b, sr_blob_copy, len);
    b[0] = 'X';
    sr_expect(b, len, SR_ERR_BLOB, "offset 0:", "bad magic");
    memcpy(b, sr_blob_copy, len);
    b[4] = 9;
    sr_expect(b, len, SR_ERR_BLOB, "offset 4:", "version");
    memcpy(b, sr_blob_copy, len);
    b[len - 1] ^= 0x40;
    sr_expect(b, len, SR_ERR_BLOB, "offset 12:", "checksum");
    sr_expect(sr_blob_copy, len - 1, SR_ERR_BLOB, "offset", "truncated");
    sr_expect(sr_blob_copy, 10, SR_ERR_BLOB, "offset 10:", "truncated header");
    memcpy(b, sr_blob_copy, len);
    b[len] = 0;
    sr_expect(b, len + 1, SR_ERR_BLOB, "offset", "after the end");
}

/* The offset of material i's first byte (lights, patterns without a
 * color_map, then materials, after the fixed parts), and of object i's
 * when the objects before it are spheres and planes. */
static size_t sr_material_at(int nlights, int npatterns, int i)
{
    return SR_BLOB_HEADER_BYTES + SR_BLOB_SECTION_HEADER_BYTES + SR_BLOB_SCENE_BYTES + SR_BLOB_CAMERA_BYTES +
           SR_BLOB_COUNTS_BYTES + (size_t)nlights * SR_BLOB_LIGHT_BYTES + (size_t)npatterns * SR_BLOB_PATTERN_BYTES +
           (size_t)i * SR_BLOB_MATERIAL_BYTES;
}

static size_t sr_object_at(int nlights, int nmaterials, int i)
{
    return sr_material_at(nlights, 0, nmaterials) + (size_t)i * SR_BLOB_OBJECT_MIN_BYTES;
}

static void sr_put_real(unsigned char *p, sr_real x)
{
    memcpy(p, &x, 4);   /* the tests run on little-endian hosts and targets */
}

static void test_field_errors(void **state)
{
    static unsigned char b[8192];
    char off[32];
    size_t len, o;
    const size_t counts = SR_BLOB_HEADER_BYTES + SR_BLOB_SECTION_HEADER_BYTES + SR_BLOB_SCENE_BYTES +
                          SR_BLOB_CAMERA_BYTES;
    (void)state;
    len = sr_compile_text(sr_scene_small);
    /* the sphere's radius: object 0, after type/flags/line and its centre */
    o = sr_object_at(1, 2, 0);
    memcpy(b, sr_blob_copy, len);
    assert_int_equal(b[o], SR_OBJ_SPHERE);
    sr_put_real(b + o + 8 + 12, SR_R(-0.5));
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", o);
    sr_expect(b, len, SR_ERR_RANGE, off, "sphere radius must be positive (scene line 3)");
    /* an object type the format does not have */
    memcpy(b, sr_blob_copy, len);
    b[o] = 7;
    sr_fix_crc(b, len);
    sr_expect(b, len, SR_ERR_BLOB, off, "bad object type");
    /* a value beyond the parser's range */
    memcpy(b, sr_blob_copy, len);
#if SR_FIXED
    sr_put_real(b + o + 8, (sr_real)0x7FFFFFFF);
#else
    sr_put_real(b + o + 8, SR_R(3.0e30));
#endif
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", o + 8);
    sr_expect(b, len, SR_ERR_RANGE, off, "value out of range");
    /* more lights than SR_MAX_LIGHTS */
    memcpy(b, sr_blob_copy, len);
    b[counts] = (unsigned char)(SR_MAX_LIGHTS + 1);
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", counts);
    sr_expect(b, len, SR_ERR_LIMIT, off, "SR_MAX_LIGHTS");
    /* an object count the section's length does not hold: refused before
     * anything is allocated */
    memcpy(b, sr_blob_copy, len);
    b[counts + 6] = 0xFF;
    b[counts + 7] = 0xFF;
    sr_fix_crc(b, len);
    sr_expect(b, len, SR_ERR_BLOB, off, "counts do not match");
    /* roughness at 0 (the parser refuses it: 1/roughness is the exponent) */
    memcpy(b, sr_blob_copy, len);
    o = sr_material_at(1, 0, 0);
    sr_put_real(b + o + 4 + 12 + 12 + 5 * 4, 0);
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", o);
    sr_expect(b, len, SR_ERR_RANGE, off, "roughness");
}

/* the tables' indices, the color_map's order, the transform's matrices,
 * the base's type and an older version: each refused at its byte */
static void test_v2_field_errors(void **state)
{
    static unsigned char b[8192];
    char off[32];
    size_t len, pat, mat, obj;
    (void)state;
    len = sr_compile_text(sr_scene_turned);
    pat = sr_material_at(1, 0, 0);
    mat = pat + SR_BLOB_PATTERN_BYTES + 2 * SR_BLOB_MAP_ENTRY_BYTES;
    obj = mat + SR_BLOB_MATERIAL_BYTES;
    assert_int_equal(sr_blob_copy[pat], 1);                 /* SR_PAT_GRADIENT */
    assert_int_equal(sr_blob_copy[pat + 2], 2);             /* its entries */
    assert_int_equal(sr_blob_copy[mat], 1);                 /* pattern 0, + 1 */
    assert_int_equal(sr_blob_copy[obj], SR_OBJ_TRANSFORMED);
    assert_int_equal(sr_blob_copy[obj + 92], SR_OBJ_BOX);
    assert_int_equal(len, obj + 8 + 88 + 24);
    /* the second color_map entry below the first */
    memcpy(b, sr_blob_copy, len);
    sr_put_real(b + pat + SR_BLOB_PATTERN_BYTES + SR_BLOB_MAP_ENTRY_BYTES, SR_R(-1));
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", pat + SR_BLOB_PATTERN_BYTES + SR_BLOB_MAP_ENTRY_BYTES);
    sr_expect(b, len, SR_ERR_RANGE, off, "color_map values must not decrease");
    /* a color_map on a checker */
    memcpy(b, sr_blob_copy, len);
    b[pat] = 0;
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", pat);
    sr_expect(b, len, SR_ERR_BLOB, off, "color_map count");
    /* a pattern past the table */
    memcpy(b, sr_blob_copy, len);
    b[mat] = 2;
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", mat);
    sr_expect(b, len, SR_ERR_BLOB, off, "bad pattern index");
    /* a material past the table */
    memcpy(b, sr_blob_copy, len);
    b[obj + 2] = 1;
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", obj + 2);
    sr_expect(b, len, SR_ERR_BLOB, off, "bad material index");
    /* fwd no longer inv's inverse; then a singular inverse */
    memcpy(b, sr_blob_copy, len);
    sr_put_real(b + obj + 8 + 36, SR_R(4));
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", obj);
    sr_expect(b, len, SR_ERR_RANGE, off, "transform is singular");
    memcpy(b, sr_blob_copy, len);
    memset(b + obj + 8, 0, 36);
    sr_fix_crc(b, len);
    sr_expect(b, len, SR_ERR_RANGE, off, "transform is singular");
    /* a transformed base */
    memcpy(b, sr_blob_copy, len);
    b[obj + 92] = SR_OBJ_TRANSFORMED;
    sr_fix_crc(b, len);
    snprintf(off, sizeof off, "offset %zu:", obj + 92);
    sr_expect(b, len, SR_ERR_BLOB, off, "bad object type");
    /* bytes after the last object (the counts made good for them) */
    memcpy(b, sr_blob_copy, len);
    b[len] = 0;
    b[8] = (unsigned char)(len + 1);
    b[9] = (unsigned char)((len + 1) >> 8);
    b[16 + 4] = (unsigned char)(len + 1 - 24);
    b[16 + 5] = (unsigned char)((len + 1 - 24) >> 8);
    sr_fix_crc(b, len + 1);
    snprintf(off, sizeof off, "offset %zu:", len);
    sr_expect(b, len + 1, SR_ERR_BLOB, off, "bytes after the last object");
    /* version 1 (sphere, plane and box only): recompile */
    memcpy(b, sr_blob_copy, len);
    b[4] = 1;
    sr_fix_crc(b, len);
    sr_expect(b, len, SR_ERR_BLOB, "offset 4:", "recompile the scene");
}

/* every prefix of a blob is refused, cleanly */
static void sr_check_every_truncation(const char *text)
{
    size_t len, n;
    len = sr_compile_text(text);
    for (n = 0; n < len; n++) {
        sr_context *ctx = (sr_context *)1;
        sr_error err;
        sr_status st = sr_load(sr_blob_copy, n, sr_block_b.bytes, sizeof sr_block_b.bytes, &ctx, &err);
        assert_int_equal(st, SR_ERR_BLOB);
        assert_null(ctx);
        SR_ASSERT_CONTAINS(err.msg, "offset");
    }
}

static void test_every_truncation(void **state)
{
    (void)state;
    sr_check_every_truncation(sr_scene_all);
    sr_check_every_truncation(sr_scene_shapes);
}

/* every single-bit flip: the checksum refuses it; with the checksum made
 * good again, the field checks refuse it or it renders */
static void sr_check_every_bit_flip(const char *text)
{
    static unsigned char b[8192];
    static uint8_t row[SR_W * 3];
    static sr_worker w;
    size_t len, i;
    int bit, refused = 0, rendered = 0;
    len = sr_compile_text(text);
    for (i = 0; i < len; i++) {
        for (bit = 0; bit < 8; bit++) {
            sr_context *ctx = NULL;
            sr_error err;
            sr_status st;
            memcpy(b, sr_blob_copy, len);
            b[i] ^= (unsigned char)(1u << bit);
            st = sr_load(b, len, sr_block_b.bytes, sizeof sr_block_b.bytes, &ctx, &err);
            assert_int_not_equal(st, SR_OK);            /* CRC-32 detects every 1-bit error */
            if (i >= 12 && i < 16)
                continue;                                 /* the CRC field itself */
            sr_fix_crc(b, len);
            st = sr_load(b, len, sr_block_b.bytes, sizeof sr_block_b.bytes, &ctx, &err);
            if (st == SR_OK) {
                assert_int_equal(sr_worker_init(&w), SR_OK);   /* one row: the sky, objects, floor */
                assert_int_equal(sr_render_line(ctx, &w, SR_H / 2, row), SR_OK);
                rendered++;
            } else {
                assert_null(ctx);
                assert_true(st > SR_OK && st < SR_STATUS_COUNT);
                assert_true(err.msg[0] != '\0');
                refused++;
            }
        }
    }
    /* both outcomes happen: flips in colours render, flips in counts,
     * flags and reserved bytes are refused */
    assert_true(refused > 100);
    assert_true(rendered > 100);
}

static void test_every_bit_flip(void **state)
{
    (void)state;
    sr_check_every_bit_flip(sr_scene_all);
    sr_check_every_bit_flip(sr_scene_shapes);
}

/* a block too small at every size: NOMEM, never a crash or a half context */
static void test_memory_exhaustion(void **state)
{
    sr_context *ctx = NULL;
    sr_error err;
    size_t len, need, size;
    (void)state;
    len = sr_compile_text(sr_scene_all);
    assert_int_equal(sr_load(sr_blob_copy, len, sr_block_b.bytes, sizeof sr_block_b.bytes, &ctx, &err), SR_OK);
    need = sr_memory_used(ctx);
    for (size = 0; size < need; size += 8) {
        sr_status st = sr_load(sr_blob_copy, len, sr_block_b.bytes, size, &ctx, &err);
        assert_int_equal(st, SR_ERR_NOMEM);
        assert_null(ctx);
    }
    assert_int_equal(sr_load(sr_blob_copy, len, sr_block_b.bytes, need, &ctx, &err), SR_OK);
}

/* sr_compile: a scene the text path refuses is refused at its line:col;
 * a prev blob of the same math is refused */
static void test_compile_errors(void **state)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    const unsigned char *blob = (const unsigned char *)1;
    size_t len = 1, n;
    sr_error err;
    (void)state;
    assert_int_equal(sr_compile(sr_block_a.bytes, sizeof sr_block_a.bytes, &cfg, "sphere { 0, -1 }", 16, "t.pov",
                                0, 0, &blob, &len, &err), SR_ERR_RANGE);
    assert_null(blob);
    assert_int_equal(len, 0);
    assert_int_equal(err.line, 1);
    n = sr_compile_text(sr_scene_small);
    assert_int_equal(sr_compile(sr_block_a.bytes, sizeof sr_block_a.bytes, &cfg, sr_scene_small,
                                strlen(sr_scene_small), "t.pov", sr_blob_copy, n, &blob, &len, &err), SR_ERR_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_all_fields),
        cmocka_unit_test(test_round_trip_small),
        cmocka_unit_test(test_round_trip_shapes),
        cmocka_unit_test(test_v2_field_errors),
        cmocka_unit_test(test_header_matches_crc32),
        cmocka_unit_test(test_header_errors),
        cmocka_unit_test(test_field_errors),
        cmocka_unit_test(test_every_truncation),
        cmocka_unit_test(test_every_bit_flip),
        cmocka_unit_test(test_memory_exhaustion),
        cmocka_unit_test(test_compile_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
