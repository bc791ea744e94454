/* test_transform.c - transforms (src/parse_transform.c, src/transform.c):
 * which objects keep their own form, what the parsed geometry is, and rays,
 * normals and bounds through a transform, against values worked out by hand
 * (POV-Ray's rotate sense: vrotate(<1,0,0>, y*90) = <0,0,-1>). Built and run
 * against the float core and once more against the fixed one (its
 * tolerances are Q16.16's and the load-time scale's).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "geom.h"
#include "transform.h"

#if SR_FIXED
#define TOL 2e-3
#else
#define TOL 1e-5
#endif

static sr_test_block blk;
static sr_context *ctx;

/* a double as the core's scalar and back (fixed point: Q16.16 steps) */
static sr_real R(double x)
{
#if SR_FIXED
    return (sr_real)llround(x * 65536.0);
#else
    return (sr_real)x;
#endif
}

static double D(sr_real x)
{
#if SR_FIXED
    return (double)x / 65536.0;
#else
    return (double)x;
#endif
}

static const sr_object *first(const char *fmt, ...)
{
    char text[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    ctx = sr_test_ctx(&blk, text, 4, 4);
    assert_true(ctx->nobjects >= 1);
    return &ctx->objects[0];
}

/* the scene's scale (fixed point: 2^k, normalize.c) */
static double scale(void)
{
    return ldexp(1.0, ctx->scale_log2);
}

static sr_status parse(const char *text, sr_error *err)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *c = NULL;
    cfg.width = 4;
    cfg.height = 4;
    return sr_test_create_cfg(&blk, text, &cfg, &c, err);
}

static void expect_err(const char *text, sr_status st, int line, int col, const char *msg)
{
    sr_error err;
    sr_status got = parse(text, &err);
    if (got != st || (line && err.line != line) || (col && err.col != col) || !strstr(err.msg, msg)) {
        print_error("scene: %s\n  got %s at %d:%d: %s\n  expected %s at %d:%d: ...%s...\n", text,
                    sr_strerror(got), err.line, err.col, got == SR_OK ? "" : err.msg, sr_strerror(st), line, col, msg);
        fail();
    }
}

#define SCENE "camera { location <0,0,-5> look_at 0 } light_source { <0,5,-5> rgb 1 } "

/* The cheap forms stay (POV-Ray's Sphere::Rotate, Box::Scale, Plane). */
static void test_cheap_forms_stay(void **state)
{
    const sr_object *o;
    (void)state;
    o = first(SCENE "sphere { <1,0,0>, 0.5 rotate y*90 }");
    assert_int_equal(o->type, SR_OBJ_SPHERE);
    SR_ASSERT_NEAR(D(o->g.sphere.centre.x) / scale(), 0, TOL);
    SR_ASSERT_NEAR(D(o->g.sphere.centre.z) / scale(), -1, TOL);
    o = first(SCENE "box { <0,0,0>, <1,1,1> scale <2,-3,0.5> }");
    assert_int_equal(o->type, SR_OBJ_BOX);
    SR_ASSERT_NEAR(D(o->g.box.lo.y) / scale(), -3, TOL);
    SR_ASSERT_NEAR(D(o->g.box.hi.x) / scale(), 2, TOL);
    SR_ASSERT_NEAR(D(o->g.box.hi.z) / scale(), 0.5, TOL);
    /* a plane takes every transform: y = 1 turned about z by 90 is x = -1 */
    o = first(SCENE "sphere { 0, 1 } plane { y, 1 rotate z*90 }");
    o = &ctx->objects[1];
    assert_int_equal(o->type, SR_OBJ_PLANE);
    SR_ASSERT_NEAR(D(o->g.plane.normal.x), -1, TOL);
    SR_ASSERT_NEAR(D(o->g.plane.normal.y), 0, TOL);
    SR_ASSERT_NEAR(D(o->g.plane.dist) / scale(), 1, TOL);
    /* a non-uniform scale: n.p = d with n = (S^-1 n) / |S^-1 n| */
    o = first(SCENE "sphere { 0, 1 } plane { <1,1,0>, 1 scale <2,1,1> translate <0,3,0> }");
    o = &ctx->objects[1];
    assert_int_equal(o->type, SR_OBJ_PLANE);
    /* the plane x + y = sqrt 2 (unit normal <1,1,0>/sqrt 2, distance 1),
     * x scaled by 2: x/2 + y = sqrt 2, then y moved by 3 */
    SR_ASSERT_NEAR(D(o->g.plane.normal.x), 0.5 / sqrt(1.25), TOL);
    SR_ASSERT_NEAR(D(o->g.plane.normal.y), 1 / sqrt(1.25), TOL);
    SR_ASSERT_NEAR(D(o->g.plane.dist) / scale(), (sqrt(2.0) + 3) / sqrt(1.25), TOL * 4);
}

/* A rotated box and a non-uniformly scaled sphere become transformed. */
static void test_transformed_forms(void **state)
{
    const sr_object *o;
    (void)state;
    o = first(SCENE "box { -1, 1 rotate <0,45,0> }");
    assert_int_equal(o->type, SR_OBJ_TRANSFORMED);
    assert_int_equal(o->g.xf->base.type, SR_OBJ_BOX);
    assert_true(sr_object_bounded(o));
    assert_true(sr_object_convex_solid(o));
    o = first(SCENE "sphere { 0, 1 scale <2,1,1> }");
    assert_int_equal(o->type, SR_OBJ_TRANSFORMED);
    assert_int_equal(o->g.xf->base.type, SR_OBJ_SPHERE);
    o = first(SCENE "sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 0,0,0> }");
    assert_int_equal(o->type, SR_OBJ_TRANSFORMED);
}

/* An ellipsoid x^2/4 + y^2 + z^2 = 1: hits and normals by hand. */
static void test_ellipsoid_rays(void **state)
{
    const sr_object *o;
    sr_ray r;
    sr_hit h;
    sr_vec3 n;
    double s, k;
    (void)state;
    o = first(SCENE "sphere { 0, 1 scale <2,1,1> }");
    s = scale();
    sr_ray_init(&r, sr_v3(R(-5 * s), 0, 0), sr_v3(R(1), 0, 0));
    assert_true(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    SR_ASSERT_NEAR(D(h.t) / s, 3, TOL);
    n = sr_object_normal(o, &h, sr_v3_madd(r.o, r.d, h.t));
    SR_ASSERT_NEAR(D(n.x), -1, TOL);
    /* from (1, -5, 0) up y: y = -sqrt(3)/2, normal ~ (x/4, y, 0) */
    sr_ray_init(&r, sr_v3(R(1 * s), R(-5 * s), 0), sr_v3(0, R(1), 0));
    assert_true(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    SR_ASSERT_NEAR(D(h.t) / s, 5 - sqrt(3.0) / 2, TOL);
    n = sr_object_normal(o, &h, sr_v3_madd(r.o, r.d, h.t));
    k = sqrt(0.0625 + 0.75);
    SR_ASSERT_NEAR(D(n.x), 0.25 / k, TOL * 2);
    SR_ASSERT_NEAR(D(n.y), -sqrt(3.0) / 2 / k, TOL * 2);
    /* a ray past it (x = 2.1 is outside the ellipse) misses */
    sr_ray_init(&r, sr_v3(R(2.1 * s), R(-5 * s), 0), sr_v3(0, R(1), 0));
    assert_false(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    /* from inside: the far side */
    sr_ray_init(&r, sr_v3(0, 0, 0), sr_v3(R(1), 0, 0));
    assert_true(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    SR_ASSERT_NEAR(D(h.t) / s, 2, TOL);
    /* tmax in world units */
    sr_ray_init(&r, sr_v3(R(-5 * s), 0, 0), sr_v3(R(1), 0, 0));
    assert_false(sr_object_intersect(o, &r, SR_RAY_TMIN, R(2.9 * s), &h));
}

/* A box turned 45 degrees about y: its corner faces the camera, its world
 * bounds are the turned corners' (x, z within sqrt 2). */
static void test_rotated_box(void **state)
{
    const sr_object *o;
    sr_ray r;
    sr_hit h;
    sr_vec3 lo, hi, n;
    double s;
    (void)state;
    o = first(SCENE "box { -1, 1 rotate y*45 }");
    s = scale();
    sr_object_bounds(o, &lo, &hi);
    SR_ASSERT_NEAR(D(lo.x) / s, -sqrt(2.0), TOL * 2);
    SR_ASSERT_NEAR(D(hi.z) / s, sqrt(2.0), TOL * 2);
    SR_ASSERT_NEAR(D(hi.y) / s, 1, TOL * 2);
    /* from (0.3, 0, -5) along z: the face x' = ... at z = -sqrt2 + 0.3 */
    sr_ray_init(&r, sr_v3(R(0.3 * s), 0, R(-5 * s)), sr_v3(0, 0, R(1)));
    assert_true(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    SR_ASSERT_NEAR(D(h.t) / s, 5 - sqrt(2.0) + 0.3, TOL * 2);
    n = sr_object_normal(o, &h, sr_v3_madd(r.o, r.d, h.t));
    SR_ASSERT_NEAR(D(n.x), sqrt(0.5), TOL * 2);
    SR_ASSERT_NEAR(D(n.z), -sqrt(0.5), TOL * 2);
    SR_ASSERT_NEAR(D(n.y), 0, TOL);
}

/* transform { } blocks, declared transforms, inverse. */
static void test_transform_blocks(void **state)
{
    const sr_object *o;
    (void)state;
    /* a block undone by its inverse: the sphere keeps its place and form */
    o = first(SCENE "#declare T = transform { rotate <10,20,30> scale <1,2,3> translate <1,2,3> }\n"
                    "sphere { <0.5,0,0>, 1 transform T transform { T inverse } }");
    assert_int_equal(o->type, SR_OBJ_TRANSFORMED);
    {
        sr_vec3 p = sr_xform_point(o->g.xf, sr_v3(R(0.5 * scale()), 0, 0));
        sr_vec3 c = o->g.xf->base.g.sphere.centre;
        SR_ASSERT_NEAR(D(p.x), D(c.x), TOL * 4 * scale());
        SR_ASSERT_NEAR(D(p.y), D(c.y), TOL * 4 * scale());
    }
    /* a declared transform copied and used inside a block */
    o = first(SCENE "#declare A = transform { translate <1,0,0> }\n#declare B = transform A\n"
                    "sphere { 0, 1 transform { B B } }");
    assert_int_equal(o->type, SR_OBJ_TRANSFORMED);   /* a block is a general transform */
    SR_ASSERT_NEAR(D(o->g.xf->t.x) / scale(), 2, TOL);
    SR_ASSERT_NEAR(D(o->g.xf->t.y), 0, TOL);
}

static void test_errors(void **state)
{
    (void)state;
    expect_err(SCENE "sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,0, 0,0,0> }", SR_ERR_RANGE, 1, 86, "singular matrix");
    expect_err(SCENE "sphere { 0, 1 transform Nope }", SR_ERR_SYNTAX, 1, 96, "declared transform");
    expect_err(SCENE "#declare N = 1; sphere { 0, 1 transform N }", SR_ERR_SYNTAX, 0, 0, "declared transform");
    expect_err(SCENE "box { 0, 1 scale x }", SR_ERR_RANGE, 1, 89, "scale by zero");
    expect_err(SCENE "box { 0, 1 transform { foo } }", SR_ERR_SYNTAX, 0, 0, "translate, rotate, scale");
    expect_err(SCENE "box { 0, 1 rotate <1e7,0,0> }", SR_ERR_RANGE, 0, 0, "out of range");   /* fixed: the number itself */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cheap_forms_stay),
        cmocka_unit_test(test_transformed_forms),
        cmocka_unit_test(test_ellipsoid_rays),
        cmocka_unit_test(test_rotated_box),
        cmocka_unit_test(test_transform_blocks),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
