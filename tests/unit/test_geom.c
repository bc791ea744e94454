/* test_geom.c - src/geom.c (ray against sphere, plane, box) and the scene
 * queries of src/bvh.c (nearest hit, any-hit shadow query).
 *
 * Objects are built by the parser from scene text (so radius^2, 1/r and the
 * sorted box corners are the core's own precomputation), copied out of the
 * context and intersected directly. Expected values are worked out by hand
 * or by an independent double-precision reference written here.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "geom.h"
#include "scene_query.h"

static sr_test_block blk;

/* The first object of a scene written with printf-style arguments. */
static sr_object obj_of(const char *fmt, ...)
{
    char text[512];
    va_list ap;
    sr_context *ctx;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    ctx = sr_test_ctx(&blk, text, 4, 4);
    assert_true(ctx->nobjects >= 1);
    return ctx->objects[0];
}

static sr_ray ray_of(double ox, double oy, double oz, double dx, double dy, double dz)
{
    sr_ray r;
    sr_ray_init(&r, sr_v3((float)ox, (float)oy, (float)oz), sr_v3_norm(sr_v3((float)dx, (float)dy, (float)dz)));
    return r;
}

static int hit_of(const sr_object *o, const sr_ray *r, sr_hit *h)
{
    h->t = SR_R(-1);
    h->obj = -1;
    h->face = -1;
    return sr_object_intersect(o, r, SR_RAY_TMIN, SR_REAL_MAX, h);
}

static sr_vec3 point_of(const sr_ray *r, const sr_hit *h)
{
    return sr_v3_madd(r->o, r->d, h->t);
}

static double len3(sr_vec3 v)
{
    return sqrt((double)v.x * v.x + (double)v.y * v.y + (double)v.z * v.z);
}

static void assert_normal(const sr_object *o, const sr_ray *r, const sr_hit *h,
                          double nx, double ny, double nz, double tol)
{
    sr_vec3 n = sr_object_normal(o, h, point_of(r, h));
    SR_ASSERT_NEAR(n.x, nx, tol);
    SR_ASSERT_NEAR(n.y, ny, tol);
    SR_ASSERT_NEAR(n.z, nz, tol);
}

/* ---- sphere ------------------------------------------------------------ */

static void test_sphere_from_outside(void **state)
{
    sr_object s = obj_of("sphere { <0,0,5>, 1 }");
    sr_ray r = ray_of(0, 0, 0, 0, 0, 1);
    sr_hit h;
    (void)state;
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);                 /* the near side, z = 4 */
    assert_normal(&s, &r, &h, 0, 0, -1, 1e-6);
    /* an oblique ray: from (3,0,1) toward the centre, |(−3,0,4)| = 5 */
    r = ray_of(3, 0, 1, -3, 0, 4);
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
    assert_normal(&s, &r, &h, 0.6, 0, -0.8, 1e-6);
}

static void test_sphere_from_inside(void **state)
{
    sr_object s = obj_of("sphere { <0,0,5>, 2 }");
    sr_ray r = ray_of(0, 0, 5, 1, 0, 0);
    sr_hit h;
    (void)state;
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 2.0, 1e-6);                 /* the far side only */
    assert_normal(&s, &r, &h, 1, 0, 0, 1e-6);       /* outward */
    r = ray_of(0, 0, 4, 0, 0, -1);                  /* off-centre: 1 to go back */
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 1.0, 1e-6);
}

static void test_sphere_misses(void **state)
{
    sr_object s = obj_of("sphere { <0,0,5>, 1 }");
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(0, 0, 0, 0, 0, -1);                  /* behind the origin */
    assert_false(hit_of(&s, &r, &h));
    r = ray_of(2, 0, 0, 0, 0, 1);                   /* passes beside it */
    assert_false(hit_of(&s, &r, &h));
    r = ray_of(0, 0, 0, 0, 1, 0);                   /* perpendicular */
    assert_false(hit_of(&s, &r, &h));
    r = ray_of(0, 0, 10, 0, 0, 1);                  /* beyond it, going away */
    assert_false(hit_of(&s, &r, &h));
}

static void test_sphere_tangent(void **state)
{
    sr_object s = obj_of("sphere { <0,0,5>, 1 }");
    sr_ray r;
    sr_hit h;
    (void)state;
    /* x = 1 touches the sphere at (1,0,5): a hit there, if any */
    r = ray_of(1, 0, 0, 0, 0, 1);
    if (hit_of(&s, &r, &h))
        SR_ASSERT_NEAR(h.t, 5.0, 1e-3);
    /* just inside the silhouette hits near t = 5, just outside misses */
    r = ray_of(0.999, 0, 0, 0, 0, 1);
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 5.0 - sqrt(1 - 0.999 * 0.999), 1e-4);
    r = ray_of(1.001, 0, 0, 0, 0, 1);
    assert_false(hit_of(&s, &r, &h));
}

static void test_sphere_ray_on_surface(void **state)
{
    sr_object s = obj_of("sphere { <0,0,5>, 1 }");
    sr_ray r;
    sr_hit h;
    (void)state;
    /* starting on the near surface going in: no hit at t ~ 0, the far side at 2 */
    r = ray_of(0, 0, 4, 0, 0, 1);
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 2.0, 1e-5);
    /* starting on the surface going out: nothing */
    r = ray_of(0, 0, 4, 0, 0, -1);
    assert_false(hit_of(&s, &r, &h));
    /* from a point on the surface at an angle, into the sphere: the chord.
     * (0.6, 0, 4.2) is on the sphere; toward -x the chord is 1.2 long. */
    r = ray_of(0.6, 0, 4.2, -1, 0, 0);
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 1.2, 1e-5);
}

/* Radius 0.01 at distance 1000: r^2 = 1e-4 is below half an ulp of
 * |f|^2 = 1e6 in float, so the textbook b^2 - c discriminant is zero or
 * negative; the stable form must still hit. */
static void test_sphere_tiny_and_far(void **state)
{
    sr_object s = obj_of("sphere { <0,0,1000>, 0.01 }");
    sr_ray r = ray_of(0, 0, 0, 0, 0, 1);
    sr_hit h;
    sr_vec3 p;
    (void)state;
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 999.99, 2e-3);
    p = point_of(&r, &h);
    SR_ASSERT_NEAR(p.z, 999.99, 2e-3);
    /* off-axis by half the radius: the chord's near end at 1000 - 0.01 cos 30 */
    r = ray_of(0.005, 0, 0, 0, 0, 1);
    assert_true(hit_of(&s, &r, &h));
    SR_ASSERT_NEAR(h.t, 1000 - sqrt(1e-4 - 0.25e-4), 2e-3);
    /* aimed from the origin at a point 0.5 r off the centre */
    r = ray_of(0, 0, 0, 0.005, 0, 1000);
    assert_true(hit_of(&s, &r, &h));
    /* 1.1 r off: a miss */
    r = ray_of(0.011, 0, 0, 0, 0, 1);
    assert_false(hit_of(&s, &r, &h));
}

/* ---- plane ------------------------------------------------------------- */

static void test_plane_hits(void **state)
{
    sr_object pl = obj_of("plane { y, 0 }");
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(0, 1, 0, 0, -1, 0);
    assert_true(hit_of(&pl, &r, &h));
    SR_ASSERT_NEAR(h.t, 1.0, 1e-6);
    assert_normal(&pl, &r, &h, 0, 1, 0, 0);
    r = ray_of(0, -2, 0, 0, 1, 0);                   /* from below: planes are two-sided */
    assert_true(hit_of(&pl, &r, &h));
    SR_ASSERT_NEAR(h.t, 2.0, 1e-6);
    r = ray_of(5, 3, -7, 3, -4, 0);                  /* oblique: 3 down at 4/5 per unit */
    assert_true(hit_of(&pl, &r, &h));
    SR_ASSERT_NEAR(h.t, 3.75, 1e-6);
}

/* POV-Ray normalises the normal and keeps the distance: plane { <0,2,0>, 1 }
 * is y = 1, as POV-Ray renders it (tests/parity/POVRAY-FACTS.md, "Boxes and
 * planes"). */
static void test_plane_unnormalised_normal(void **state)
{
    sr_object pl = obj_of("plane { <0,2,0>, 1 }");
    sr_ray r = ray_of(0, 0, 0, 0, 1, 0);
    sr_hit h;
    (void)state;
    assert_true(hit_of(&pl, &r, &h));
    SR_ASSERT_NEAR(h.t, 1.0, 1e-6);
    pl = obj_of("plane { <0,0,-3>, 2 }");            /* -z . p = 2: z = -2 */
    r = ray_of(0, 0, 0, 0, 0, -1);
    assert_true(hit_of(&pl, &r, &h));
    SR_ASSERT_NEAR(h.t, 2.0, 1e-6);
    assert_normal(&pl, &r, &h, 0, 0, -1, 0);
}

static void test_plane_parallel_and_away(void **state)
{
    sr_object pl = obj_of("plane { y, 0 }");
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(0, 1, 0, 1, 0, 0);                    /* parallel above */
    assert_false(hit_of(&pl, &r, &h));
    r = ray_of(0, 0, 0, 0, 0, 1);                    /* parallel, in the plane */
    assert_false(hit_of(&pl, &r, &h));
    r = ray_of(0, 1, 0, 0, 1, 0);                    /* going away */
    assert_false(hit_of(&pl, &r, &h));
    /* starting on the plane, either way: no hit at t = 0 */
    r = ray_of(3, 0, 4, 0, 1, 0);
    assert_false(hit_of(&pl, &r, &h));
    r = ray_of(3, 0, 4, 0, -1, 1);
    assert_false(hit_of(&pl, &r, &h));
    /* nearly parallel (but above 1e-10): a distant hit, not a miss */
    r = ray_of(0, 1, 0, 1, -1e-4, 0);
    assert_true(hit_of(&pl, &r, &h));
    SR_ASSERT_NEAR(h.t, 1e4, 2.0);
}

/* ---- box --------------------------------------------------------------- */

static const char *unit_box = "box { <-1,-1,-1>, <1,1,1> }";

static void assert_box_normal(const sr_object *b, const sr_ray *r, const sr_hit *h, int axis, int sign)
{
    double n[3] = { 0, 0, 0 };
    n[axis] = sign;
    assert_normal(b, r, h, n[0], n[1], n[2], 0);
}

static void test_box_outside_inside(void **state)
{
    sr_object b = obj_of(unit_box);
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(0, 0, -5, 0, 0, 1);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
    assert_box_normal(&b, &r, &h, 2, -1);
    r = ray_of(0.5, 0.25, 5, 0, 0, -1);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
    assert_box_normal(&b, &r, &h, 2, 1);
    r = ray_of(-7, 0.3, 0.2, 1, 0, 0);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 6.0, 1e-6);
    assert_box_normal(&b, &r, &h, 0, -1);
    r = ray_of(0, 0, 0, 0, 1, 0);                    /* inside: the far face */
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 1.0, 1e-6);
    assert_box_normal(&b, &r, &h, 1, 1);
    r = ray_of(0.5, 0, 0, -1, 0, 0);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 1.5, 1e-6);
    assert_box_normal(&b, &r, &h, 0, -1);
}

static void test_box_corners_sorted(void **state)
{
    /* corners given high-first are sorted: the same box */
    sr_object b = obj_of("box { <1,2,3>, <-1,-2,-3> }");
    sr_ray r = ray_of(0, 0, -10, 0, 0, 1);
    sr_hit h;
    (void)state;
    assert_true(b.g.box.lo.x == -1 && b.g.box.lo.y == -2 && b.g.box.lo.z == -3);
    assert_true(b.g.box.hi.x == 1 && b.g.box.hi.y == 2 && b.g.box.hi.z == 3);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 7.0, 1e-6);
}

static void test_box_misses(void **state)
{
    sr_object b = obj_of(unit_box);
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(0, 0, -5, 0, 0, -1);                  /* pointing away */
    assert_false(hit_of(&b, &r, &h));
    r = ray_of(0, 3, -5, 0, -0.1, 1);                /* passes above the near face and below... */
    assert_false(hit_of(&b, &r, &h));                /* y at z=-1: 2.6, at z=1: 2.4 */
    r = ray_of(0, 0, 5, 0, 0, 1);                    /* beyond it, going away */
    assert_false(hit_of(&b, &r, &h));
}

/* A ray parallel to a pair of faces: the slab of that axis decides alone
 * (an axis with |d| < 1e-10 is parallel: a miss if the origin is outside
 * that slab, no constraint otherwise). */
static void test_box_parallel_to_face(void **state)
{
    sr_object b = obj_of(unit_box);
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(2, 0, -5, 0, 0, 1);                   /* outside the x slab */
    assert_false(hit_of(&b, &r, &h));
    r = ray_of(-1.0001, 0, -5, 0, 0, 1);
    assert_false(hit_of(&b, &r, &h));
    r = ray_of(0.5, 0, -5, 0, 0, 1);                 /* inside the x slab */
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
    assert_box_normal(&b, &r, &h, 2, -1);
    r = ray_of(0.999, 0.999, -5, 0, 0, 1);           /* inside both parallel slabs */
    assert_true(hit_of(&b, &r, &h));
    r = ray_of(0.5, 0.5, 0.5, 1, 0, 0);              /* inside the box, parallel to y and z faces */
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 0.5, 1e-6);
    assert_box_normal(&b, &r, &h, 0, 1);
    r = ray_of(0.5, 5, 0.5, 1, 0, 0);                /* outside the y slab, parallel to it */
    assert_false(hit_of(&b, &r, &h));
    /* sliding along a face (origin exactly on the slab's boundary): if it
     * counts as a hit, it is where the ray meets the z = -1 face */
    r = ray_of(1, 0, -5, 0, 0, 1);
    if (hit_of(&b, &r, &h))
        SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
}

static void test_box_edges(void **state)
{
    sr_object b = obj_of(unit_box);
    sr_ray r;
    sr_hit h;
    sr_vec3 p;
    (void)state;
    /* entering exactly through the edge y = 1, z = -1 along (0,-1,1)/sqrt2 */
    r = ray_of(0, 3, -3, 0, -1, 1);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 2 * sqrt(2.0), 1e-5);
    p = point_of(&r, &h);
    SR_ASSERT_NEAR(p.y, 1, 1e-5);
    SR_ASSERT_NEAR(p.z, -1, 1e-5);
    assert_true(h.face == 3 || h.face == 4);         /* +y or -z face */
    /* grazing the same edge from outside, along (0,1,1): touching at one
     * point. Moved 1e-3 outward it misses, 1e-3 inward it hits. */
    r = ray_of(0, 0 + 1e-3, -2 - 1e-3, 0, 1, 1);
    assert_false(hit_of(&b, &r, &h));
    r = ray_of(0, 0 - 1e-3, -2 + 1e-3, 0, 1, 1);
    assert_true(hit_of(&b, &r, &h));
    p = point_of(&r, &h);
    SR_ASSERT_NEAR(p.y, 1, 3e-3);
    SR_ASSERT_NEAR(p.z, -1, 3e-3);
}

static void test_box_corners(void **state)
{
    sr_object b = obj_of(unit_box);
    sr_ray r;
    sr_hit h;
    sr_vec3 p;
    sr_vec3 n;
    (void)state;
    /* along the main diagonal: into the corner (-1,-1,-1), t = 4 sqrt 3 */
    r = ray_of(-5, -5, -5, 1, 1, 1);
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 4 * sqrt(3.0), 1e-5);
    p = point_of(&r, &h);
    SR_ASSERT_NEAR(p.x, -1, 1e-5);
    SR_ASSERT_NEAR(p.y, -1, 1e-5);
    SR_ASSERT_NEAR(p.z, -1, 1e-5);
    n = sr_object_normal(&b, &h, p);
    SR_ASSERT_NEAR(n.x + n.y + n.z, -1, 0);          /* one of -x, -y, -z */
    SR_ASSERT_NEAR(len3(n), 1, 0);
    /* touching only the corner (1,1,1) along (1,-1,1): shifted 1e-3
     * outward along (1,1,1) it misses, inward it hits */
    r = ray_of(1 + 1e-3 - 2, 1 + 1e-3 + 2, 1 + 1e-3 - 2, 1, -1, 1);
    assert_false(hit_of(&b, &r, &h));
    r = ray_of(1 - 1e-3 - 2, 1 - 1e-3 + 2, 1 - 1e-3 - 2, 1, -1, 1);
    assert_true(hit_of(&b, &r, &h));
}

static void test_box_ray_on_surface(void **state)
{
    sr_object b = obj_of(unit_box);
    sr_ray r;
    sr_hit h;
    (void)state;
    r = ray_of(0, 0, -1, 0, 0, 1);                   /* on the near face going in */
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 2.0, 1e-6);
    assert_box_normal(&b, &r, &h, 2, 1);
    r = ray_of(0, 0, -1, 0, 0, -1);                  /* on the face going out */
    assert_false(hit_of(&b, &r, &h));
    r = ray_of(0.2, -1, 0.3, 1, 1, 0);               /* on the bottom face, at 45 degrees in */
    assert_true(hit_of(&b, &r, &h));
    SR_ASSERT_NEAR(h.t, 0.8 * sqrt(2.0), 1e-5);      /* leaves through x = 1 */
    assert_box_normal(&b, &r, &h, 0, 1);
}

static void test_tmin_tmax_window(void **state)
{
    sr_object s = obj_of("sphere { <0,0,5>, 1 }");
    sr_object b = obj_of(unit_box);
    sr_ray r = ray_of(0, 0, 0, 0, 0, 1);
    sr_hit h;
    (void)state;
    /* nearest hit with tmin <= t < tmax */
    assert_false(sr_object_intersect(&s, &r, SR_RAY_TMIN, SR_R(4), &h));   /* 4 excluded */
    assert_true(sr_object_intersect(&s, &r, SR_RAY_TMIN, SR_R(4.001), &h));
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
    assert_true(sr_object_intersect(&s, &r, SR_R(4.5), SR_REAL_MAX, &h));  /* skips to the far side */
    SR_ASSERT_NEAR(h.t, 6.0, 1e-6);
    r = ray_of(0, 0, -5, 0, 0, 1);
    assert_true(sr_object_intersect(&b, &r, SR_R(5), SR_REAL_MAX, &h));    /* the exit face */
    SR_ASSERT_NEAR(h.t, 6.0, 1e-6);
    assert_false(sr_object_intersect(&b, &r, SR_R(6.5), SR_REAL_MAX, &h));
}

static void test_translate_and_scale(void **state)
{
    sr_object o;
    sr_vec3 lo, hi;
    (void)state;
    /* transforms apply in order: scale then translate, or the reverse */
    o = obj_of("sphere { <1,0,0>, 1 scale 2 translate <1,0,0> }");
    assert_true(o.g.sphere.centre.x == 3 && o.g.sphere.radius == 2);
    o = obj_of("sphere { <1,0,0>, 1 translate <1,0,0> scale 2 }");
    assert_true(o.g.sphere.centre.x == 4 && o.g.sphere.radius == 2);
    o = obj_of("sphere { <1,0,0>, 1 scale -2 }");    /* a negative scale mirrors */
    assert_true(o.g.sphere.centre.x == -2 && o.g.sphere.radius == 2);
    sr_object_bounds(&o, &lo, &hi);
    assert_true(lo.x == -4 && hi.x == 0 && lo.y == -2 && hi.z == 2);
    o = obj_of("box { <0,0,0>, <1,2,3> scale -1 translate <0,0,10> }");
    assert_true(o.g.box.lo.x == -1 && o.g.box.hi.x == 0);
    assert_true(o.g.box.lo.z == 7 && o.g.box.hi.z == 10);
    o = obj_of("plane { y, 1 translate <5,2,7> }");   /* y = 3 */
    assert_true(o.g.plane.dist == 3);
    o = obj_of("plane { y, 1 scale 3 }");             /* y = 3 */
    assert_true(o.g.plane.dist == 3);
    o = obj_of("plane { y, 1 scale -3 }");            /* y = -3: n.p = -3 */
    assert_true(o.g.plane.dist == -3 && o.g.plane.normal.y == 1);
}

/* ---- property test against a double-precision reference --------------- */

typedef struct ref_hit {
    int hit;          /* 0 miss, 1 hit */
    int ambiguous;    /* grazing / origin on the surface: either answer is fine */
    double t;
} ref_hit;

static double d3dot(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void v2d(sr_vec3 v, double *d)
{
    d[0] = v.x;
    d[1] = v.y;
    d[2] = v.z;
}

static ref_hit ref_sphere(const double *c, double rad, const double *o, const double *d)
{
    ref_hit r = { 0, 0, 0 };
    double f[3] = { o[0] - c[0], o[1] - c[1], o[2] - c[2] };
    double a = d3dot(d, d), b = d3dot(f, d), cc = d3dot(f, f) - rad * rad;
    double disc = b * b - a * cc, t0, t1, h;
    if (fabs(disc) < 1e-2 * rad * rad * a)       /* within 0.1 r of the silhouette */
        r.ambiguous = 1;
    if (disc < 0)
        return r;
    h = sqrt(disc);
    t0 = (-b - h) / a;
    t1 = (-b + h) / a;
    if (fabs(t0) < 1e-3 || fabs(t1) < 1e-3)
        r.ambiguous = 1;
    if (t0 >= 1e-4) {
        r.hit = 1;
        r.t = t0;
    } else if (t1 >= 1e-4) {
        r.hit = 1;
        r.t = t1;
    }
    return r;
}

static ref_hit ref_plane(const double *n, double dist, const double *o, const double *d)
{
    ref_hit r = { 0, 0, 0 };
    double den = d3dot(n, d), t;
    if (fabs(den) < 1e-3)
        r.ambiguous = 1;
    if (den == 0)
        return r;
    t = (dist - d3dot(n, o)) / den;
    if (fabs(t) < 1e-3)
        r.ambiguous = 1;
    if (t >= 1e-4) {
        r.hit = 1;
        r.t = t;
    }
    return r;
}

static ref_hit ref_box(const double *lo, const double *hi, const double *o, const double *d)
{
    ref_hit r = { 0, 0, 0 };
    double tn = -1e300, tf = 1e300;
    int i;
    for (i = 0; i < 3; i++) {
        double t1, t2;
        if (fabs(d[i]) < 1e-6) {
            if (fabs(o[i] - lo[i]) < 1e-4 || fabs(o[i] - hi[i]) < 1e-4)
                r.ambiguous = 1;
            if (d[i] == 0) {
                if (o[i] < lo[i] || o[i] > hi[i])
                    return r;
                continue;
            }
        }
        t1 = (lo[i] - o[i]) / d[i];
        t2 = (hi[i] - o[i]) / d[i];
        if (t1 > t2) {
            double t = t1;
            t1 = t2;
            t2 = t;
        }
        if (t1 > tn)
            tn = t1;
        if (t2 < tf)
            tf = t2;
    }
    if (fabs(tn - tf) < 1e-4 * (1 + fabs(tn)) || fabs(tn) < 1e-3 || fabs(tf) < 1e-3)
        r.ambiguous = 1;          /* through an edge or corner, or from the surface */
    if (tn > tf)
        return r;
    if (tn >= 1e-4) {
        r.hit = 1;
        r.t = tn;
    } else if (tf >= 1e-4) {
        r.hit = 1;
        r.t = tf;
    }
    return r;
}

/* A ray from a random origin: half aimed near the object, half anywhere. */
static sr_ray random_ray(sr_test_rng *g, const double *aim, double spread)
{
    double o[3], d[3], l;
    int i;
    do {
        for (i = 0; i < 3; i++)
            o[i] = sr_test_uniform(g, -20, 20);
        if (sr_test_next(g) & 1) {
            for (i = 0; i < 3; i++)
                d[i] = aim[i] + sr_test_uniform(g, -spread, spread) - o[i];
        } else {
            for (i = 0; i < 3; i++)
                d[i] = sr_test_uniform(g, -1, 1);
        }
        l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    } while (!(l > 1e-3));
    return ray_of(o[0], o[1], o[2], d[0], d[1], d[2]);
}

typedef struct prop_counts {
    int hits, misses, ambiguous;
} prop_counts;

/* Checks one intersection against the reference; returns 1 if it hit. */
static int check_one(const sr_object *ob, const sr_ray *r, ref_hit ref, prop_counts *pc)
{
    sr_hit h;
    int got = hit_of(ob, r, &h);
    double o[3], d[3];
    v2d(r->o, o);
    v2d(r->d, d);
    if (ref.ambiguous) {
        pc->ambiguous++;
    } else if (got != ref.hit) {
        print_error("hit/miss disagree: core %d, reference %d (ref t %.9g, core t %.9g), "
                    "o = <%.9g,%.9g,%.9g> d = <%.9g,%.9g,%.9g>\n",
                    got, ref.hit, ref.t, (double)h.t, o[0], o[1], o[2], d[0], d[1], d[2]);
        fail();
    }
    if (!got) {
        pc->misses++;
        return 0;
    }
    pc->hits++;
    assert_false(isnan(h.t));
    assert_true(h.t >= SR_RAY_TMIN && h.t < SR_REAL_MAX);
    if (!ref.ambiguous)
        SR_ASSERT_NEAR(h.t, ref.t, 1e-4 * (1 + ref.t));
    {
        sr_vec3 p = point_of(r, &h), n = sr_object_normal(ob, &h, p);
        double pd[3];
        double tol = 1e-4 * (1 + h.t);
        v2d(p, pd);
        assert_false(isnan(n.x) || isnan(n.y) || isnan(n.z));
        SR_ASSERT_NEAR(len3(n), 1.0, 1e-4);
        if (ob->type == SR_OBJ_SPHERE) {
            double c[3], e[3];
            v2d(ob->g.sphere.centre, c);
            e[0] = pd[0] - c[0];
            e[1] = pd[1] - c[1];
            e[2] = pd[2] - c[2];
            SR_ASSERT_NEAR(sqrt(d3dot(e, e)), ob->g.sphere.radius, tol);
        } else if (ob->type == SR_OBJ_PLANE) {
            double n3[3];
            v2d(ob->g.plane.normal, n3);
            SR_ASSERT_NEAR(d3dot(n3, pd), ob->g.plane.dist, tol);
        } else {
            double lo[3], hi[3];
            int axis = h.face / 2, i;
            v2d(ob->g.box.lo, lo);
            v2d(ob->g.box.hi, hi);
            assert_in_range(h.face, 0, 5);
            /* on the face it reports, inside the other two slabs */
            SR_ASSERT_NEAR(pd[axis], (h.face & 1) ? hi[axis] : lo[axis], tol);
            for (i = 0; i < 3; i++) {
                assert_true(pd[i] >= lo[i] - tol);
                assert_true(pd[i] <= hi[i] + tol);
            }
        }
    }
    return 1;
}

static void test_property_spheres(void **state)
{
    sr_test_rng g = { 1u };
    prop_counts pc = { 0, 0, 0 };
    int k, j;
    (void)state;
    for (k = 0; k < 200; k++) {
        double c[3] = { sr_test_uniform(&g, -10, 10), sr_test_uniform(&g, -10, 10), sr_test_uniform(&g, -10, 10) };
        double rad = sr_test_uniform(&g, 0.1, 5);
        sr_object s = obj_of("sphere { <%.9g,%.9g,%.9g>, %.9g }", c[0], c[1], c[2], rad);
        double cf[3];
        v2d(s.g.sphere.centre, cf);
        for (j = 0; j < 20; j++) {
            sr_ray r = random_ray(&g, cf, 1.5 * rad);
            double o[3], d[3];
            v2d(r.o, o);
            v2d(r.d, d);
            check_one(&s, &r, ref_sphere(cf, s.g.sphere.radius, o, d), &pc);
        }
    }
    /* enough of each outcome to mean something, few ambiguous */
    assert_true(pc.hits > 800 && pc.misses > 800);
    assert_true(pc.ambiguous < 200);
}

static void test_property_planes(void **state)
{
    sr_test_rng g = { 2u };
    prop_counts pc = { 0, 0, 0 };
    int k, j;
    (void)state;
    for (k = 0; k < 200; k++) {
        double n[3] = { sr_test_uniform(&g, -1, 1), sr_test_uniform(&g, -1, 1), sr_test_uniform(&g, -1, 1) };
        sr_object pl = obj_of("plane { <%.9g,%.9g,%.9g>, %.9g }", n[0], n[1], n[2], sr_test_uniform(&g, -10, 10));
        double nf[3], zero[3] = { 0, 0, 0 };
        v2d(pl.g.plane.normal, nf);
        SR_ASSERT_NEAR(sqrt(d3dot(nf, nf)), 1.0, 2e-7);   /* the parser normalised it */
        for (j = 0; j < 20; j++) {
            sr_ray r = random_ray(&g, zero, 20);
            double o[3], d[3];
            v2d(r.o, o);
            v2d(r.d, d);
            check_one(&pl, &r, ref_plane(nf, pl.g.plane.dist, o, d), &pc);
        }
    }
    assert_true(pc.hits > 1000 && pc.misses > 1000);
    assert_true(pc.ambiguous < 100);
}

static void test_property_boxes(void **state)
{
    sr_test_rng g = { 3u };
    prop_counts pc = { 0, 0, 0 };
    int k, j, i;
    (void)state;
    for (k = 0; k < 200; k++) {
        double a[3], b[3], lo[3], hi[3], mid[3];
        sr_object bx;
        for (i = 0; i < 3; i++) {
            a[i] = sr_test_uniform(&g, -10, 10);
            b[i] = a[i] + sr_test_uniform(&g, 0.1, 5) * ((sr_test_next(&g) & 1) ? 1 : -1);
        }
        bx = obj_of("box { <%.9g,%.9g,%.9g>, <%.9g,%.9g,%.9g> }", a[0], a[1], a[2], b[0], b[1], b[2]);
        v2d(bx.g.box.lo, lo);
        v2d(bx.g.box.hi, hi);
        for (i = 0; i < 3; i++) {
            assert_true(lo[i] <= hi[i]);
            mid[i] = (lo[i] + hi[i]) / 2;
        }
        for (j = 0; j < 20; j++) {
            sr_ray r;
            double o[3], d[3];
            if (j % 5 == 4) {
                /* axis-parallel rays: one or two direction components zero */
                double dd[3];
                for (i = 0; i < 3; i++) {
                    o[i] = sr_test_uniform(&g, lo[i] - 1, hi[i] + 1);
                    dd[i] = (int)(sr_test_next(&g) % 3) - 1;
                }
                /* moving +1 along one axis from below the box */
                dd[j % 3] = 1;
                o[j % 3] = lo[j % 3] - 3;
                r = ray_of(o[0], o[1], o[2], dd[0], dd[1], dd[2]);
            } else {
                r = random_ray(&g, mid, 0.6 * (hi[0] - lo[0] + hi[1] - lo[1] + hi[2] - lo[2]) / 3);
            }
            v2d(r.o, o);
            v2d(r.d, d);
            check_one(&bx, &r, ref_box(lo, hi, o, d), &pc);
        }
    }
    assert_true(pc.hits > 800 && pc.misses > 800);
    assert_true(pc.ambiguous < 200);
}

/* ---- scene queries: the BVH against brute force ----------------------- */

static void test_scene_nearest_and_occluded_vs_brute_force(void **state)
{
    static char text[64 * 1024];
    sr_test_rng g = { 5u };
    sr_context *ctx;
    size_t n = 0;
    int i, k, hits = 0, occl = 0;
    (void)state;
    /* 60 spheres and boxes (enough for a BVH: SR_BVH_MIN_OBJECTS is 8), a
     * plane, and a few no_shadow objects */
    n += (size_t)snprintf(text + n, sizeof text - n, "plane { y, -12 }\n");
    for (i = 0; i < 60; i++) {
        double x = sr_test_uniform(&g, -10, 10), y = sr_test_uniform(&g, -10, 10), z = sr_test_uniform(&g, -10, 10);
        double s = sr_test_uniform(&g, 0.2, 1.5);
        const char *ns = (i % 7 == 3) ? "no_shadow" : "";
        if (i % 3)
            n += (size_t)snprintf(text + n, sizeof text - n, "sphere { <%.9g,%.9g,%.9g>, %.9g %s }\n", x, y, z, s, ns);
        else
            n += (size_t)snprintf(text + n, sizeof text - n, "box { <%.9g,%.9g,%.9g>, <%.9g,%.9g,%.9g> %s }\n",
                                  x, y, z, x + s, y + s * 0.7, z + s * 1.3, ns);
    }
    ctx = sr_test_ctx(&blk, text, 4, 4);
    assert_int_equal(ctx->nobjects, 61);
    assert_non_null(ctx->bvh);
    for (k = 0; k < 5000; k++) {
        double zero[3] = { 0, 0, 0 };
        sr_ray r = random_ray(&g, zero, 10);
        sr_hit best, h;
        int best_obj = -1, got, j;
        uint32_t last = 0;
        sr_real tmax = (sr_real)sr_test_uniform(&g, 0.5, 30);
        int any = 0;
        best.t = SR_REAL_MAX;
        for (j = 0; j < ctx->nobjects; j++)
            if (sr_object_intersect(&ctx->objects[j], &r, SR_RAY_TMIN, best.t, &h)) {
                best = h;
                best_obj = j;
            }
        got = sr_scene_nearest(ctx, &r, -1, &h);
        assert_int_equal(got, best_obj >= 0);
        if (got) {
            hits++;
            /* the same t (two objects may share it, so not always the
             * same index), and the object it names really is hit there */
            assert_true(h.t == best.t);
            assert_true(sr_object_intersect(&ctx->objects[h.obj], &r, SR_RAY_TMIN, SR_REAL_MAX, &best));
            assert_true(best.t == h.t);
        }
        /* any-hit: an occluder counts with 1e-3 < t < tmax - 1e-3 */
        for (j = 0; j < ctx->nobjects; j++)
            if (!ctx->objects[j].no_shadow &&
                sr_object_intersect(&ctx->objects[j], &r, SR_SHADOW_TMIN, tmax - SR_SHADOW_TMIN, &h))
                any = 1;
        got = sr_scene_occluded(ctx, &r, tmax, -1, &last);
        assert_int_equal(got != 0, any);
        occl += any;
        if (got)
            assert_true(last >= 1 && (int)last <= ctx->nobjects && !ctx->objects[last - 1].no_shadow);
        /* the cached occluder gives the same answer on a second query */
        assert_int_equal(sr_scene_occluded(ctx, &r, tmax, -1, &last) != 0, any);
    }
    assert_true(hits > 500 && hits < 4900);
    assert_true(occl > 200);
}

/* A ray parallel to an axis whose origin lies exactly on a box's face plane
 * gets the same answer through the BVH as from the box alone: the origin on
 * a slab boundary is inside the slab (POV-Ray: a parallel axis misses only
 * when the origin is outside it; tests/parity/POVRAY-FACTS.md, "Boxes"),
 * and the BVH's node test must not cull it (where inv_d = 1e20 for d = 0
 * gives t = (hi - o) * inv_d = 0 at the high bound). 8 boxes
 * <-1,2i,-1>,<1,2i+0.5,1> (a BVH); rays o = (x, 0.25, -5), d = +z, at the
 * low bound x = -1 and the high bound x = 1: box 0 is hit, and
 * sr_scene_nearest and sr_scene_occluded agree. */
static void test_bvh_agrees_on_face_plane_rays(void **state)
{
    static char text[4096];
    size_t n = 0;
    int i;
    sr_context *ctx;
    static const float xs[] = { -1, 1 };
    size_t k;
    (void)state;
    for (i = 0; i < 8; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "box { <-1,%d,-1>, <1,%g,1> }\n", 2 * i, 2 * i + 0.5);
    ctx = sr_test_ctx(&blk, text, 4, 4);
    assert_non_null(ctx->bvh);
    for (k = 0; k < sizeof xs / sizeof xs[0]; k++) {
        sr_ray r = ray_of(xs[k], 0.25, -5, 0, 0, 1);
        sr_hit h, hb;
        uint32_t last = 0;
        int brute = sr_object_intersect(&ctx->objects[0], &r, SR_RAY_TMIN, SR_REAL_MAX, &hb);
        assert_true(brute);
        assert_int_equal(sr_scene_nearest(ctx, &r, -1, &h), brute);
        assert_int_equal(sr_scene_occluded(ctx, &r, SR_R(10), -1, &last) != 0, brute);
    }
}

static void test_scene_skip(void **state)
{
    sr_context *ctx = sr_test_ctx(&blk, "sphere { <0,0,5>, 1 } sphere { <0,0,10>, 1 }", 4, 4);
    sr_ray r = ray_of(0, 0, 0, 0, 0, 1);
    sr_hit h;
    uint32_t last = 0;
    (void)state;
    assert_true(sr_scene_nearest(ctx, &r, -1, &h));
    assert_int_equal(h.obj, 0);
    SR_ASSERT_NEAR(h.t, 4.0, 1e-6);
    assert_true(sr_scene_nearest(ctx, &r, 0, &h));       /* skip the first */
    assert_int_equal(h.obj, 1);
    SR_ASSERT_NEAR(h.t, 9.0, 1e-6);
    assert_true(sr_scene_occluded(ctx, &r, SR_R(20), 0, &last));
    assert_int_equal(last, 2);
    last = 0;
    assert_false(sr_scene_occluded(ctx, &r, SR_R(8.5), 0, &last));  /* second one beyond tmax */
    /* a cached occluder that is the skipped object is not used */
    last = 1;
    assert_false(sr_scene_occluded(ctx, &r, SR_R(8.5), 0, &last));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_from_outside),
        cmocka_unit_test(test_sphere_from_inside),
        cmocka_unit_test(test_sphere_misses),
        cmocka_unit_test(test_sphere_tangent),
        cmocka_unit_test(test_sphere_ray_on_surface),
        cmocka_unit_test(test_sphere_tiny_and_far),
        cmocka_unit_test(test_plane_hits),
        cmocka_unit_test(test_plane_unnormalised_normal),
        cmocka_unit_test(test_plane_parallel_and_away),
        cmocka_unit_test(test_box_outside_inside),
        cmocka_unit_test(test_box_corners_sorted),
        cmocka_unit_test(test_box_misses),
        cmocka_unit_test(test_box_parallel_to_face),
        cmocka_unit_test(test_box_edges),
        cmocka_unit_test(test_box_corners),
        cmocka_unit_test(test_box_ray_on_surface),
        cmocka_unit_test(test_tmin_tmax_window),
        cmocka_unit_test(test_translate_and_scale),
        cmocka_unit_test(test_property_spheres),
        cmocka_unit_test(test_property_planes),
        cmocka_unit_test(test_property_boxes),
        cmocka_unit_test(test_scene_nearest_and_occluded_vs_brute_force),
        cmocka_unit_test(test_scene_skip),
        cmocka_unit_test(test_bvh_agrees_on_face_plane_rays),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
