/* test_vec.c - src/vec.h (3-vectors, colours) and the float build's scalar
 * functions in src/real_float.c: sr_sqrt, sr_pow, sr_sin, sr_cos checked
 * against libm in double, and sr_real_from_decimal against strtod/strtof.
 *
 * Tolerances (float core, 24-bit mantissa, u = 2^-24):
 *   sr_sqrt      relative 2u: a square root of a float is correctly rounded
 *                with a hardware sqrt and within one Heron step otherwise.
 *   sr_sin/cos   absolute 2.5e-7 + 2.4e-7 |a|: the kernels are good to 1e-7
 *                on [-pi/4, pi/4] (real_float.c); reducing a by k (pi/2)
 *                in float rounds the product k (pi/2) and, for cos, a + pi/2:
 *                about two ulps of a (4u|a|).
 *   sr_pow       relative 3e-7 + 2.5e-7 |e log2 b|: pow = 2^y, y = e log2 b
 *                computed in float from a series (a few roundings: allow an
 *                absolute error of 6u|y| in y), and an error dy in y is a
 *                relative error of ln2 dy in 2^y.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "sr_test.h"
#include "vec.h"
#include "real.h"    /* sr_real_from_decimal */

/* ---- vectors ----------------------------------------------------------- */

static void test_dot_products(void **state)
{
    (void)state;
    /* small integers: every product and sum is exact in float */
    assert_true(sr_v3_dot(sr_v3(1, 2, 3), sr_v3(4, 5, 6)) == SR_R(32));
    assert_true(sr_v3_dot(sr_v3(1, 0, 0), sr_v3(0, 1, 0)) == SR_R(0));
    assert_true(sr_v3_dot(sr_v3(-2, 3, -4), sr_v3(-2, 3, -4)) == SR_R(29));
    assert_true(sr_v3_dot(sr_v3(1, -1, 2), sr_v3(-3, 5, 0.5f)) == SR_R(-7));
}

static void test_cross_products(void **state)
{
    sr_vec3 a = sr_v3(1, 2, 3), b = sr_v3(-4, 0.5f, 2), c, d;
    (void)state;
    /* the unit axes: x cross y = z, y cross z = x, z cross x = y */
    c = sr_v3_cross(sr_v3(1, 0, 0), sr_v3(0, 1, 0));
    assert_true(c.x == 0 && c.y == 0 && c.z == 1);
    c = sr_v3_cross(sr_v3(0, 1, 0), sr_v3(0, 0, 1));
    assert_true(c.x == 1 && c.y == 0 && c.z == 0);
    c = sr_v3_cross(sr_v3(0, 0, 1), sr_v3(1, 0, 0));
    assert_true(c.x == 0 && c.y == 1 && c.z == 0);
    /* by hand: (2*2 - 3*0.5, 3*-4 - 1*2, 1*0.5 - 2*-4) = (2.5, -14, 8.5) */
    c = sr_v3_cross(a, b);
    assert_true(c.x == SR_R(2.5) && c.y == SR_R(-14) && c.z == SR_R(8.5));
    /* perpendicular to both factors, anticommutative, a x a = 0 */
    assert_true(sr_v3_dot(c, a) == 0);
    assert_true(sr_v3_dot(c, b) == 0);
    d = sr_v3_cross(b, a);
    assert_true(d.x == -c.x && d.y == -c.y && d.z == -c.z);
    d = sr_v3_cross(a, a);
    assert_true(d.x == 0 && d.y == 0 && d.z == 0);
}

static void test_length(void **state)
{
    (void)state;
    assert_true(sr_v3_len(sr_v3(3, 4, 0)) == SR_R(5));
    assert_true(sr_v3_len(sr_v3(2, -3, 6)) == SR_R(7));   /* 4 + 9 + 36 = 49 */
    assert_true(sr_v3_len(sr_v3(0, 0, 0)) == SR_R(0));
    assert_true(sr_v3_len(sr_v3(0, 0, -2)) == SR_R(2));
    SR_ASSERT_NEAR(sr_v3_len(sr_v3(1, 1, 1)), sqrt(3.0), 2e-7);
}

static void test_norm(void **state)
{
    sr_test_rng rng = { 12345u };
    sr_vec3 n;
    int i;
    (void)state;
    /* the zero vector stays zero (no NaN from 0/0) */
    n = sr_v3_norm(sr_v3(0, 0, 0));
    assert_true(n.x == 0 && n.y == 0 && n.z == 0);
    /* axis vectors stay exact */
    n = sr_v3_norm(sr_v3(0, -7, 0));
    assert_true(n.x == 0 && n.y == -1 && n.z == 0);
    n = sr_v3_norm(sr_v3(3, 0, 4));
    SR_ASSERT_NEAR(n.x, 0.6, 1e-7);
    SR_ASSERT_NEAR(n.z, 0.8, 1e-7);
    /* random vectors over 12 decades: unit length, same direction */
    for (i = 0; i < 2000; i++) {
        double s = pow(10.0, sr_test_uniform(&rng, -6, 6));
        sr_vec3 v = sr_v3((float)(s * sr_test_uniform(&rng, -1, 1)), (float)(s * sr_test_uniform(&rng, -1, 1)),
                          (float)(s * sr_test_uniform(&rng, -1, 1)));
        double l = sqrt((double)v.x * v.x + (double)v.y * v.y + (double)v.z * v.z);
        if (l == 0)
            continue;
        n = sr_v3_norm(v);
        SR_ASSERT_NEAR(sqrt((double)n.x * n.x + (double)n.y * n.y + (double)n.z * n.z), 1.0, 4e-7);
        SR_ASSERT_NEAR(n.x, v.x / l, 4e-7);
        SR_ASSERT_NEAR(n.y, v.y / l, 4e-7);
        SR_ASSERT_NEAR(n.z, v.z / l, 4e-7);
    }
}

static void test_madd_and_colours(void **state)
{
    sr_vec3 p = sr_v3_madd(sr_v3(1, 2, 3), sr_v3(0, 0, 1), SR_R(2.5));
    sr_rgb c;
    (void)state;
    assert_true(p.x == 1 && p.y == 2 && p.z == SR_R(5.5));
    c = sr_rgb_madd(sr_rgb3(0.5f, 0, 0), sr_rgb3(1, 0.5f, 0.25f), sr_rgb3(0.5f, 1, 2), 2);
    /* 0.5 + 1*0.5*2, 0 + 0.5*1*2, 0 + 0.25*2*2 */
    assert_true(c.r == SR_R(1.5) && c.g == SR_R(1) && c.b == SR_R(1));
    assert_true(sr_rgb_maxc(sr_rgb3(0.2f, 0.9f, -3)) == SR_R(0.9f));
    assert_true(sr_clamp01(SR_R(-0.5)) == 0 && sr_clamp01(SR_R(1.5)) == 1 && sr_clamp01(SR_R(0.25)) == SR_R(0.25));
}

/* ---- sr_sqrt ----------------------------------------------------------- */

static void test_sqrt_accuracy(void **state)
{
    sr_test_rng rng = { 777u };
    int i;
    (void)state;
    assert_true(sr_sqrt(0) == 0);
    assert_true(sr_sqrt(SR_R(-4)) == 0);       /* documented: sqrt of a negative is 0 */
    assert_true(sr_sqrt(SR_R(1)) == 1);
    assert_true(sr_sqrt(SR_R(16)) == 4);
    assert_true(sr_sqrt(SR_R(0.25)) == SR_R(0.5));
    for (i = 0; i < 100000; i++) {
        float a = (float)pow(10.0, sr_test_uniform(&rng, -30, 30));
        double ref = sqrt((double)a);
        SR_ASSERT_NEAR(sr_sqrt(a), ref, ref * 2 * 5.9604645e-8);
    }
}

/* ---- sr_sin, sr_cos ---------------------------------------------------- */

static double trig_tol(double a)
{
    return 2.5e-7 + 2.4e-7 * fabs(a);
}

static void test_sin_cos_accuracy(void **state)
{
    sr_test_rng rng = { 4242u };
    int i;
    (void)state;
    assert_true(sr_sin(0) == 0);
    SR_ASSERT_NEAR(sr_cos(0), 1.0, 1e-7);
    SR_ASSERT_NEAR(sr_sin(SR_PI / 2), 1.0, 2e-7);
    SR_ASSERT_NEAR(sr_sin(SR_PI / 6), 0.5, 2e-7);
    SR_ASSERT_NEAR(sr_cos(SR_PI / 3), 0.5, 3e-7);
    SR_ASSERT_NEAR(sr_cos(SR_PI), -1.0, 3e-7);
    /* a dense sweep over two turns each way, then random arguments up to
     * the parser's 1e6 limit on sin/cos arguments */
    for (i = -200000; i <= 200000; i++) {
        float a = (float)(i * 6.2831853e-5);
        SR_ASSERT_NEAR(sr_sin(a), sin((double)a), trig_tol(a));
        SR_ASSERT_NEAR(sr_cos(a), cos((double)a), trig_tol(a));
    }
    for (i = 0; i < 100000; i++) {
        float a = (float)(pow(10.0, sr_test_uniform(&rng, -8, 6)) * (i & 1 ? -1 : 1));
        SR_ASSERT_NEAR(sr_sin(a), sin((double)a), trig_tol(a));
        SR_ASSERT_NEAR(sr_cos(a), cos((double)a), trig_tol(a));
    }
}

static void test_sin_cos_identities(void **state)
{
    int i;
    (void)state;
    for (i = -1000; i <= 1000; i++) {
        float a = (float)i * 0.0123f;
        double s = sr_sin(a), c = sr_cos(a);
        SR_ASSERT_NEAR(s * s + c * c, 1.0, 4 * trig_tol(a));
        SR_ASSERT_NEAR(sr_sin(-a), -s, 1e-7);     /* odd */
        SR_ASSERT_NEAR(sr_cos(-a), c, trig_tol(a) * 2);
    }
}

/* ---- sr_pow ------------------------------------------------------------ */

static double pow_tol(double b, double e, double ref)
{
    return ref * (3e-7 + 2.5e-7 * fabs(e * log2(b)));
}

static void test_pow_special_values(void **state)
{
    (void)state;
    assert_true(sr_pow(SR_R(3.7), 0) == 1);        /* x^0 = 1 */
    assert_true(sr_pow(0, 0) == 1);
    assert_true(sr_pow(0, SR_R(2.5)) == 0);        /* documented: pow(0, e > 0) = 0 */
    assert_true(sr_pow(SR_R(1), SR_R(1e30)) == 1);
    assert_true(sr_pow(SR_R(2), SR_R(10)) == 1024);  /* exact: powers of two */
    assert_true(sr_pow(SR_R(0.5), SR_R(3)) == SR_R(0.125));
    assert_true(sr_pow(SR_R(3), SR_R(4)) == 81);
    assert_true(sr_pow(SR_R(1.5), SR_R(1)) == SR_R(1.5));
    SR_ASSERT_NEAR(sr_pow(SR_R(4), SR_R(0.5)), 2.0, 2 * 3e-7);
    SR_ASSERT_NEAR(sr_pow(SR_R(8), SR_R(-1.0 / 3)), 0.5, 0.5 * 4e-7);
    /* no overflow to inf or NaN at the ends of the range */
    assert_true(sr_pow(SR_R(2), SR_R(200.5)) >= SR_R(1e38));
    assert_true(sr_pow(SR_R(2), SR_R(-200.5)) >= 0 && sr_pow(SR_R(2), SR_R(-200.5)) < SR_R(1e-37));
    /* a phong_size far beyond int range: the result, not the path, matters */
    assert_true(sr_pow(SR_R(0.5), SR_R(1e10)) == 0);
}

/* Non-integer exponents: the exp2/log2 path. */
static void test_pow_accuracy_general(void **state)
{
    sr_test_rng rng = { 99u };
    int i;
    (void)state;
    for (i = 0; i < 200000; i++) {
        float b = (float)pow(10.0, sr_test_uniform(&rng, -4, 4));
        float e = (float)sr_test_uniform(&rng, -40, 40);
        double ref = pow((double)b, (double)e);
        if (e == (float)(int)e || ref > 1e37 || ref < 1e-37)
            continue;
        SR_ASSERT_NEAR(sr_pow(b, e), ref, pow_tol(b, e, ref));
    }
    /* the exponents the renderer uses: sRGB 2.4 and 1/2.4, gamma 2.2 */
    for (i = 1; i <= 1000; i++) {
        float b = (float)i / 1000.0f;
        SR_ASSERT_NEAR(sr_pow(b, SR_R(2.4)), pow(b, (double)SR_R(2.4)), pow_tol(b, 2.4, pow(b, (double)SR_R(2.4))));
        SR_ASSERT_NEAR(sr_pow(b, SR_R(1 / 2.4)), pow(b, (double)SR_R(1 / 2.4)),
                       pow_tol(b, 1 / 2.4, pow(b, (double)SR_R(1 / 2.4))));
    }
}

/* Small integer exponents (phong_size 40, brilliance 2): real_float.c
 * takes them by repeated squaring, which it says is "exact to the last
 * bit". Here, low exponents only: each multiply rounds once. */
static void test_pow_accuracy_small_integers(void **state)
{
    int i, n;
    (void)state;
    for (n = 1; n <= 8; n++)
        for (i = 1; i <= 4000; i++) {
            float b = (float)i * 0.001f;
            double ref = pow((double)b, n);
            if (ref < 1e-37)
                continue;
            /* at most n-1 roundings in the chain, each u relative */
            SR_ASSERT_NEAR(sr_pow(b, (float)n), ref, ref * (n + 1) * 5.9604645e-8);
        }
}

/* Integer exponents up to 1023 (20 is the default Blinn exponent
 * 1/0.05) are as accurate as the general exp2/log2 path (pow_tol): a plain
 * repeated-squaring fast path is not, each squaring doubles the relative
 * error (sr_pow(1.0002f, 1023) would be ~275 ulp off). */
static void test_pow_accuracy_large_integers(void **state)
{
    static const int ns[] = { 20, 40, 60, 61, 100, 255, 500, 1023 };
    size_t k;
    int i;
    (void)state;
    for (k = 0; k < sizeof ns / sizeof ns[0]; k++)
        for (i = 0; i <= 2000; i++) {
            float b = 0.5f + (float)i * 0.001f;
            double ref = pow((double)b, ns[k]);
            if (ref > 1e37 || ref < 1e-37)
                continue;
            SR_ASSERT_NEAR(sr_pow(b, (float)ns[k]), ref, pow_tol(b, ns[k], ref));
        }
}

/* ---- sr_real_from_decimal ---------------------------------------------- */

static float from_decimal(uint64_t mant, int32_t exp10, int *rc)
{
    sr_real out = SR_R(-12345);
    *rc = sr_real_from_decimal(mant, exp10, &out);
    return out;
}

static void test_decimal_exact_values(void **state)
{
    int rc;
    (void)state;
    /* values that are exact floats come out exact */
    assert_true(from_decimal(15, -1, &rc) == SR_R(1.5) && rc == 0);
    assert_true(from_decimal(125, -3, &rc) == SR_R(0.125) && rc == 0);
    assert_true(from_decimal(1024, 0, &rc) == SR_R(1024) && rc == 0);
    assert_true(from_decimal(1, 6, &rc) == SR_R(1e6) && rc == 0);
    assert_true(from_decimal(5, -1, &rc) == SR_R(0.5) && rc == 0);
    assert_true(from_decimal(0, 0, &rc) == 0 && rc == 0);
    assert_true(from_decimal(0, 1000, &rc) == 0 && rc == 0);   /* 0e1000 is zero */
    /* 0.1 is the float nearest 1/10 */
    assert_true(from_decimal(1, -1, &rc) == strtof("0.1", NULL) && rc == 0);
    assert_true(from_decimal(133, -2, &rc) == SR_R(1.33) && rc == 0);   /* the default right */
}

static void test_decimal_range(void **state)
{
    int rc;
    float v;
    (void)state;
    /* far too large: an error, never inf */
    (void)from_decimal(1, 999, &rc);
    assert_int_equal(rc, -1);
    (void)from_decimal(1, 61, &rc);
    assert_int_equal(rc, -1);
    (void)from_decimal(UINT64_C(18446744073709551615), 40, &rc);
    assert_int_equal(rc, -1);
    /* 1e30 is documented to be accepted, and is finite */
    v = from_decimal(1, 30, &rc);
    assert_int_equal(rc, 0);
    SR_ASSERT_NEAR(v, 1e30, 1e30 * 1.2e-7);
    /* far too small: zero (no error) */
    v = from_decimal(1, -999, &rc);
    assert_true(rc == 0 && v == 0);
    v = from_decimal(7, -90, &rc);
    assert_true(rc == 0 && v == 0);
}

/* Random decimals against the C library's correctly rounded strtof: the
 * double intermediate may double-round, so 1 ulp is allowed. */
static void test_decimal_random_vs_strtof(void **state)
{
    sr_test_rng rng = { 2024u };
    int i, exact = 0, total = 0;
    (void)state;
    for (i = 0; i < 100000; i++) {
        uint64_t mant = sr_test_next(&rng) >> (sr_test_next(&rng) % 64);
        int32_t e = (int32_t)(sr_test_next(&rng) % 61) - 35;   /* -35 .. 25 */
        char buf[64];
        float ref, got;
        int rc;
        snprintf(buf, sizeof buf, "%llue%d", (unsigned long long)mant, (int)e);
        ref = strtof(buf, NULL);
        if (!(strtod(buf, NULL) <= 1e30) || ref < 1.2e-38f)
            continue;          /* out of the accepted range, or subnormal */
        got = from_decimal(mant, e, &rc);
        assert_int_equal(rc, 0);
        total++;
        if (got == ref)
            exact++;
        else
            SR_ASSERT_NEAR(got, ref, fabs(ref) * 1.2e-7);
    }
    /* correctly rounded in all but rare ties */
    assert_true(total > 50000);
    assert_true(exact >= total - total / 1000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dot_products),
        cmocka_unit_test(test_cross_products),
        cmocka_unit_test(test_length),
        cmocka_unit_test(test_norm),
        cmocka_unit_test(test_madd_and_colours),
        cmocka_unit_test(test_sqrt_accuracy),
        cmocka_unit_test(test_sin_cos_accuracy),
        cmocka_unit_test(test_sin_cos_identities),
        cmocka_unit_test(test_pow_special_values),
        cmocka_unit_test(test_pow_accuracy_general),
        cmocka_unit_test(test_pow_accuracy_small_integers),
        cmocka_unit_test(test_pow_accuracy_large_integers),
        cmocka_unit_test(test_decimal_exact_values),
        cmocka_unit_test(test_decimal_range),
        cmocka_unit_test(test_decimal_random_vs_strtof),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
