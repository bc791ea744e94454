/* test_lens.c - focal blur: the thin-lens rays of src/camera.c
 * (sr_camera_lens_ray) and the blur plan.
 *
 * POV-Ray 3.7, measured (tests/parity/POVRAY-FACTS.md, "Focal blur"): the
 * lens offset is (aperture/2) p with p in a disc of radius 1/2, so the lens
 * is a disc of radius aperture/4 around the camera location in the
 * right/up plane; the focal distance is
 * |focal_point - location| (|direction| without focal_point) and the focal
 * surface is the plane perpendicular to the view direction at that
 * distance. Every lens ray of one image point meets the pinhole ray there.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "camera.h"

static sr_test_block blk;

static dvec dnorm(dvec a)
{
    double l = dlen(a);
    return dmk(a.x / l, a.y / l, a.z / l);
}

/* Where a ray meets the plane (X - loc) . axis = F. */
static dvec on_focal_plane(const sr_ray *r, dvec loc, dvec axis, double F)
{
    dvec o = dv(r->o), d = dv(r->d);
    double s = (F - ddot(dsub(o, loc), axis)) / ddot(d, axis);
    return dmadd(o, d, s);
}

static const char *blur_scene =
    "camera { location <0,0,-5> look_at <0,0,0> aperture 1 blur_samples 16 focal_point <0,0,3> }";

static void test_focal_distance(void **state)
{
    sr_context *ctx;
    (void)state;
    ctx = sr_test_ctx(&blk, blur_scene, 32, 24);
    SR_ASSERT_NEAR(ctx->cam.focal_distance, 8, 1e-5);
    SR_ASSERT_NEAR(ctx->cam.aperture, 1, 0);
    /* off axis: the distance to the point, not its depth */
    ctx = sr_test_ctx(&blk, "camera { location <0,0,-5> look_at <0,0,0> aperture 1 blur_samples 4 "
                            "focal_point <2,0,3> }", 32, 24);
    SR_ASSERT_NEAR(ctx->cam.focal_distance, sqrt(68.0), 1e-5);
    /* no focal_point: |direction| */
    ctx = sr_test_ctx(&blk, "camera { direction <0,0,2> aperture 1 blur_samples 4 }", 32, 24);
    SR_ASSERT_NEAR(ctx->cam.focal_distance, 2, 1e-6);
    ctx = sr_test_ctx(&blk, "camera { location <0,0,-5> look_at <0,0,0> angle 90 aperture 1 blur_samples 4 }",
                      32, 24);
    SR_ASSERT_NEAR(ctx->cam.focal_distance, 0.665, 1e-5);
}

static void test_plan_blur_samples(void **state)
{
    sr_plan plan;
    (void)state;
    sr_get_plan(sr_test_ctx(&blk, blur_scene, 32, 24), &plan);
    assert_int_equal(plan.blur_samples, 16);
    /* aperture 0: a pinhole, one ray per pixel */
    sr_get_plan(sr_test_ctx(&blk, "camera { aperture 0 blur_samples 16 }", 32, 24), &plan);
    assert_int_equal(plan.blur_samples, 1);
    sr_get_plan(sr_test_ctx(&blk, "camera { location <0,0,-5> }", 32, 24), &plan);
    assert_int_equal(plan.blur_samples, 1);
}

/* The render casts blur_samples primary rays per pixel. */
static void test_render_rays_per_pixel(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk,
                                  "camera { location <0,0,-5> look_at <0,0,0> aperture 0.5 blur_samples 7 }\n"
                                  "sphere { 0, 1 pigment { color rgb 1 } }\n", 6, 4);
    sr_worker w;
    uint8_t rgb[6 * 3];
    int y;
    (void)state;
    sr_worker_init(&w);
    for (y = 0; y < 4; y++)
        assert_int_equal(sr_render_line(ctx, &w, y, rgb), SR_OK);
    assert_int_equal(w.stats.pixels, 24);
    assert_int_equal(w.stats.primary_rays, 24 * 7);
}

/* Lens points over the whole square [-1/2, 1/2]^2 land in the disc of
 * radius aperture/4 around the location, in the right/up plane. */
static void check_lens_disc(const char *scene, double aperture)
{
    sr_context *ctx = sr_test_ctx(&blk, scene, 32, 24);
    const sr_camera *c = &ctx->cam;
    dvec loc = dv(c->location), axis = dnorm(dv(c->direction));
    double R = aperture / 4, rmax = 0;
    int i, j;
    for (i = 0; i <= 32; i++)
        for (j = 0; j <= 32; j++) {
            sr_real lu = (sr_real)(i / 32.0 - 0.5), lv = (sr_real)(j / 32.0 - 0.5);
            sr_ray r;
            dvec off;
            sr_camera_lens_ray(c, &ctx->cfg, SR_R(11.3), SR_R(7.8), lu, lv, &r);
            off = dsub(dv(r.o), loc);
            assert_true(dlen(off) <= R * (1 + 1e-5) + 1e-6);
            SR_ASSERT_NEAR(ddot(off, axis), 0, 1e-6);
            SR_ASSERT_NEAR(dlen(dv(r.d)), 1, 1e-6);
            if (dlen(off) > rmax)
                rmax = dlen(off);
            /* the square's boundary maps to the disc's edge */
            if (i == 0 || j == 0 || i == 32 || j == 32)
                SR_ASSERT_NEAR(dlen(off), R, 1e-5 * (1 + R));
        }
    SR_ASSERT_NEAR(rmax, R, 1e-5 * (1 + R));
}

static void test_lens_origins_in_disc(void **state)
{
    (void)state;
    check_lens_disc(blur_scene, 1);
    check_lens_disc("camera { location <1,2,-3> look_at <-2,0.5,4> aperture 2 blur_samples 9 }", 2);
    check_lens_disc("camera { location <0,3,0> look_at <5,0,5> sky <0.2,1,0> aperture 0.3 blur_samples 9 }", 0.3);
}

/* The lens centre is the pinhole. */
static void test_lens_centre_is_pinhole(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk, blur_scene, 32, 24);
    sr_ray a, b;
    (void)state;
    sr_camera_lens_ray(&ctx->cam, &ctx->cfg, SR_R(3.25), SR_R(20.5), 0, 0, &a);
    sr_camera_ray(&ctx->cam, &ctx->cfg, SR_R(3.25), SR_R(20.5), &b);
    SR_ASSERT_NEAR(a.o.x, b.o.x, 1e-6);
    SR_ASSERT_NEAR(a.o.y, b.o.y, 1e-6);
    SR_ASSERT_NEAR(a.o.z, b.o.z, 1e-6);
    SR_ASSERT_NEAR(a.d.x, b.d.x, 1e-6);
    SR_ASSERT_NEAR(a.d.y, b.d.y, 1e-6);
    SR_ASSERT_NEAR(a.d.z, b.d.z, 1e-6);
}

/* Shirley-Chiu's map is area-preserving: uniform lens points over the
 * square are uniform over the disc - half of them within R/sqrt 2, a
 * quarter in each quadrant. */
static void test_lens_uniform_over_disc(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk, blur_scene, 32, 24);
    const sr_camera *c = &ctx->cam;
    dvec loc = dv(c->location), ru = dnorm(dv(c->right)), uu = dnorm(dv(c->up));
    const int N = 64;
    int i, j, inner = 0, quad[4] = { 0, 0, 0, 0 };
    double R = 0.25;
    (void)state;
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            sr_ray r;
            dvec off;
            sr_camera_lens_ray(c, &ctx->cfg, 16, 12, (sr_real)((i + 0.5) / N - 0.5), (sr_real)((j + 0.5) / N - 0.5), &r);
            off = dsub(dv(r.o), loc);
            if (dlen(off) < R / sqrt(2.0))
                inner++;
            quad[(ddot(off, ru) > 0) + 2 * (ddot(off, uu) > 0)]++;
        }
    SR_ASSERT_NEAR((double)inner / (N * N), 0.5, 0.02);
    for (i = 0; i < 4; i++)
        SR_ASSERT_NEAR((double)quad[i] / (N * N), 0.25, 0.01);
}

/* All rays of one image point meet where the pinhole ray crosses the
 * focal plane (perpendicular to the view axis at the focal distance). */
static void check_focus(const char *scene)
{
    sr_context *ctx = sr_test_ctx(&blk, scene, 40, 30);
    const sr_camera *c = &ctx->cam;
    dvec loc = dv(c->location), axis = dnorm(dv(c->direction));
    double F = c->focal_distance;
    static const double pts[][2] = { { 20, 15 }, { 0.5, 0.5 }, { 39.5, 29.5 }, { 7.25, 22.75 }, { 33, 4 } };
    size_t k;
    int i, j;
    for (k = 0; k < sizeof pts / sizeof pts[0]; k++) {
        sr_ray pin;
        dvec target;
        sr_camera_ray(c, &ctx->cfg, (sr_real)pts[k][0], (sr_real)pts[k][1], &pin);
        target = on_focal_plane(&pin, loc, axis, F);
        SR_ASSERT_NEAR(ddot(dsub(target, loc), axis), F, 1e-4 * F);
        for (i = 0; i <= 8; i++)
            for (j = 0; j <= 8; j++) {
                sr_ray r;
                dvec hit;
                sr_camera_lens_ray(c, &ctx->cfg, (sr_real)pts[k][0], (sr_real)pts[k][1], (sr_real)(i / 8.0 - 0.5),
                                   (sr_real)(j / 8.0 - 0.5), &r);
                hit = on_focal_plane(&r, loc, axis, F);
                SR_ASSERT_NEAR(hit.x, target.x, 2e-5 * (1 + F));
                SR_ASSERT_NEAR(hit.y, target.y, 2e-5 * (1 + F));
                SR_ASSERT_NEAR(hit.z, target.z, 2e-5 * (1 + F));
            }
    }
}

static void test_lens_rays_meet_on_focal_plane(void **state)
{
    (void)state;
    check_focus(blur_scene);
    /* an off-axis focal point: the plane is at |focal_point - location| */
    check_focus("camera { location <0,0,-5> look_at <0,0,0> aperture 1 blur_samples 16 focal_point <4,3,3> }");
    check_focus("camera { location <1,2,-3> look_at <-2,0.5,4> aperture 2 blur_samples 9 focal_point <0,0,10> }");
    check_focus("camera { location <0,1,-2> direction <0,0,3> aperture 0.7 blur_samples 9 }");
}

/* Off the focal plane the lens rays spread: at depth z the spread is
 * |z - F| / F of the lens diameter (similar triangles), so a point halfway
 * to the focal plane is blurred over half the lens diameter. */
static void test_lens_blur_circle(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk, blur_scene, 32, 24);
    const sr_camera *c = &ctx->cam;
    dvec loc = dv(c->location), axis = dnorm(dv(c->direction));
    double F = c->focal_distance, lo = 1e9, hi = -1e9;
    int i;
    (void)state;
    for (i = 0; i <= 64; i++) {
        sr_ray r;
        dvec p;
        sr_camera_lens_ray(c, &ctx->cfg, 16, 12, (sr_real)(i / 64.0 - 0.5), 0, &r);
        p = on_focal_plane(&r, loc, axis, F / 2);
        if (p.x < lo)
            lo = p.x;
        if (p.x > hi)
            hi = p.x;
    }
    /* the lens diameter is aperture / 2 = 0.5; at F/2 the spread is half */
    SR_ASSERT_NEAR(hi - lo, 0.25, 1e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_focal_distance),
        cmocka_unit_test(test_plan_blur_samples),
        cmocka_unit_test(test_render_rays_per_pixel),
        cmocka_unit_test(test_lens_origins_in_disc),
        cmocka_unit_test(test_lens_centre_is_pinhole),
        cmocka_unit_test(test_lens_uniform_over_disc),
        cmocka_unit_test(test_lens_rays_meet_on_focal_plane),
        cmocka_unit_test(test_lens_blur_circle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
