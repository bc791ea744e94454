/* test_pattern.c - the pattern functions of src/pattern.c against values
 * worked out by hand from POV-Ray's definitions (pattern.c's comment):
 * checker's parity and its face tolerance, gradient's wrap (0 maps to 1)
 * and color_map blend, frequency/phase, hexagon's three cells, brick's
 * mortar layers and offset joints, the transforms' order (rotate x, then y,
 * then z) and what fixed point refuses. Built twice: against the float core
 * and, as test_pattern_fx, the fixed-point core (a point p is passed as
 * p * 2^k with scale_log2 k, as normalize.c scales a scene).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "pattern.h"

static sr_vec3 pt3(double x, double y, double z) { return sr_v3(SR_R(x), SR_R(y), SR_R(z)); }

/* the colour index a discrete pattern gives at p (its colours are set to 0, 1, 2) */
static int idx(sr_pattern *pt, sr_vec3 p, int k)
{
    sr_rgb c;
#if SR_FIXED
    p = sr_v3(k >= 0 ? p.x * (1 << k) : p.x >> -k, k >= 0 ? p.y * (1 << k) : p.y >> -k,
              k >= 0 ? p.z * (1 << k) : p.z >> -k);
#else
    k = 0;
#endif
    c = sr_pattern_colour(pt, p, k);
    return (int)(c.r / SR_R(1));
}

static void discrete(sr_pattern *pt, sr_pattern_kind kind)
{
    int i;
    sr_pattern_init(pt, kind);
    for (i = 0; i < 3; i++)
        pt->colour[i] = sr_rgb3(sr_from_int(i), 0, 0);
}

static void test_checker(void **state)
{
    sr_pattern pt;
    int k;
    (void)state;
    discrete(&pt, SR_PAT_CHECKER);
    assert_int_equal(sr_pattern_finish(&pt), 0);
    for (k = -2; k <= 2; k++) {
        assert_int_equal(idx(&pt, pt3(0.5, 0.5, 0.5), k), 0);
        assert_int_equal(idx(&pt, pt3(1.5, 0.5, 0.5), k), 1);
        assert_int_equal(idx(&pt, pt3(-0.5, 0.5, 0.5), k), 1);
        assert_int_equal(idx(&pt, pt3(-0.5, -0.5, 0.5), k), 0);
        assert_int_equal(idx(&pt, pt3(2.25, 3.75, -1.25), k), 1);   /* 2 + 3 - 2 = 3: odd */
    }
    /* a point a hair below a boundary counts as on it (the face tolerance) */
    assert_int_equal(idx(&pt, pt3(0.5, -0.0000001, 0.5), 0), 0);
    assert_int_equal(idx(&pt, pt3(0.5, -0.01, 0.5), 0), 1);
}

static void test_gradient_map(void **state)
{
    static const sr_map_entry map[3] = {
        { SR_R(0.25), { SR_R(1), 0, 0 } }, { SR_R(0.75), { 0, SR_R(1), 0 } }, { SR_R(0.75), { 0, 0, SR_R(1) } } };
    sr_pattern pt;
    sr_rgb c;
    (void)state;
    sr_pattern_init(&pt, SR_PAT_GRADIENT);
    pt.gradient = pt3(1, 0, 0);
    assert_int_equal(sr_pattern_finish(&pt), 0);
    /* no map: black to white; 0 maps to 1 (POV-Ray's 1 + fmod for v <= 0) */
    c = sr_pattern_colour(&pt, pt3(0.25, 0, 0), 0);
    assert_true(c.r == SR_R(0.25));
    c = sr_pattern_colour(&pt, pt3(0, 0, 0), 0);
    assert_true(c.r == SR_R(1));
    c = sr_pattern_colour(&pt, pt3(-0.25, 0, 0), 0);
    assert_true(c.r == SR_R(0.75));
    c = sr_pattern_colour(&pt, pt3(3, 0, 0), 0);
    assert_true(c.r == 0);
    pt.map = map;
    pt.nmap = 3;
    c = sr_pattern_colour(&pt, pt3(0.1, 0, 0), 0);          /* below the first: the first */
    assert_true(c.r == SR_R(1) && c.g == 0);
    c = sr_pattern_colour(&pt, pt3(0.5, 0, 0), 0);          /* half way */
    assert_true(c.r == SR_R(0.5) && c.g == SR_R(0.5));
    c = sr_pattern_colour(&pt, pt3(0.75, 0, 0), 0);         /* at a repeated value: the last */
    assert_true(c.b == SR_R(1) && c.g == 0);
    /* frequency 2, phase 0.25: v = 0.3 -> 0.85 */
    pt.map = 0;
    pt.nmap = 0;
    pt.wave = 1;
    pt.frequency = SR_R(2);
    pt.phase = SR_R(0.25);
    c = sr_pattern_colour(&pt, pt3(0.3, 0, 0), 0);
    assert_true(sr_abs(c.r - SR_R(0.85)) <= SR_R(0.0001));
}

static void test_hexagon(void **state)
{
    sr_pattern pt;
    (void)state;
    discrete(&pt, SR_PAT_HEXAGON);
    assert_int_equal(sr_pattern_finish(&pt), 0);
    assert_int_equal(idx(&pt, pt3(0, 0, 0.1), 0), 0);       /* the hexagon at the origin */
    assert_int_equal(idx(&pt, pt3(0, 0, 1.3), 0), 1);       /* the one above it */
    assert_int_equal(idx(&pt, pt3(0, 0, 3.0), 0), 2);
    assert_int_equal(idx(&pt, pt3(1.5, 0, 0.1), 0), 2);     /* its neighbours in x */
    assert_int_equal(idx(&pt, pt3(-1.5, 0, 0.1), 0), 2);    /* mirrored in x */
    assert_int_equal(idx(&pt, pt3(3.0, 0, 0.1), 0), 0);     /* period 3 in x */
}

static void test_brick(void **state)
{
    sr_pattern pt;
    int k;
    (void)state;
    discrete(&pt, SR_PAT_BRICK);
    pt.u.brick.size = pt3(2, 1, 1);
    pt.u.brick.mortar = SR_R(0.1);
    assert_int_equal(sr_pattern_finish(&pt), 0);
    for (k = -1; k <= 1; k++) {
        assert_int_equal(idx(&pt, pt3(1.0, 0.5, 0.5), k), 1);     /* inside a brick */
        assert_int_equal(idx(&pt, pt3(1.0, 0.95, 0.5), k), 0);    /* the mortar layer under the next course */
        assert_int_equal(idx(&pt, pt3(1.95, 0.5, 0.5), k), 0);    /* an end joint of course 0 */
        assert_int_equal(idx(&pt, pt3(1.95, 1.5, 0.5), k), 1);    /* course 1: joints offset by half */
        assert_int_equal(idx(&pt, pt3(0.95, 1.5, 0.5), k), 0);
    }
}

static void test_transforms(void **state)
{
    sr_pattern pt;
    (void)state;
    discrete(&pt, SR_PAT_CHECKER);
    /* scale 2, then translate by 1 in x: the square [1, 3) is square 0 */
    assert_int_equal(sr_pattern_scale(&pt, pt3(2, 2, 2)), 0);
    assert_int_equal(sr_pattern_translate(&pt, pt3(1, 0, 0)), 0);
    assert_int_equal(sr_pattern_finish(&pt), 0);
    assert_int_equal(idx(&pt, pt3(1.5, 0.5, 0.5), 0), 0);
    assert_int_equal(idx(&pt, pt3(2.9, 0.5, 0.5), 0), 0);
    assert_int_equal(idx(&pt, pt3(3.1, 0.5, 0.5), 0), 1);
    assert_int_equal(idx(&pt, pt3(0.9, 0.5, 0.5), 0), 1);
    /* rotate <90, 0, 0> then <0, 0, 90> is x first: a pattern stretched
     * along x (scale <4, 1, 1>) then turned lies along y */
    discrete(&pt, SR_PAT_CHECKER);
    assert_int_equal(sr_pattern_scale(&pt, pt3(4, 1, 1)), 0);
    assert_int_equal(sr_pattern_rotate(&pt, pt3(90, 0, 90)), 0);
    assert_int_equal(sr_pattern_finish(&pt), 0);
    /* along x the squares are now 1 wide, along y 4 */
    assert_int_equal(idx(&pt, pt3(0.5, 0.5, 0.5), 0), idx(&pt, pt3(0.5, 3.5, 0.5), 0));
    assert_int_not_equal(idx(&pt, pt3(0.5, 0.5, 0.5), 0), idx(&pt, pt3(1.5, 0.5, 0.5), 0));
}

static void test_range(void **state)
{
    sr_pattern pt;
    (void)state;
    sr_pattern_init(&pt, SR_PAT_CHECKER);
    assert_int_equal(sr_pattern_scale(&pt, pt3(0, 1, 1)), -1);      /* never a zero scale */
#if SR_FIXED
    /* fixed point holds |M| <= 256: a scale of 1/512 is refused */
    assert_int_equal(sr_pattern_scale(&pt, pt3(1.0 / 512, 1, 1)), -1);
    sr_pattern_init(&pt, SR_PAT_CHECKER);
    assert_int_equal(sr_pattern_scale(&pt, pt3(1.0 / 256, 1, 1)), 0);
#else
    assert_int_equal(sr_pattern_scale(&pt, pt3(1.0 / 512, 1, 1)), 0);
#endif
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_checker),
        cmocka_unit_test(test_gradient_map),
        cmocka_unit_test(test_hexagon),
        cmocka_unit_test(test_brick),
        cmocka_unit_test(test_transforms),
        cmocka_unit_test(test_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
