/* test_camera.c - the perspective camera: POV-Ray's defaults, the order in
 * which camera items apply, look_at, sky, angle (src/camera.c,
 * sr_camera_build) and the primary-ray mapping (src/camera.c,
 * sr_camera_ray), end to end through sr_render_line.
 *
 * Expected values are POV-Ray 3.7's, measured (tests/parity/POVRAY-FACTS.md,
 * "Camera"):
 *   defaults location 0, direction z, up y, right 1.33 x (exactly), sky y;
 *   items apply as right, direction, angle, up, sky, location, look_at;
 *   angle a: |D| = |R| / tan(a/2) / 2;
 *   look_at keeps |D|, |U|, |R| and h = sign((U x D) . R):
 *     D^ = norm(look_at - location), R^ = norm(sky x D^), U^ = D^ x R^;
 *   primary ray: norm(D + x0 R + y0 U), x0 = (x + 1/2)/W - 1/2,
 *     y0 = 1/2 - (y + 1/2)/H.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "camera.h"

static sr_test_block blk;

static dvec dcross(dvec a, dvec b)
{
    return dmk(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static dvec dnorm(dvec a) { return dscale(a, 1 / dlen(a)); }

#define ASSERT_DVEC_NEAR(a, b, tol)            \
    do {                                       \
        dvec a__ = (a), b__ = (b);             \
        SR_ASSERT_NEAR(a__.x, b__.x, tol);     \
        SR_ASSERT_NEAR(a__.y, b__.y, tol);     \
        SR_ASSERT_NEAR(a__.z, b__.z, tol);     \
    } while (0)

static sr_context *cam_ctx(const char *text, int w, int h)
{
    return sr_test_ctx(&blk, text, w, h);
}

/* The expected primary direction for pixel (x, y) from the camera vectors. */
static dvec expected_dir(const sr_camera *c, int w, int h, double px, double py)
{
    double x0 = px / w - 0.5, y0 = 0.5 - py / h;
    return dnorm(dadd(dv(c->direction), dadd(dscale(dv(c->right), x0), dscale(dv(c->up), y0))));
}

static void test_default_camera(void **state)
{
    sr_context *ctx = cam_ctx("", 320, 240);
    const sr_camera *c = &ctx->cam;
    (void)state;
    assert_true(c->location.x == 0 && c->location.y == 0 && c->location.z == 0);
    assert_true(c->direction.x == 0 && c->direction.y == 0 && c->direction.z == 1);
    assert_true(c->up.x == 0 && c->up.y == 1 && c->up.z == 0);
    /* exactly 1.33, not 4/3 */
    assert_true(c->right.x == SR_R(1.33) && c->right.y == 0 && c->right.z == 0);
    assert_true(c->right.x != SR_R(4.0 / 3.0));
    /* no aspect-ratio correction from the image size: the same at 100x100 */
    ctx = cam_ctx("", 100, 100);
    assert_true(ctx->cam.right.x == SR_R(1.33));
    /* look_at straight ahead changes nothing */
    ctx = cam_ctx("camera { look_at <0,0,10> }", 320, 240);
    SR_ASSERT_NEAR(ctx->cam.right.x, 1.33, 1e-6);
    SR_ASSERT_NEAR(ctx->cam.up.y, 1, 1e-6);
    SR_ASSERT_NEAR(ctx->cam.direction.z, 1, 1e-6);
}

static void test_pixel_centres(void **state)
{
    const int W = 4, H = 3;
    sr_context *ctx = cam_ctx("", W, H);
    sr_ray r;
    int x, y;
    (void)state;
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            /* by hand from the defaults: D = z, R = 1.33 x, U = y */
            double u = (x + 0.5) / W - 0.5, v = 0.5 - (y + 0.5) / H;
            dvec want = dnorm(dmk(1.33 * u, v, 1));
            sr_camera_ray(&ctx->cam, &ctx->cfg, (sr_real)(x + 0.5), (sr_real)(y + 0.5), &r);
            ASSERT_DVEC_NEAR(dv(r.d), want, 1e-6);
            ASSERT_DVEC_NEAR(dv(r.o), dmk(0, 0, 0), 0);
            SR_ASSERT_NEAR(dlen(dv(r.d)), 1, 1e-6);
        }
    /* y = 0 is the top row: its ray points up; x = 0 is the left column */
    sr_camera_ray(&ctx->cam, &ctx->cfg, SR_R(0.5), SR_R(0.5), &r);
    assert_true(r.d.y > 0 && r.d.x < 0);
    /* the image corners: px, py = 0 is the top-left corner of the image */
    sr_camera_ray(&ctx->cam, &ctx->cfg, 0, 0, &r);
    ASSERT_DVEC_NEAR(dv(r.d), dnorm(dmk(-0.665, 0.5, 1)), 1e-6);
    sr_camera_ray(&ctx->cam, &ctx->cfg, (sr_real)W, (sr_real)H, &r);
    ASSERT_DVEC_NEAR(dv(r.d), dnorm(dmk(0.665, -0.5, 1)), 1e-6);
}

static void test_pixel_mapping_turned_camera(void **state)
{
    const int W = 7, H = 5;
    sr_context *ctx = cam_ctx("camera { location <1,2,-3> look_at <-2,0.5,4> right <1.6,0,0> up <0,1.2,0> "
                              "direction <0,0,2> }", W, H);
    sr_ray r;
    int x, y;
    (void)state;
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            sr_camera_ray(&ctx->cam, &ctx->cfg, (sr_real)(x + 0.5), (sr_real)(y + 0.5), &r);
            ASSERT_DVEC_NEAR(dv(r.d), expected_dir(&ctx->cam, W, H, x + 0.5, y + 0.5), 1e-6);
            ASSERT_DVEC_NEAR(dv(r.o), dmk(1, 2, -3), 0);
        }
    /* the centre of the image looks at look_at */
    sr_camera_ray(&ctx->cam, &ctx->cfg, SR_R(3.5), SR_R(2.5), &r);
    ASSERT_DVEC_NEAR(dv(r.d), dnorm(dmk(-3, -1.5, 7)), 1e-6);
}

/* Checks the look_at rules for one camera. */
static void check_look_at(const char *text, dvec loc, dvec look, dvec sky, double ld, double lr, double lu,
                          double handed)
{
    sr_context *ctx = cam_ctx(text, 64, 48);
    const sr_camera *c = &ctx->cam;
    dvec D = dv(c->direction), R = dv(c->right), U = dv(c->up);
    dvec dh = dnorm(dsub(look, loc));
    dvec rh = dnorm(dcross(sky, dh));
    dvec uh = dcross(dh, rh);
    ASSERT_DVEC_NEAR(dv(c->location), loc, 1e-6);
    SR_ASSERT_NEAR(dlen(D), ld, 1e-5 * ld);
    SR_ASSERT_NEAR(dlen(R), lr, 1e-5 * lr);
    SR_ASSERT_NEAR(dlen(U), lu, 1e-5 * lu);
    ASSERT_DVEC_NEAR(D, dscale(dh, ld), 1e-5);
    ASSERT_DVEC_NEAR(R, dscale(rh, handed * lr), 1e-5);
    ASSERT_DVEC_NEAR(U, dscale(uh, lu), 1e-5);
    /* handedness kept */
    assert_true(ddot(dcross(U, D), R) * handed > 0);
    /* an orthogonal frame, right perpendicular to sky */
    SR_ASSERT_NEAR(ddot(D, R), 0, 1e-5);
    SR_ASSERT_NEAR(ddot(D, U), 0, 1e-5);
    SR_ASSERT_NEAR(ddot(R, U), 0, 1e-5);
    SR_ASSERT_NEAR(ddot(R, sky), 0, 1e-5);
}

static void test_look_at_keeps_lengths_and_handedness(void **state)
{
    dvec sky = dmk(0, 1, 0);
    (void)state;
    check_look_at("camera { location <1,2,3> look_at <4,-1,7> }", dmk(1, 2, 3), dmk(4, -1, 7), sky, 1, 1.33, 1, 1);
    check_look_at("camera { location <0,2.5,-9> look_at <0,1,0> }", dmk(0, 2.5, -9), dmk(0, 1, 0), sky, 1, 1.33, 1, 1);
    check_look_at("camera { location <-3,1,2> look_at <5,0,-1> right <1.6,0,0> up <0,1.2,0> direction <0,0,2> }",
                  dmk(-3, 1, 2), dmk(5, 0, -1), sky, 2, 1.6, 1.2, 1);
    /* right-handed: right = -1.33 x gives h = -1, kept through look_at */
    check_look_at("camera { right <-1.33,0,0> location <1,2,3> look_at <4,-1,7> }", dmk(1, 2, 3), dmk(4, -1, 7),
                  sky, 1, 1.33, 1, -1);
    /* a tilted sky */
    check_look_at("camera { location <0,0,-5> look_at <1,1,0> sky <0.3,1,0> }", dmk(0, 0, -5), dmk(1, 1, 0),
                  dmk(0.3, 1, 0), 1, 1.33, 1, 1);
}

/* By hand: looking along +x from the origin in POV-Ray's left-handed frame
 * (a quarter turn to the right), right becomes -z and up stays +y:
 * R^ = y x x = -z, U^ = x x -z = y. */
static void test_look_at_along_x(void **state)
{
    sr_context *ctx = cam_ctx("camera { look_at <10,0,0> }", 64, 48);
    (void)state;
    ASSERT_DVEC_NEAR(dv(ctx->cam.direction), dmk(1, 0, 0), 1e-6);
    ASSERT_DVEC_NEAR(dv(ctx->cam.right), dmk(0, 0, -1.33), 1e-6);
    ASSERT_DVEC_NEAR(dv(ctx->cam.up), dmk(0, 1, 0), 1e-6);
}

/* sky <1,0,0> looking along z: R^ = x x z = -y, U^ = z x -y = x: the image's
 * up is the sky. */
static void test_sky(void **state)
{
    sr_context *ctx = cam_ctx("camera { location <0,0,0> look_at <0,0,1> sky <1,0,0> }", 64, 48);
    (void)state;
    ASSERT_DVEC_NEAR(dv(ctx->cam.up), dmk(1, 0, 0), 1e-6);
    ASSERT_DVEC_NEAR(dv(ctx->cam.right), dmk(0, -1.33, 0), 1e-6);
    ASSERT_DVEC_NEAR(dv(ctx->cam.direction), dmk(0, 0, 1), 1e-6);
}

static void assert_same_camera(const char *a, const char *b)
{
    sr_camera ca, cb;
    ca = cam_ctx(a, 64, 48)->cam;
    cb = cam_ctx(b, 64, 48)->cam;
    ASSERT_DVEC_NEAR(dv(ca.location), dv(cb.location), 0);
    ASSERT_DVEC_NEAR(dv(ca.direction), dv(cb.direction), 0);
    ASSERT_DVEC_NEAR(dv(ca.right), dv(cb.right), 0);
    ASSERT_DVEC_NEAR(dv(ca.up), dv(cb.up), 0);
}

/* POV-Ray applies the items in a fixed order whatever the file's. */
static void test_item_order(void **state)
{
    sr_context *ctx;
    (void)state;
    /* look_at before location still looks from the location */
    assert_same_camera("camera { look_at <1,0,3> location <0,1,-5> }", "camera { location <0,1,-5> look_at <1,0,3> }");
    ctx = cam_ctx("camera { look_at <0,1,3> location <0,1,-5> }", 64, 48);
    ASSERT_DVEC_NEAR(dv(ctx->cam.direction), dmk(0, 0, 1), 1e-6);
    /* angle uses |right| whether right comes before or after it */
    assert_same_camera("camera { angle 90 right <2,0,0> }", "camera { right <2,0,0> angle 90 }");
    ctx = cam_ctx("camera { angle 90 right <2,0,0> }", 64, 48);
    SR_ASSERT_NEAR(dlen(dv(ctx->cam.direction)), 1.0, 1e-5);   /* 2 / tan 45 / 2 */
    /* direction after angle is still normalised by angle */
    assert_same_camera("camera { angle 60 direction <0,0,5> }", "camera { direction <0,0,5> angle 60 }");
    /* look_at before right, up, direction */
    assert_same_camera("camera { look_at <3,1,4> right <1.6,0,0> up <0,1.2,0> direction <0,0,2> }",
                       "camera { right <1.6,0,0> up <0,1.2,0> direction <0,0,2> look_at <3,1,4> }");
}

static void test_angle(void **state)
{
    static const double angles[] = { 10, 45, 60, 90, 120, 170 };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof angles / sizeof angles[0]; i++) {
        char text[160];
        double a = angles[i], want = 1.33 / tan(a * SR_TEST_PI / 360) / 2;
        sr_context *ctx;
        sr_ray r;
        snprintf(text, sizeof text, "camera { angle %g }", a);
        ctx = cam_ctx(text, 64, 48);
        SR_ASSERT_NEAR(dlen(dv(ctx->cam.direction)), want, 2e-6 * (1 + want));
        ASSERT_DVEC_NEAR(dnorm(dv(ctx->cam.direction)), dmk(0, 0, 1), 1e-6);
        /* the horizontal field of view: the left edge of the image (px = 0)
         * is a/2 from the view axis */
        sr_camera_ray(&ctx->cam, &ctx->cfg, 0, SR_R(24), &r);
        SR_ASSERT_NEAR(acos(ddot(dv(r.d), dmk(0, 0, 1))) * 180 / SR_TEST_PI, a / 2, 1e-3);
        /* and after look_at the length is the same */
        snprintf(text, sizeof text, "camera { location <1,1,1> angle %g look_at <3,0,-2> }", a);
        ctx = cam_ctx(text, 64, 48);
        SR_ASSERT_NEAR(dlen(dv(ctx->cam.direction)), want, 2e-6 * (1 + want));
    }
    /* direction's length does not matter with angle: it is normalised first */
    {
        sr_context *ctx = cam_ctx("camera { direction <0,0,5> angle 90 }", 64, 48);
        SR_ASSERT_NEAR(dlen(dv(ctx->cam.direction)), 0.665, 1e-5);
    }
}

static void test_up_and_right_scale_the_image(void **state)
{
    sr_context *ctx = cam_ctx("camera { up <0,2,0> right <3,0,0> }", 10, 10);
    sr_ray r;
    (void)state;
    /* the top-right corner: D + R/2 + U/2 = (1.5, 1, 1) */
    sr_camera_ray(&ctx->cam, &ctx->cfg, SR_R(10), 0, &r);
    ASSERT_DVEC_NEAR(dv(r.d), dnorm(dmk(1.5, 1, 1)), 1e-6);
}

/* ---- end to end: which pixels see what ---------------------------------- */

static int render_row(sr_context *ctx, int y, uint8_t *rgb)
{
    sr_worker w;
    sr_worker_init(&w);
    return sr_render_line(ctx, &w, y, rgb);
}

/* A row of 4 pixels through the default camera: at z = 10 the pixel
 * centres x0 = -3/8, -1/8, 1/8, 3/8 land on x = 13.3 x0 = -4.99, -1.66,
 * 1.66, 4.99, and the pixels' left corners on -6.65, -3.33, 0, 3.33. Two
 * white bars at |x| in [4.5, 5.5] are seen by pixels 0 and 3 only if rays go
 * through pixel centres (through corners, no pixel sees the left bar). */
static void test_render_uses_pixel_centres_horizontally(void **state)
{
    const char *scene =
        "box { <-5.5,-100,10>, <-4.5,100,11> pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n"
        "box { <4.5,-100,10>, <5.5,100,11> pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n";
    sr_context *ctx = cam_ctx(scene, 4, 1);
    uint8_t rgb[4 * 3];
    (void)state;
    assert_int_equal(render_row(ctx, 0, rgb), SR_OK);
    assert_int_equal(rgb[0], 255);
    assert_int_equal(rgb[3], 0);
    assert_int_equal(rgb[6], 0);
    assert_int_equal(rgb[9], 255);
}

/* A column of 4 pixels: y0 = 3/8 for row 0 (the top) lands on y = 3.75 at
 * z = 10; a bar at y in [3.25, 4.25] is seen by row 0 only. */
static void test_render_uses_pixel_centres_vertically(void **state)
{
    const char *scene =
        "box { <-100,3.25,10>, <100,4.25,11> pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }\n";
    sr_context *ctx = cam_ctx(scene, 1, 4);
    uint8_t rgb[3];
    int y;
    (void)state;
    for (y = 0; y < 4; y++) {
        assert_int_equal(render_row(ctx, y, rgb), SR_OK);
        assert_int_equal(rgb[0], y == 0 ? 255 : 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_camera),
        cmocka_unit_test(test_pixel_centres),
        cmocka_unit_test(test_pixel_mapping_turned_camera),
        cmocka_unit_test(test_look_at_keeps_lengths_and_handedness),
        cmocka_unit_test(test_look_at_along_x),
        cmocka_unit_test(test_sky),
        cmocka_unit_test(test_item_order),
        cmocka_unit_test(test_angle),
        cmocka_unit_test(test_up_and_right_scale_the_image),
        cmocka_unit_test(test_render_uses_pixel_centres_horizontally),
        cmocka_unit_test(test_render_uses_pixel_centres_vertically),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
