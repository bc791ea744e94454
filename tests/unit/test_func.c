/* test_func.c - the built-in functions of src/parse_func.c, with POV-Ray's
 * meaning: each value read back through #debug str(...) and compared with
 * the exact (double) value; integers (mod, div, int, floor, ceil on exact
 * inputs) must come out exactly, the series within the math's bar. Built
 * twice: against the float core and, as test_func_fx, the fixed-point core
 * (its bar is Q16.16's: a few steps of 2^-16). Also each function's
 * refusals, with status and line:col, and that a scene may #declare with
 * them (they are keywords POV-Ray reads, not unsupported words).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "sr_test.h"
#include "parse.h"

#if SR_FIXED
#define TOL 2.0e-4       /* Q16.16: the series round at each step */
#else
#define TOL 2.0e-6
#endif

static sr_test_block blk;
static sr_error err;
static sr_context *ctx;
static char text[4096];
static char expr_text[512];
static char said[256];

static void record_warning(void *user, const sr_error *w)
{
    const char *m = strstr(w->msg, "#debug: ");
    (void)user;
    if (m)
        snprintf(said, sizeof said, "%s", m + 8);
}

static sr_status run(const char *src)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = 32;
    cfg.height = 24;
    cfg.gamma_milli = 1000u;
    cfg.warn = record_warning;
    said[0] = '\0';
    memset(&err, 0, sizeof err);
    return sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, src, strlen(src), "test.pov", &err);
}

/* the value of a float expression, as the scene computes it */
static double value(const char *expr)
{
    sr_status st;
    snprintf(text, sizeof text, "#debug str(%s, 0, 9)\nsphere { 0, 1 }", expr);
    st = run(text);
    if (st != SR_OK || !said[0]) {
        print_error("%s: %s at %d:%d: %s\n", expr, sr_strerror(st), err.line, err.col, err.msg);
        fail();
    }
    return strtod(said, NULL);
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

#define EXACT(expr, want) assert_true(value(expr) == (double)(want))
#define NEAR(expr, want) SR_ASSERT_NEAR(value(expr), (want), TOL * (1 + fabs(want)))

static void test_integer_functions(void **state)
{
    (void)state;
    /* mod is fmod: the sign of the dividend */
    EXACT("mod(7, 3)", 1);
    EXACT("mod(-7, 3)", -1);
    EXACT("mod(7, -3)", 1);
    EXACT("mod(7.5, 2)", 1.5);
    EXACT("mod(-7.5, 2)", -1.5);
    EXACT("mod(16383, 16381)", 2);
    EXACT("mod(3, 7)", 3);
    EXACT("mod(0.75, 0.25)", 0);
    /* div truncates the quotient */
    EXACT("div(7, 2)", 3);
    EXACT("div(-7, 2)", -3);
    EXACT("div(7, -2)", -3);
    EXACT("div(16383, 3)", 5461);
    EXACT("div(6, 3)", 2);
    EXACT("int(2.75)", 2);
    EXACT("int(-2.75)", -2);
    EXACT("floor(2.75)", 2);
    EXACT("floor(-2.75)", -3);
    EXACT("floor(-3)", -3);
    EXACT("ceil(2.25)", 3);
    EXACT("ceil(-2.25)", -2);
    EXACT("ceil(4)", 4);
    /* Schrage's step of an LCG mod 16381 (the many_spheres generator):
     * every intermediate an exact integer in both maths */
    {
        long s = 12345, k;
        for (k = 0; k < 3; k++) {
            long q = 16381 / 123, r = 16381 % 123;
            long t = 123 * (s % q) - r * (s / q), ref = (123 * s) % 16381;
            snprintf(expr_text, sizeof expr_text, "123 * mod(%ld, %ld) - %ld * div(%ld, %ld)", s, q, r, s, q);
            EXACT(expr_text, t);
            s = t < 0 ? t + 16381 : t;
            assert_int_equal(s, ref);
        }
    }
}

static void test_trig_and_exp(void **state)
{
    (void)state;
    NEAR("tan(1)", tan(1.0));
    NEAR("tan(-0.3)", tan(-0.3));
    NEAR("atan(3)", atan(3.0));
    NEAR("atan(-0.2)", atan(-0.2));
    NEAR("atan2(1, 1)", atan2(1.0, 1.0));
    NEAR("atan2(-1, -2)", atan2(-1.0, -2.0));
    NEAR("atan2(2, -0.5)", atan2(2.0, -0.5));
    NEAR("atan2(0, -1)", atan2(0.0, -1.0));
    EXACT("atan2(0, 0)", 0);
    NEAR("asin(0.3)", asin(0.3));
    NEAR("asin(-1)", asin(-1.0));
    NEAR("acos(-0.7)", acos(-0.7));
    NEAR("acos(1)", 0.0);
    NEAR("degrees(1)", 57.29577951308232);
    NEAR("degrees(pi / 4)", 45.0);
    NEAR("exp(2.5)", exp(2.5));
    NEAR("exp(-3)", exp(-3.0));
    NEAR("exp(0)", 1.0);
    NEAR("ln(7)", log(7.0));
    NEAR("ln(0.01)", log(0.01));
    NEAR("ln(16000)", log(16000.0));
    NEAR("log(1000)", 3.0);
    NEAR("log(0.5)", log10(0.5));
}

static void test_vector_functions(void **state)
{
    double rx = 30 * SR_TEST_PI / 180, ry = 45 * SR_TEST_PI / 180, rz = 60 * SR_TEST_PI / 180;
    double v[3] = { 1, 2, 3 }, t;
    (void)state;
    NEAR("vlength(<1, 2, 3>)", sqrt(14.0));
    NEAR("vlength(<3, 4, 0>)", 5.0);
    NEAR("vlength(2)", sqrt(12.0));      /* a float is promoted to <2,2,2> */
    EXACT("vdot(<1, 2, 3>, <4, 5, 6>)", 32);
    EXACT("vcross(<1, 2, 3>, <4, 5, 6>).x", -3);
    EXACT("vcross(<1, 2, 3>, <4, 5, 6>).y", 6);
    EXACT("vcross(<1, 2, 3>, <4, 5, 6>).z", -3);
    EXACT("vcross(x, y).z", 1);           /* POV-Ray's: x cross y = z */
    NEAR("vnormalize(<1, 2, 3>).y", 2 / sqrt(14.0));
    NEAR("vlength(vnormalize(<-7, 0.5, 2>))", 1.0);
    /* vrotate: about x, then y, then z, as POV-Ray's rotate */
    t = v[1] * cos(rx) - v[2] * sin(rx); v[2] = v[1] * sin(rx) + v[2] * cos(rx); v[1] = t;
    t = v[2] * cos(ry) - v[0] * sin(ry); v[0] = v[2] * sin(ry) + v[0] * cos(ry); v[2] = t;
    t = v[0] * cos(rz) - v[1] * sin(rz); v[1] = v[0] * sin(rz) + v[1] * cos(rz); v[0] = t;
    NEAR("vrotate(<1, 2, 3>, <30, 45, 60>).x", v[0]);
    NEAR("vrotate(<1, 2, 3>, <30, 45, 60>).y", v[1]);
    NEAR("vrotate(<1, 2, 3>, <30, 45, 60>).z", v[2]);
    NEAR("vrotate(x, <0, 0, 90>).y", 1.0);   /* left-handed: x turns to y about z */
    NEAR("vrotate(z, <0, 90, 0>).x", 1.0);
    /* they declare and compose like any value */
    assert_int_equal(run("#declare V = vrotate(<1, 0, 0>, 90 * y); #declare L = vlength(V);\n"
                         "#declare M = mod(10, 4); sphere { V * M, L }"), SR_OK);
    assert_int_equal(ctx->nobjects, 1);
}

static void test_refusals(void **state)
{
    (void)state;
    expect_err("#declare A = mod(1, 0);", SR_ERR_RANGE, 1, 14, "division by zero");
    expect_err("#declare A = 1 + div(1, 0);", SR_ERR_RANGE, 1, 18, "division by zero");
    expect_err("#declare A = asin(1.5);", SR_ERR_RANGE, 1, 14, "asin of a number beyond -1..1");
    expect_err("#declare A = acos(-2);", SR_ERR_RANGE, 1, 14, "acos of a number beyond -1..1");
    expect_err("#declare A = ln(0);", SR_ERR_RANGE, 1, 14, "ln of a number <= 0");
    expect_err("#declare A = log(-1);", SR_ERR_RANGE, 1, 14, "log of a number <= 0");
    expect_err("#declare A = vnormalize(<0, 0, 0>);", SR_ERR_RANGE, 1, 14, "zero-length");
    expect_err("#declare A = exp(40);", SR_ERR_RANGE, 1, 14, "value out of range");
    expect_err("#declare A = vlength(rgb 1);", SR_ERR_SYNTAX, 1, 22, "expected a vector");
    expect_err("#declare A = mod(1);", SR_ERR_SYNTAX, 1, 19, "expected ','");
#if SR_FIXED
    /* results beyond what Q16.16 scenes hold are refused, not wrapped */
    expect_err("#declare A = exp(10);", SR_ERR_RANGE, 1, 14, "value out of range");
    expect_err("#declare A = vlength(<16000, 16000, 16000>);", SR_ERR_RANGE, 1, 14, "value out of range");
    expect_err("#declare A = vdot(<16000, 0, 0>, <2, 0, 0>);", SR_ERR_RANGE, 1, 14, "value out of range");
    expect_err("#declare A = div(16000, 0.5);", SR_ERR_RANGE, 1, 14, "value out of range");
    expect_err("#declare A = degrees(1000);", SR_ERR_RANGE, 1, 14, "value out of range");
#else
    expect_err("#declare A = tan(1e7);", SR_ERR_RANGE, 1, 14, "angle out of range");
    NEAR("exp(10)", exp(10.0));
    NEAR("vlength(<16000, 16000, 16000>)", sqrt(3.0) * 16000);
    EXACT("div(16000, 0.5)", 32000);
#endif
    /* a function name cannot be declared over */
    expect_err("#declare mod = 1;", SR_ERR_SYNTAX, 1, 10, "cannot #declare the keyword 'mod'");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_integer_functions),
        cmocka_unit_test(test_trig_and_exp),
        cmocka_unit_test(test_vector_functions),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
