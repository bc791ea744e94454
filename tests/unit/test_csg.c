/* test_csg.c - union, merge, object { } and declared objects (src/parse_csg.c):
 * what each leaves in the scene (objects, their geometry and materials),
 * POV-Ray's texture rules for a group's children, copies that do not
 * share what their modifiers change, and the errors with their line:col.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "sr_test.h"
#include "parse.h"
#include "shape.h"

/* the core's scalar as a double (the float build: scenes are not rescaled) */
static double D(sr_real x)
{
    return (double)x;
}

static sr_test_block blk;
static sr_error err;
static sr_context *ctx;

static sr_status run(const char *src)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = 32;
    cfg.height = 24;
    cfg.gamma_milli = 1000u;
    memset(&err, 0, sizeof err);
    return sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, src, strlen(src), "test.pov", &err);
}

static void load(const char *src)
{
    sr_status st = run(src);
    if (st != SR_OK) {
        print_error("unexpected %s at %d:%d: %s\nscene: %s\n", sr_strerror(st), err.line, err.col, err.msg, src);
        fail();
    }
}

static void expect_err(const char *src, sr_status st, int line, int col, const char *msg)
{
    sr_status got = run(src);
    if (got != st || err.line != line || err.col != col || !strstr(err.msg, msg)) {
        print_error("scene: %s\n  got %s at %d:%d: \"%s\"\n  expected %s at %d:%d: \"...%s...\"\n", src,
                    sr_strerror(got), err.line, err.col, got == SR_OK ? "" : err.msg, sr_strerror(st), line, col,
                    msg);
        fail();
    }
}

static const sr_material *mat(int i)
{
    return &ctx->materials[ctx->objects[i].material];
}

/* red component of object i's pigment, x 10, rounded (exact for tenths) */
static int red10(int i)
{
    return (int)(D(mat(i)->pigment.r) * 10 + 0.5);
}

static void test_union_children(void **state)
{
    (void)state;
    load("union { sphere { 0, 1 } box { 0, 1 } sphere { x, 1 } }");
    assert_int_equal(ctx->nobjects, 3);
    /* merge is the same for opaque objects; an empty union adds nothing */
    load("merge { sphere { 0, 1 } sphere { x, 1 } } union { }");
    assert_int_equal(ctx->nobjects, 2);
    /* nested unions and directives inside */
    load("union { union { sphere { 0, 1 } union { box { 0, 1 } } } #declare I = 0; #while (I < 3) sphere { 0, 1 } "
         "#declare I = I + 1; #end }");
    assert_int_equal(ctx->nobjects, 5);
}

static void test_group_transforms(void **state)
{
    (void)state;
    /* translate and uniform scale move each child in its own form */
    load("union { sphere { <1, 0, 0>, 1 } box { 0, 1 } scale 2 translate <0, 3, 0> }");
    assert_int_equal(ctx->objects[0].type, SR_OBJ_SPHERE);
    SR_ASSERT_NEAR(D(ctx->objects[0].g.sphere.centre.x), 2, 1e-4);
    SR_ASSERT_NEAR(D(ctx->objects[0].g.sphere.centre.y), 3, 1e-4);
    SR_ASSERT_NEAR(D(ctx->objects[0].g.sphere.radius), 2, 1e-4);
    assert_int_equal(ctx->objects[1].type, SR_OBJ_BOX);
    SR_ASSERT_NEAR(D(ctx->objects[1].g.box.hi.y), 5, 1e-4);
    /* a rotate turns the sphere's centre, and makes the box transformed;
     * a child transformed already takes the group's rotate into the same
     * transform */
    load("union { sphere { <1, 0, 0>, 1 } box { 0, 1 rotate 10 * y } rotate 90 * z }");
    SR_ASSERT_NEAR(D(ctx->objects[0].g.sphere.centre.y), 1, 1e-4);
    assert_int_equal(ctx->objects[1].type, SR_OBJ_TRANSFORMED);
    {
        /* the box's corner (1, 0, 0) after rotate 10 y then 90 z */
        const sr_xform *xf = ctx->objects[1].g.xf;
        double c = cos(10 * SR_TEST_PI / 180), s = sin(10 * SR_TEST_PI / 180);
        /* rotate y by 10: (1,0,0) -> (c, 0, -s)... POV-Ray's left-handed sense: (c, 0, s) */
        double wx = D(xf->fwd[0][0]), wy = D(xf->fwd[1][0]);
        SR_ASSERT_NEAR(wx, 0, 1e-4);
        SR_ASSERT_NEAR(wy, c, 1e-4);
        (void)s;
    }
    /* no_shadow on the group reaches every child */
    load("union { sphere { 0, 1 } box { 0, 1 } no_shadow } sphere { 0, 1 }");
    assert_int_equal(ctx->objects[0].no_shadow, 1);
    assert_int_equal(ctx->objects[1].no_shadow, 1);
    assert_int_equal(ctx->objects[2].no_shadow, 0);
}

static void test_group_textures(void **state)
{
    (void)state;
    /* the group's texture goes to the children without one of their own */
    load("union { sphere { 0, 1 } sphere { 0, 1 pigment { rgb 0.2 } } sphere { 0, 1 finish { phong 1 } } "
         "pigment { rgb 0.7 } }");
    assert_int_equal(red10(0), 7);
    assert_int_equal(red10(1), 2);
    assert_int_equal(red10(2), 0);     /* its own texture: default pigment, black */
    /* an inner union's texture stays; an untextured inner union takes the outer one's */
    load("union { union { sphere { 0, 1 } pigment { rgb 0.3 } } union { sphere { 0, 1 } } pigment { rgb 0.9 } }");
    assert_int_equal(red10(0), 3);
    assert_int_equal(red10(1), 9);
    /* no texture anywhere: POV-Ray's default (black) */
    load("union { sphere { 0, 1 } }");
    assert_int_equal(red10(0), 0);
    /* the group's finish alone: children get it with the default pigment */
    load("union { sphere { 0, 1 } finish { phong 0.5 } }");
    SR_ASSERT_NEAR(D(mat(0)->finish.phong), 0.5, 1e-4);
}

static void test_declared(void **state)
{
    (void)state;
    /* a declaration alone adds no object; each copy adds its objects */
    load("#declare B = sphere { 0, 1 } #declare U = union { object { B } box { 0, 1 } }");
    assert_int_equal(ctx->nobjects, 0);
    load("#declare U = union { sphere { 0, 1 } box { 0, 1 } } object { U } object { U } object { U }");
    assert_int_equal(ctx->nobjects, 6);
    /* copies do not share what their modifiers change */
    load("#declare C = cylinder { 0, y, 1 } object { C translate x } object { C }");
    SR_ASSERT_NEAR(D(ctx->objects[0].g.cone->base.x), 1, 1e-4);
    SR_ASSERT_NEAR(D(ctx->objects[1].g.cone->base.x), 0, 1e-4);
    load("#declare T = box { 0, 1 rotate 30 * y } object { T rotate 60 * y } object { T }");
    assert_true(ctx->objects[0].g.xf != ctx->objects[1].g.xf);
    SR_ASSERT_NEAR(D(ctx->objects[0].g.xf->fwd[0][0]), 0, 1e-4);      /* cos 90 */
    SR_ASSERT_NEAR(D(ctx->objects[1].g.xf->fwd[0][0]), cos(SR_TEST_PI / 6), 1e-4);
    /* a textured object's copy: its pigment replaced, its finish kept */
    load("#declare B = sphere { 0, 1 pigment { rgb 0.2 } finish { phong 0.7 } } object { B pigment { rgb 0.6 } } "
         "object { B }");
    assert_int_equal(red10(0), 6);
    SR_ASSERT_NEAR(D(mat(0)->finish.phong), 0.7, 1e-4);
    assert_int_equal(red10(1), 2);
    /* an untextured declared union: a copy's texture reaches its children,
     * a textured child keeps its own */
    load("#declare U = union { sphere { 0, 1 } sphere { 0, 1 pigment { rgb 0.1 } } } object { U pigment { rgb 0.8 } }");
    assert_int_equal(red10(0), 8);
    assert_int_equal(red10(1), 1);
    /* a textured declared union: the copy's pigment changes its texture */
    load("#declare U = union { sphere { 0, 1 } pigment { rgb 0.4 } } object { U pigment { rgb 0.5 } } object { U }");
    assert_int_equal(red10(0), 5);
    assert_int_equal(red10(1), 4);
    /* a copy in a textured union keeps its declared texture */
    load("#declare B = sphere { 0, 1 pigment { rgb 0.3 } } union { object { B } sphere { 0, 1 } pigment { rgb 1 } }");
    assert_int_equal(red10(0), 3);
    assert_int_equal(red10(1), 10);
    /* object { } of an object written in place; #local in a macro; redeclared */
    load("object { sphere { 0, 1 } translate 2 * x }");
    SR_ASSERT_NEAR(D(ctx->objects[0].g.sphere.centre.x), 2, 1e-4);
    load("#macro M() #local L = sphere { 0, 1 }; object { L } object { L } #end M()");
    assert_int_equal(ctx->nobjects, 2);
    load("#declare A = sphere { 0, 1 } #declare A = union { object { A } object { A translate x } } object { A }");
    assert_int_equal(ctx->nobjects, 2);
    /* a declared mesh: one object per triangle, recoloured as one */
    load("#declare M = mesh { triangle { 0, x, y } triangle { 0, y, z } pigment { rgb 0.2 } } "
         "object { M pigment { rgb 0.9 } }");
    assert_int_equal(ctx->nobjects, 2);
    assert_int_equal(red10(0), 9);
    assert_int_equal(red10(1), 9);
}

static void test_errors(void **state)
{
    (void)state;
    expect_err("object { Nope }", SR_ERR_SYNTAX, 1, 10, "undeclared identifier");
    expect_err("#declare N = 2;\nobject { N }", SR_ERR_SYNTAX, 2, 10, "not a declared object");
    expect_err("#declare Q = quadric { <1, 1, 1>, 0, 0, -1 }\nobject { Q }", SR_ERR_UNSUPPORTED, 2, 10, "quadric");
    expect_err("union { sphere { 0, 1 } pigment { rgb 1 } box { 0, 1 } }", SR_ERR_SYNTAX, 1, 43,
               "an object after the modifiers");
    expect_err("union { sphere { 0, 1 } light_source { 0, rgb 1 } }", SR_ERR_UNSUPPORTED, 1, 25, "light_source");
    expect_err("#declare B = sphere { 0, 1 }\nsphere { B }", SR_ERR_SYNTAX, 2, 10, "");
    expect_err("#declare B = sphere { 0, 1 }\nsphere { 0, B + 1 }", SR_ERR_SYNTAX, 2, 15, "object cannot be used");
    expect_err("intersection { sphere { 0, 1 } }", SR_ERR_UNSUPPORTED, 1, 1, "intersection");
    expect_err("#declare L = light_source { 0, rgb 1 }", SR_ERR_UNSUPPORTED, 1, 14, "light_source");
    /* a pattern moved by a matrix on a group: refused as on an object */
    expect_err("union { sphere { 0, 1 pigment { checker } } matrix <1,0,0, 0,1,0, 0,0,1, 0,0,0> }", SR_ERR_UNSUPPORTED,
               1, 45, "matrix and transform on an object with a pattern");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_union_children),
        cmocka_unit_test(test_group_transforms),
        cmocka_unit_test(test_group_textures),
        cmocka_unit_test(test_declared),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
