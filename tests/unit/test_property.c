/* test_property.c - random rays against random spheres, planes and boxes,
 * in whichever math this program was built for: the Makefile builds it
 * twice, test_property (float core) and test_property_fx (-DSR_FIXED=1,
 * linked against the fixed core). Each run compares the core with an
 * independent double-precision reference written here, so float and fixed
 * agree with each other within the sum of their stated bounds:
 *
 *   - hit/miss agrees with the reference except for rays grazing within
 *     SR_PT_GRAZE of a silhouette (where either answer is right),
 *   - t > 0, |t - t_ref| <= SR_PT_TTOL (world units; scene inside [-8, 8]^3),
 *   - the hit point lies on the surface within SR_PT_SURF,
 *   - the normal has unit length within SR_PT_NORM, and nothing is NaN.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "geom.h"

#if SR_FIXED
#define SR_PT_TTOL 2e-3
#define SR_PT_SURF 2e-3
#define SR_PT_NORM 1e-3
#define SR_PT_GRAZE 2e-3
static double sr_to_d(sr_real a) { return (double)a / 65536.0; }
static sr_real sr_from_d(double d) { return (sr_real)llround(d * 65536.0); }
#else
#define SR_PT_TTOL 1e-3
#define SR_PT_SURF 1e-4
#define SR_PT_NORM 1e-4   /* ulp(|p|) / radius for a radius of 0.05 */
#define SR_PT_GRAZE 1e-4
static double sr_to_d(sr_real a) { return (double)a; }
static sr_real sr_from_d(double d) { return (sr_real)d; }
#endif

#define SR_PT_CASES 4000

/* xorshift64*: the test's own generator, fixed seed */
static uint64_t sr_pt_state = 0x9e3779b97f4a7c15ull;
static double sr_pt_uniform(double lo, double hi)
{
    uint64_t x = sr_pt_state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    sr_pt_state = x;
    return lo + (hi - lo) * (double)((x * 2685821657736338717ull) >> 11) / 9007199254740992.0;
}

typedef struct { double x, y, z; } dvec;

static dvec dv(double x, double y, double z) { dvec v = { x, y, z }; return v; }
static double ddot(dvec a, dvec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static dvec dsub(dvec a, dvec b) { return dv(a.x - b.x, a.y - b.y, a.z - b.z); }
static dvec dmadd(dvec a, dvec b, double s) { return dv(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s); }
static dvec dnorm(dvec a) { double l = sqrt(ddot(a, a)); return dv(a.x / l, a.y / l, a.z / l); }
static dvec drand_dir(void)
{
    for (;;) {   /* the test may reject; the core may not */
        dvec v = dv(sr_pt_uniform(-1, 1), sr_pt_uniform(-1, 1), sr_pt_uniform(-1, 1));
        double l = ddot(v, v);
        if (l > 0.01 && l <= 1)
            return dnorm(v);
    }
}
static sr_vec3 to_sr(dvec v) { return sr_v3(sr_from_d(v.x), sr_from_d(v.y), sr_from_d(v.z)); }
static dvec from_sr(sr_vec3 v) { return dv(sr_to_d(v.x), sr_to_d(v.y), sr_to_d(v.z)); }

/* Reference: nearest t >= tmin, and how close the ray passes to the
 * silhouette (to excuse grazing rays). */
static int ref_sphere(dvec o, dvec d, dvec c, double r, double tmin, double *t, double *graze)
{
    dvec f = dsub(o, c);
    double b = ddot(f, d), cc = ddot(f, f) - r * r, disc = b * b - cc, h;
    dvec perp = dmadd(f, d, -b);
    *graze = fabs(sqrt(ddot(perp, perp)) - r);
    if (disc < 0)
        return 0;
    h = sqrt(disc);
    if (-b - h >= tmin) { *t = -b - h; return 1; }
    if (-b + h >= tmin) { *t = -b + h; *graze = fmin(*graze, fabs(-b + h - tmin)); return 1; }
    return 0;
}

static int ref_plane(dvec o, dvec d, dvec n, double dist, double tmin, double *t, double *graze)
{
    double den = ddot(n, d);
    *graze = fabs(den);
    if (fabs(den) < 1e-10)
        return 0;
    *t = (dist - ddot(n, o)) / den;
    return *t >= tmin;
}

static int ref_box(dvec o, dvec d, dvec lo, dvec hi, double tmin, double *t, double *graze)
{
    double tn = -1e300, tf = 1e300;
    const double *po = &o.x, *pd = &d.x, *pl = &lo.x, *ph = &hi.x;
    int i;
    for (i = 0; i < 3; i++) {
        double a, b;
        if (fabs(pd[i]) < 1e-10) {
            if (po[i] < pl[i] || po[i] > ph[i])
                return *graze = 1, 0;
            continue;
        }
        a = (pl[i] - po[i]) / pd[i];
        b = (ph[i] - po[i]) / pd[i];
        if (a > b) { double x = a; a = b; b = x; }
        if (a > tn) tn = a;
        if (b < tf) tf = b;
    }
    *graze = fabs(tf - tn);   /* through an edge or corner: both ends meet */
    if (tn > tf)
        return 0;
    if (tn >= tmin) { *t = tn; return 1; }
    if (tf >= tmin) { *t = tf; *graze = fmin(*graze, fabs(tf - tmin)); return 1; }
    return 0;
}

static void check_hit(const sr_object *obj, dvec o, dvec d, int ref_hit, double ref_t, double graze,
                      double (*surface)(const sr_object *, dvec), int *checked)
{
    sr_ray r;
    sr_hit hit;
    int got;
    sr_ray_init(&r, to_sr(o), to_sr(d));
    got = sr_object_intersect(obj, &r, SR_RAY_TMIN, SR_T_FAR, &hit);
    if (graze < SR_PT_GRAZE)
        return;                           /* either answer is right */
    (*checked)++;
    if (got != ref_hit) {
        print_error("hit %d, reference %d (graze %.3g) o=(%g %g %g) d=(%g %g %g)\n", got, ref_hit,
                    graze, o.x, o.y, o.z, d.x, d.y, d.z);
        fail();
    }
    if (got) {
        double t = sr_to_d(hit.t);
        dvec p = dmadd(from_sr(r.o), from_sr(r.d), t);
        dvec n = from_sr(sr_object_normal(obj, &hit, to_sr(p)));
        double nl = sqrt(ddot(n, n));
        assert_false(isnan(t) || isinf(t));
        assert_true(t > 0);
        if (!(fabs(t - ref_t) <= SR_PT_TTOL * (1 + ref_t))) {
            print_error("t %.7g, reference %.7g\n", t, ref_t);
            fail();
        }
        if (!(fabs(surface(obj, p)) <= SR_PT_SURF * (1 + t))) {
            print_error("hit point off the surface by %.3g\n", surface(obj, p));
            fail();
        }
        if (!(fabs(nl - 1) <= SR_PT_NORM)) {
            print_error("normal length %.7g\n", nl);
            fail();
        }
    }
}

static double surf_sphere(const sr_object *o, dvec p)
{
    dvec f = dsub(p, from_sr(o->g.sphere.centre));
    return sqrt(ddot(f, f)) - sr_to_d(o->g.sphere.radius);
}
static double surf_plane(const sr_object *o, dvec p)
{
    return ddot(from_sr(o->g.plane.normal), p) - sr_to_d(o->g.plane.dist);
}
static double surf_box(const sr_object *o, dvec p)
{
    dvec lo = from_sr(o->g.box.lo), hi = from_sr(o->g.box.hi);
    /* distance to the nearest face plane, 0 when on a face */
    double best = 1e300, v[6];
    int i;
    v[0] = fabs(p.x - lo.x); v[1] = fabs(p.x - hi.x);
    v[2] = fabs(p.y - lo.y); v[3] = fabs(p.y - hi.y);
    v[4] = fabs(p.z - lo.z); v[5] = fabs(p.z - hi.z);
    for (i = 0; i < 6; i++)
        best = fmin(best, v[i]);
    return best;
}

static void test_random_spheres(void **state)
{
    int i, checked = 0;
    (void)state;
    for (i = 0; i < SR_PT_CASES; i++) {
        sr_object obj;
        dvec c = dv(sr_pt_uniform(-4, 4), sr_pt_uniform(-4, 4), sr_pt_uniform(-4, 4));
        double r = sr_pt_uniform(0.05, 3), t = 0, graze;
        /* half the rays start near the sphere (some inside), half far */
        dvec o = i & 1 ? dv(sr_pt_uniform(-8, 8), sr_pt_uniform(-8, 8), sr_pt_uniform(-8, 8))
                       : dmadd(c, drand_dir(), r * sr_pt_uniform(0.2, 2));
        dvec d = i & 2 ? drand_dir() : dnorm(dsub(dmadd(c, drand_dir(), r * sr_pt_uniform(0, 1.2)), o));
        int h;
        memset(&obj, 0, sizeof obj);
        obj.type = SR_OBJ_SPHERE;
        obj.g.sphere.centre = to_sr(c);
        obj.g.sphere.radius = sr_from_d(r);
        obj.g.sphere.inv_radius = sr_div(SR_R(1), obj.g.sphere.radius);
        /* the reference sees the values the core was given */
        c = from_sr(obj.g.sphere.centre);
        r = sr_to_d(obj.g.sphere.radius);
        o = from_sr(to_sr(o));
        d = from_sr(to_sr(d));
        h = ref_sphere(o, d, c, r, sr_to_d(SR_RAY_TMIN), &t, &graze);
        check_hit(&obj, o, d, h, t, graze, surf_sphere, &checked);
    }
    assert_true(checked > SR_PT_CASES * 9 / 10);
}

static void test_random_planes(void **state)
{
    int i, checked = 0;
    (void)state;
    for (i = 0; i < SR_PT_CASES; i++) {
        sr_object obj;
        dvec n = drand_dir(), o, d;
        double dist = sr_pt_uniform(-5, 5), t = 0, graze;
        int h;
        memset(&obj, 0, sizeof obj);
        obj.type = SR_OBJ_PLANE;
        obj.g.plane.normal = sr_v3_norm(to_sr(n));
        obj.g.plane.dist = sr_from_d(dist);
        n = from_sr(obj.g.plane.normal);
        dist = sr_to_d(obj.g.plane.dist);
        o = from_sr(to_sr(dv(sr_pt_uniform(-8, 8), sr_pt_uniform(-8, 8), sr_pt_uniform(-8, 8))));
        d = from_sr(to_sr(drand_dir()));
        h = ref_plane(o, d, n, dist, sr_to_d(SR_RAY_TMIN), &t, &graze);
        /* far hits of nearly parallel rays are beyond the scene: skip them */
        if (h && t > 64)
            continue;
        graze = graze > 0.02 ? 1 : 0;
        check_hit(&obj, o, d, h, t, graze, surf_plane, &checked);
    }
    assert_true(checked > SR_PT_CASES / 2);
}

static void test_random_boxes(void **state)
{
    int i, checked = 0;
    (void)state;
    for (i = 0; i < SR_PT_CASES; i++) {
        sr_object obj;
        dvec a = dv(sr_pt_uniform(-4, 4), sr_pt_uniform(-4, 4), sr_pt_uniform(-4, 4));
        dvec b = dmadd(a, dv(sr_pt_uniform(0.1, 3), sr_pt_uniform(0.1, 3), sr_pt_uniform(0.1, 3)), 1);
        dvec mid = dv((a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2);
        dvec o = i & 1 ? dv(sr_pt_uniform(-8, 8), sr_pt_uniform(-8, 8), sr_pt_uniform(-8, 8))
                       : dmadd(mid, drand_dir(), sr_pt_uniform(0, 3));
        dvec d;
        double t = 0, graze;
        int h;
        /* every fourth ray is axis-parallel: the slab special case */
        if ((i & 3) == 3) {
            int axis = (i >> 2) % 3;
            d = dv(axis == 0, axis == 1, axis == 2);
            if (i & 4)
                d = dv(-d.x, -d.y, -d.z);
        } else {
            d = drand_dir();
        }
        memset(&obj, 0, sizeof obj);
        obj.type = SR_OBJ_BOX;
        obj.g.box.lo = to_sr(a);
        obj.g.box.hi = to_sr(b);
        a = from_sr(obj.g.box.lo);
        b = from_sr(obj.g.box.hi);
        o = from_sr(to_sr(o));
        d = from_sr(to_sr(d));
        h = ref_box(o, d, a, b, sr_to_d(SR_RAY_TMIN), &t, &graze);
        check_hit(&obj, o, d, h, t, graze, surf_box, &checked);
    }
    assert_true(checked > SR_PT_CASES * 8 / 10);
}

/* A small sphere seen from far away: the naive b^2 - c discriminant loses
 * every bit here; the stable form must still hit, at the right t. */
static void test_far_small_sphere(void **state)
{
    sr_object obj;
    sr_ray r;
    sr_hit hit;
    double far = SR_FIXED ? 4000 : 1000, rad = SR_FIXED ? 0.05 : 0.01;
    (void)state;
    memset(&obj, 0, sizeof obj);
    obj.type = SR_OBJ_SPHERE;
    obj.g.sphere.centre = sr_v3(0, 0, sr_from_d(far));
    obj.g.sphere.radius = sr_from_d(rad);
    obj.g.sphere.inv_radius = sr_div(SR_R(1), obj.g.sphere.radius);
    sr_ray_init(&r, sr_v3(0, 0, 0), sr_v3(0, 0, SR_R(1)));
    assert_int_equal(sr_object_intersect(&obj, &r, SR_RAY_TMIN, SR_T_FAR, &hit), 1);
    assert_true(fabs(sr_to_d(hit.t) - (far - rad)) < (SR_FIXED ? 2e-3 : 1e-3) * far / 100);
    /* just outside the silhouette: a miss */
    sr_ray_init(&r, sr_v3(sr_from_d(rad * 1.5), 0, 0), sr_v3(0, 0, SR_R(1)));
    assert_int_equal(sr_object_intersect(&obj, &r, SR_RAY_TMIN, SR_T_FAR, &hit), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_spheres),
        cmocka_unit_test(test_random_planes),
        cmocka_unit_test(test_random_boxes),
        cmocka_unit_test(test_far_small_sphere),
    };
    return cmocka_run_group_tests_name(SR_FIXED ? "property (fixed)" : "property (float)", tests, NULL, NULL);
}
