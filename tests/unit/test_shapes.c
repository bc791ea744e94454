/* test_shapes.c - src/shape*.c: disc, cylinder and cone (closed and open),
 * triangle and smooth_triangle, a mesh through the BVH.
 *
 * Objects come from scene text (the core's own precomputation); every
 * intersection is checked against an independent double-precision
 * reference written here (a quadric solved in the textbook form, caps and
 * barycentric coordinates from scratch), on random rays.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "geom.h"
#include "scene_query.h"
#include "shape.h"

static sr_test_block blk;

static sr_context *ctx_of(const char *fmt, ...)
{
    static char text[256 * 1024];
    va_list ap;
    sr_context *ctx;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    ctx = sr_test_ctx(&blk, text, 4, 4);
    assert_true(ctx->nobjects >= 1);
    return ctx;
}

static sr_ray ray_of(dvec o, dvec d)
{
    sr_ray r;
    sr_ray_init(&r, sr_v3((float)o.x, (float)o.y, (float)o.z), sr_v3_norm(sr_v3((float)d.x, (float)d.y, (float)d.z)));
    return r;
}

static dvec rnd_dir(sr_test_rng *g)
{
    for (;;) {
        dvec d = dmk(sr_test_uniform(g, -1, 1), sr_test_uniform(g, -1, 1), sr_test_uniform(g, -1, 1));
        double l = dlen(d);
        if (l > 0.1 && l <= 1)
            return dscale(d, 1 / l);
    }
}

static dvec dcross(dvec a, dvec b)
{
    return dmk(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* ---- disc ---------------------------------------------------------------- */

static void test_disc_ring(void **state)
{
    sr_context *ctx = ctx_of("disc { <1, 2, 3>, <0, 2, 0>, 2, 0.5 }");
    const sr_object *o = &ctx->objects[0];
    sr_hit h;
    sr_ray r;
    (void)state;
    /* straight down at 1 from the centre: on the ring, t = 10 */
    r = ray_of(dmk(2, 12, 3), dmk(0, -1, 0));
    assert_true(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    assert_float_equal(h.t, 10, 1e-5);
    /* in the hole, and past the rim: misses */
    r = ray_of(dmk(1.3, 12, 3), dmk(0, -1, 0));
    assert_false(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    r = ray_of(dmk(1, 12, 5.1), dmk(0, -1, 0));
    assert_false(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    /* parallel to it, and away from it */
    r = ray_of(dmk(-5, 2, 3), dmk(1, 0, 0));
    assert_false(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    r = ray_of(dmk(2, 12, 3), dmk(0, 1, 0));
    assert_false(sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h));
    /* the normal made unit; inside is below */
    assert_float_equal(sr_object_normal(o, &h, sr_v3(2, 2, 3)).y, 1, 1e-6);
    assert_true(sr_shape_inside(o, sr_v3(50, 1.9f, -40)));
    assert_false(sr_shape_inside(o, sr_v3(50, 2.1f, -40)));
    assert_int_equal(sr_object_convex_solid(o), 0);
}

/* ---- cylinder and cone ---------------------------------------------------- */

typedef struct ref_cone {
    dvec base, axis;
    double len, r1, r2;
    int open;
} ref_cone;

/* The nearest t > tmin of the textbook quadric and the two cap discs. */
static double ref_cone_hit(const ref_cone *c, dvec o, dvec d, double tmin, int *face)
{
    double k = (c->r2 - c->r1) / c->len, best = 1e300, ts[2];
    dvec f = dsub(o, c->base);
    double fs = ddot(f, c->axis), ds = ddot(d, c->axis);
    dvec fp = dsub(f, dscale(c->axis, fs)), dp = dsub(d, dscale(c->axis, ds));
    double rf = c->r1 + k * fs;
    double A = ddot(dp, dp) - k * k * ds * ds, B = ddot(fp, dp) - k * ds * rf, C = ddot(fp, fp) - rf * rf;
    double disc = B * B - A * C;
    int i;
    *face = -1;
    if (disc >= 0 && fabs(A) > 1e-12) {
        ts[0] = (-B - sqrt(disc)) / A;
        ts[1] = (-B + sqrt(disc)) / A;
        for (i = 0; i < 2; i++) {
            double s = fs + ts[i] * ds;
            if (ts[i] > tmin && ts[i] < best && s >= 0 && s <= c->len) {
                best = ts[i];
                *face = 0;
            }
        }
    }
    if (!c->open && fabs(ds) > 1e-12) {
        for (i = 0; i < 2; i++) {
            double at = i ? c->len : 0, rad = i ? c->r2 : c->r1;
            double t = (at - fs) / ds;
            dvec e = dmadd(fp, dp, t);
            if (t > tmin && t < best && ddot(e, e) <= rad * rad) {
                best = t;
                *face = i + 1;
            }
        }
    }
    return best;
}

/* Random rays from around the cone at the cone: the nearest hit agrees
 * with the reference (t within 1e-3 of the cone's size, the same face)
 * but where the reference is within 1e-3 of a silhouette or a rim. */
static void check_cone(const char *text, ref_cone c, unsigned seed)
{
    sr_context *ctx = ctx_of("%s", text);
    const sr_object *o = &ctx->objects[0];
    sr_test_rng g = { seed };
    int k, hits = 0, compared = 0;
    double size = c.len + c.r1 + c.r2;
    for (k = 0; k < 20000; k++) {
        dvec mid = dmadd(c.base, c.axis, c.len * 0.5);
        dvec target = dadd(mid, dmk(sr_test_uniform(&g, -1, 1) * size, sr_test_uniform(&g, -1, 1) * size,
                                    sr_test_uniform(&g, -1, 1) * size));
        dvec orig = (k % 4 == 0) ? dadd(mid, dscale(rnd_dir(&g), 0.3 * sr_test_uniform(&g, 0, 1) * c.r1))
                                 : dadd(mid, dscale(rnd_dir(&g), 3 * size));
        dvec d;
        sr_ray r;
        sr_hit h;
        int face, got;
        double tr;
        int f2;
        r = ray_of(orig, dsub(target, orig));
        d = dv(r.d);
        tr = ref_cone_hit(&c, dv(r.o), d, 1e-4, &face);
        got = sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h);
        /* near a decision boundary: the two may rightly differ */
        {
            ref_cone in = c, out = c;
            in.r1 -= 1e-3 * size; in.r2 -= 1e-3 * size;
            out.r1 += 1e-3 * size; out.r2 += 1e-3 * size;
            if (in.r1 < 0) in.r1 = 0;
            if (in.r2 < 0) in.r2 = 0;
            (void)ref_cone_hit(&in, dv(r.o), d, 1e-4, &f2);
            if ((f2 >= 0) != (face >= 0) || f2 != face)
                continue;
            (void)ref_cone_hit(&out, dv(r.o), d, 1e-4, &f2);
            if ((f2 >= 0) != (face >= 0) || f2 != face)
                continue;
        }
        compared++;
        assert_int_equal(got, face >= 0);
        if (!got)
            continue;
        hits++;
        assert_int_equal(h.face, face);
        if (fabs(h.t - tr) > 1e-3 * (size + tr)) {
            print_error("ray %d: t %.7g, reference %.7g\n", k, (double)h.t, tr);
            fail();
        }
        /* the normal is unit and, on the side, perpendicular to the
         * surface's line through the hit */
        {
            sr_vec3 p = sr_v3_madd(r.o, r.d, h.t);
            dvec n = dv(sr_object_normal(o, &h, p));
            assert_float_equal(dlen(n), 1, 1e-4);
            if (face == 0) {
                dvec q = dsub(dv(p), c.base);
                double s = ddot(q, c.axis);
                dvec radial = dsub(q, dscale(c.axis, s));
                dvec line = dadd(dscale(c.axis, c.len), dscale(radial, (c.r2 - c.r1) / dlen(radial)));
                assert_true(fabs(ddot(n, line)) < 2e-3 * dlen(line));
                assert_true(ddot(n, radial) > 0);
            } else {
                assert_float_equal(fabs(ddot(n, c.axis)), 1, 1e-5);
            }
        }
    }
    assert_true(compared > 15000);
    assert_true(hits > 2000);
}

static void test_cylinder_vs_reference(void **state)
{
    ref_cone c = { { 1, -1, 2 }, { 0, 0, 0 }, 0, 0.7, 0.7, 0 };
    dvec cap = dmk(2, 2, 1.5);
    (void)state;
    c.len = dlen(dsub(cap, c.base));
    c.axis = dscale(dsub(cap, c.base), 1 / c.len);
    check_cone("cylinder { <1, -1, 2>, <2, 2, 1.5>, 0.7 }", c, 11);
    c.open = 1;
    check_cone("cylinder { <1, -1, 2>, <2, 2, 1.5>, 0.7 open }", c, 12);
}

static void test_cone_vs_reference(void **state)
{
    ref_cone c = { { 0, 0, 0 }, { 0, 0, 0 }, 0, 1.2, 0.3, 0 };
    dvec cap = dmk(0.5, 2, -0.5);
    (void)state;
    c.len = dlen(cap);
    c.axis = dscale(cap, 1 / c.len);
    check_cone("cone { 0, 1.2, <0.5, 2, -0.5>, 0.3 }", c, 21);
    c.open = 1;
    check_cone("cone { 0, 1.2, <0.5, 2, -0.5>, 0.3 open }", c, 22);
    /* to a point, and a flat one */
    c.r2 = 0;
    c.open = 0;
    check_cone("cone { 0, 1.2, <0.5, 2, -0.5>, 0 }", c, 23);
    c.base = dmk(0, 1, 0);
    c.axis = dmk(0, 1, 0);
    c.len = 0.25;
    c.r1 = 2;
    c.r2 = 0.5;
    check_cone("cone { <0, 1, 0>, 2, <0, 1.25, 0>, 0.5 }", c, 24);
}

static void test_cone_inside_and_self(void **state)
{
    sr_context *ctx = ctx_of("cylinder { 0, <0, 2, 0>, 1 } cylinder { <5, 0, 0>, <5, 2, 0>, 1 open }");
    const sr_object *closed = &ctx->objects[0], *open = &ctx->objects[1];
    (void)state;
    assert_int_equal(sr_object_convex_solid(closed), 1);
    assert_int_equal(sr_object_convex_solid(open), 0);
    assert_true(sr_shape_inside(closed, sr_v3(0.5f, 1, 0.5f)));
    assert_false(sr_shape_inside(closed, sr_v3(0.8f, 1, 0.8f)));
    assert_false(sr_shape_inside(closed, sr_v3(0, 2.01f, 0)));
    assert_false(sr_shape_inside(closed, sr_v3(-1e4f, 1, 3e4f)));
    assert_false(sr_shape_inside(open, sr_v3(5, 1, 0)));   /* an open cone has no inside */
    /* from the open tube's inner wall at x = 4: across the tube is blocked
     * (the far wall at t = 2), up and out of the open end is not */
    assert_true(sr_cone_self_blocks(open, sr_v3(4, 1, 0), sr_v3_norm(sr_v3(1, 0, 0)), 10));
    assert_false(sr_cone_self_blocks(open, sr_v3(4, 1, 0), sr_v3_norm(sr_v3(1, 0, 0)), 1.9f));
    assert_false(sr_cone_self_blocks(open, sr_v3(4, 1, 0), sr_v3_norm(sr_v3(0.2f, 1, 0)), 10));
    assert_false(sr_cone_self_blocks(open, sr_v3(4, 1, 0), sr_v3_norm(sr_v3(-1, 0, 0)), 10));
}

/* ---- triangles ------------------------------------------------------------ */

static void test_triangle_vs_reference(void **state)
{
    sr_context *ctx = ctx_of("triangle { <0.3, -1, 2>, <2, 0.5, 1>, <-1, 1.5, 0.2> }");
    const sr_object *o = &ctx->objects[0];
    dvec v0 = dmk(0.3, -1, 2), v1 = dmk(2, 0.5, 1), v2 = dmk(-1, 1.5, 0.2);
    dvec e1 = dsub(v1, v0), e2 = dsub(v2, v0), n = dcross(e1, e2);
    sr_test_rng g = { 31 };
    int k, hits = 0;
    (void)state;
    for (k = 0; k < 20000; k++) {
        dvec orig = dscale(rnd_dir(&g), sr_test_uniform(&g, 1, 20));
        dvec target = dadd(v0, dadd(dscale(e1, sr_test_uniform(&g, -0.3, 1.3)), dscale(e2, sr_test_uniform(&g, -0.3, 1.3))));
        sr_ray r = ray_of(orig, dsub(target, orig));
        dvec o_ = dv(r.o), d = dv(r.d);
        /* Moller-Trumbore in double */
        dvec pv = dcross(d, e2), tv = dsub(o_, v0), qv;
        double det = ddot(e1, pv), u, v, t;
        sr_hit h;
        int want, got;
        if (fabs(det) < 1e-3 * dlen(d) * dlen(e1) * dlen(e2))
            continue;                          /* grazing: t is ill-conditioned in any precision */
        u = ddot(tv, pv) / det;
        qv = dcross(tv, e1);
        v = ddot(d, qv) / det;
        t = ddot(e2, qv) / det;
        if (fabs(u) < 1e-4 || fabs(v) < 1e-4 || fabs(u + v - 1) < 1e-4 || fabs(t) < 1e-3)
            continue;                          /* on an edge or at the origin */
        want = u > 0 && v > 0 && u + v < 1 && t > 1e-4;
        got = sr_object_intersect(o, &r, SR_RAY_TMIN, SR_REAL_MAX, &h);
        assert_int_equal(got, want);
        if (got) {
            dvec nn = dv(sr_object_normal(o, &h, sr_v3_madd(r.o, r.d, h.t)));
            hits++;
            assert_true(fabs(h.t - t) < 1e-4 * (1 + t));
            assert_true(fabs(fabs(ddot(nn, n)) / dlen(n) - 1) < 1e-5);
        }
    }
    assert_true(hits > 3000);
    assert_int_equal(sr_object_convex_solid(o), 0);
    assert_false(sr_shape_inside(o, sr_v3(0, 0, 0)));   /* POV-Ray: no inside */
}

static void test_smooth_triangle_normals(void **state)
{
    sr_context *ctx = ctx_of("smooth_triangle { <0,0,0>, <0,0,-2>, <1,0,0>, <1,1,-1>, <0,1,0>, <-1,0,-1> }");
    const sr_object *o = &ctx->objects[0];
    sr_hit h;
    sr_vec3 n;
    (void)state;
    h.face = 0;
    /* at a vertex: that vertex's normal, made unit */
    n = sr_object_normal(o, &h, sr_v3(1, 0, 0));
    assert_float_equal(n.x, 1 / sqrt(3.0), 1e-5);
    assert_float_equal(n.y, 1 / sqrt(3.0), 1e-5);
    assert_float_equal(n.z, -1 / sqrt(3.0), 1e-5);
    n = sr_object_normal(o, &h, sr_v3(0, 0, 0));
    assert_float_equal(n.z, -1, 1e-6);
    /* the centroid: the mean of the unit normals, made unit */
    n = sr_object_normal(o, &h, sr_v3(1.0f / 3, 1.0f / 3, 0));
    {
        double a = 1 / sqrt(3.0), b = 1 / sqrt(2.0);
        dvec m = dmk(a - b, a, -1 - a - b);
        m = dscale(m, 1 / dlen(m));
        assert_float_equal(n.x, m.x, 1e-4);
        assert_float_equal(n.y, m.y, 1e-4);
        assert_float_equal(n.z, m.z, 1e-4);
    }
}

/* A mesh of 2000 triangles (a bumpy sheet): one object each, in the BVH;
 * the nearest hit and the shadow query agree with a brute-force loop. */
static void test_mesh_bvh_vs_brute_force(void **state)
{
    static char text[512 * 1024];
    sr_test_rng g = { 41 };
    size_t n = 0;
    int i, j, k, hits = 0;
    sr_context *ctx;
    (void)state;
    n += (size_t)snprintf(text + n, sizeof text - n, "mesh {\n");
    for (i = 0; i < 40; i++)
        for (j = 0; j < 25; j++) {
            double x0 = i * 0.25 - 5, z0 = j * 0.4 - 5, x1 = x0 + 0.25, z1 = z0 + 0.4;
#define HY(x, z) (0.3 * sin((x) * 1.3) * cos((z) * 0.9))
            n += (size_t)snprintf(text + n, sizeof text - n,
                                  "triangle { <%.6f,%.6f,%.6f>, <%.6f,%.6f,%.6f>, <%.6f,%.6f,%.6f> }\n"
                                  "triangle { <%.6f,%.6f,%.6f>, <%.6f,%.6f,%.6f>, <%.6f,%.6f,%.6f> }\n",
                                  x0, HY(x0, z0), z0, x1, HY(x1, z0), z0, x1, HY(x1, z1), z1,
                                  x0, HY(x0, z0), z0, x1, HY(x1, z1), z1, x0, HY(x0, z1), z1);
        }
    n += (size_t)snprintf(text + n, sizeof text - n, "pigment { rgb 1 } }\n");
    ctx = sr_test_ctx(&blk, text, 4, 4);
    assert_int_equal(ctx->nobjects, 2000);
    assert_non_null(ctx->bvh);
    for (k = 0; k < 3000; k++) {
        dvec orig = dmk(sr_test_uniform(&g, -6, 6), sr_test_uniform(&g, 1, 4), sr_test_uniform(&g, -6, 6));
        dvec target = dmk(sr_test_uniform(&g, -6, 6), sr_test_uniform(&g, -0.5, 0.5), sr_test_uniform(&g, -6, 6));
        sr_ray r = ray_of(orig, dsub(target, orig));
        sr_hit best, h;
        int best_obj = -1, got;
        uint32_t last = 0;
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
            assert_int_equal(h.obj, best_obj);
            assert_true(h.t == best.t);
            assert_int_equal(sr_scene_occluded(ctx, &r, best.t + 1, -1, &last) != 0, 1);
            last = 0;
            assert_int_equal(sr_scene_occluded(ctx, &r, best.t * 0.5f, -1, &last), 0);
        }
    }
    assert_true(hits > 2000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_disc_ring),
        cmocka_unit_test(test_cylinder_vs_reference),
        cmocka_unit_test(test_cone_vs_reference),
        cmocka_unit_test(test_cone_inside_and_self),
        cmocka_unit_test(test_triangle_vs_reference),
        cmocka_unit_test(test_smooth_triangle_normals),
        cmocka_unit_test(test_mesh_bvh_vs_brute_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
