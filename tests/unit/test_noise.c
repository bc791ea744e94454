/* test_noise.c - POV-Ray's noise (src/noise.c): the hash is a permutation
 * of 0..4095 built the same every time; noise stays in [0, 1] with a mean
 * near 1/2, is continuous, repeats every 4096 units, and agrees with a
 * double-precision evaluation of the same rule written here (float within
 * 1e-4, fixed point within 2e-3: the bound between the two maths);
 * turbulence of one octave is the noise itself. Built twice: against the
 * float core and, as test_noise_fx, the fixed-point core. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <math.h>

#include <cmocka.h>

#include "noise.h"
#include "noise_table.h"

static uint16_t hash[SR_NOISE_HASH_SIZE];

static sr_pq pq(double v)
{
#if SR_FIXED
    return (sr_pq)llround(v * 65536.0);
#else
    return (sr_pq)v;
#endif
}
static double val(sr_real r)
{
#if SR_FIXED
    return (double)r / 65536.0;
#else
    return (double)r;
#endif
}
static sr_pq3 pt(double x, double y, double z)
{
    sr_pq3 p;
    p.x = pq(x);
    p.y = pq(y);
    p.z = pq(z);
    return p;
}

/* the rule in double, from noise.c's comment */
static double ref_noise(double x, double y, double z, int gen)
{
    double c[3] = { x, y, z }, f[3], s[3], sum = 0;
    int i[3], k, a;
    for (a = 0; a < 3; a++) {
        double fl = floor(c[a]);
        i[a] = (int)(((long long)fl + 10000) & 4095);
        f[a] = c[a] - fl;
        s[a] = f[a] * f[a] * (3 - 2 * f[a]);
    }
    for (k = 0; k < 8; k++) {
        int ax = k & 1, ay = (k >> 1) & 1, az = k >> 2;
        int h2 = hash[(hash[(i[0] + ax) & 4095] ^ (i[1] + ay)) & 4095];
        int h = hash[(h2 ^ (i[2] + az)) & 4095] & 0xFF;
        double w = (ax ? s[0] : 1 - s[0]) * (ay ? s[1] : 1 - s[1]) * (az ? s[2] : 1 - s[2]);
        double v0 = val(sr_noise_values[h]), v1 = val(sr_noise_values[h + 1]);
        double v2 = val(sr_noise_values[h + 2]), v3 = val(sr_noise_values[h + 3]);
        sum += w * (v0 / 2 + v1 * (f[0] - ax) + v2 * (f[1] - ay) + v3 * (f[2] - az));
    }
    sum = gen == 1 ? sum + 0.5 : (sum + 1.05242) * 0.48985582;
    return sum < 0 ? 0 : sum > 1 ? 1 : sum;
}

static double rnd(unsigned *st)
{
    *st = *st * 1664525u + 1013904223u;
    return (double)(*st >> 8) / 16777216.0;
}

static void test_hash_permutation(void **state)
{
    static uint16_t again[SR_NOISE_HASH_SIZE];
    static unsigned char seen[SR_NOISE_HASH_SIZE];
    int i, moved = 0;
    (void)state;
    sr_noise_hash_build(again);
    for (i = 0; i < SR_NOISE_HASH_SIZE; i++) {
        assert_true(hash[i] < SR_NOISE_HASH_SIZE);
        assert_int_equal(seen[hash[i]], 0);
        seen[hash[i]] = 1;
        assert_int_equal(hash[i], again[i]);
        moved += hash[i] != i;
    }
    assert_true(moved > SR_NOISE_HASH_SIZE / 2);   /* shuffled, not the identity */
}

static void test_range_mean_reference(void **state)
{
    unsigned st = 12345;
    double sum = 0, worst = 0;
    int n, gen;
    (void)state;
    for (gen = 1; gen <= 2; gen++)
        for (n = 0; n < 20000; n++) {
            double x = rnd(&st) * 200 - 100, y = rnd(&st) * 200 - 100, z = rnd(&st) * 200 - 100;
            sr_pq3 p = pt(x, y, z);
            double v = val(sr_noise(hash, &p, gen)), r;
            assert_true(v >= 0 && v <= 1);
            /* the reference at the point as the core holds it */
            r = ref_noise(SR_FIXED ? (double)p.x / 65536.0 : (double)p.x,
                          SR_FIXED ? (double)p.y / 65536.0 : (double)p.y,
                          SR_FIXED ? (double)p.z / 65536.0 : (double)p.z, gen);
            if (fabs(v - r) > worst)
                worst = fabs(v - r);
            if (gen == 2)
                sum += v;
        }
    assert_true(worst < (SR_FIXED ? 2e-3 : 1e-4));
    assert_true(sum / 20000 > 0.4 && sum / 20000 < 0.6);
}

static void test_continuity_period(void **state)
{
    unsigned st = 99;
    int n;
    (void)state;
    for (n = 0; n < 2000; n++) {
        double x = rnd(&st) * 50, y = rnd(&st) * 50, z = rnd(&st) * 50;
        sr_pq3 a = pt(x, y, z), b = pt(x + 0.002, y - 0.001, z + 0.001), c = a;
        double va = val(sr_noise(hash, &a, 2)), vb = val(sr_noise(hash, &b, 2));
        assert_true(fabs(va - vb) < 0.02);
        c.x += pq(4096);
        c.z -= pq(4096);
#if SR_FIXED
        assert_true(sr_noise(hash, &a, 2) == sr_noise(hash, &c, 2));   /* the cell repeats, the fraction is exact */
#else
        assert_true(fabs(va - val(sr_noise(hash, &c, 2))) < 2e-3);     /* float: the fraction loses bits at 4096 */
#endif
    }
}

static void test_turbulence_one_octave(void **state)
{
    sr_turb t;
    sr_pq3 p = pt(1.3, -2.7, 0.45);
    sr_vec3 d1, d2;
    (void)state;
    t.amount = sr_v3(SR_R(1), SR_R(1), SR_R(1));
    t.octaves = 1;
    t.omega = SR_R(0.5);
    t.lambda = SR_R(2);
    assert_true(sr_turbulence(hash, &p, &t, 1) == sr_noise(hash, &p, 1));
    d1 = sr_dturbulence(hash, &p, &t);
    d2 = sr_dnoise(hash, &p);
    assert_true(d1.x == d2.x && d1.y == d2.y && d1.z == d2.z);
    /* more octaves add something, bounded by the sum of omega^k */
    t.octaves = 10;
    assert_true(fabs(val(sr_turbulence(hash, &p, &t, 2))) < 2.0);
    assert_true(sr_turbulence(hash, &p, &t, 2) != sr_noise(hash, &p, 2));
}

static void test_cycloidal(void **state)
{
    (void)state;
    assert_true(fabs(val(sr_cycloidal(pq(0.25))) - 1) < 1e-3);
    assert_true(fabs(val(sr_cycloidal(pq(-0.25))) + 1) < 1e-3);
    assert_true(fabs(val(sr_cycloidal(pq(1000.125))) - sin(0.785398163397448)) < 2e-3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hash_permutation),
        cmocka_unit_test(test_range_mean_reference),
        cmocka_unit_test(test_continuity_period),
        cmocka_unit_test(test_turbulence_one_octave),
        cmocka_unit_test(test_cycloidal),
    };
    sr_noise_hash_build(hash);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
