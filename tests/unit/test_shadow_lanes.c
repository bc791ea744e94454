/* test_shadow_lanes.c - src/shadow_lanes.c: four shadow rays at once give,
 * lane by lane, exactly the scalar path's answer (sr_shadow_blocked after
 * light.c's normalisation), and a full area-light grid taken four samples
 * at a time sums the same weights as the scalar loop.
 *
 * The samples are aimed at the hard cases: rays grazing a sphere's
 * silhouette, samples just inside or outside a sphere or the self object,
 * samples within 2e-4 of the point, spheres small and far (the stable
 * discriminant), planes nearly parallel to the ray. Any rounding that
 * differed between a lane and the scalar code would flip some of them.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <math.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "light.h"
#include "shadow_lanes.h"

#if SR_LANES

static sr_test_block blk;
static char scene[16 * 1024];

static float fu(sr_test_rng *g, double lo, double hi)
{
    return (float)sr_test_uniform(g, lo, hi);
}

static sr_vec3 unit_vec(sr_test_rng *g)
{
    for (;;) {
        sr_vec3 v = sr_v3(fu(g, -1, 1), fu(g, -1, 1), fu(g, -1, 1));
        sr_real l = sr_v3_len(v);
        if (l > SR_R(0.1) && l < 1)
            return sr_v3_div(v, l);
    }
}

/* A random scene: a few spheres (one of them a small far one), a plane
 * or two, a box sometimes (then the lanes must refuse the point). */
static sr_context *random_scene(sr_test_rng *g, int with_box)
{
    size_t n = 0;
    int i, ns = 1 + (int)(sr_test_next(g) % 6u), np = (int)(sr_test_next(g) % 3u);
    n += (size_t)snprintf(scene + n, sizeof scene - n, "light_source { <0, 10, 0> color rgb 1 }\n");
    for (i = 0; i < ns; i++)
        n += (size_t)snprintf(scene + n, sizeof scene - n, "sphere { <%.6f, %.6f, %.6f>, %.6f }\n",
                              sr_test_uniform(g, -4, 4), sr_test_uniform(g, -2, 6), sr_test_uniform(g, -4, 4),
                              sr_test_uniform(g, 0.05, 2.5));
    n += (size_t)snprintf(scene + n, sizeof scene - n, "sphere { <%.6f, 40, %.6f>, 0.02 }\n",
                          sr_test_uniform(g, -30, 30), sr_test_uniform(g, -30, 30));
    for (i = 0; i < np; i++)
        n += (size_t)snprintf(scene + n, sizeof scene - n, "plane { <%.6f, 1, %.6f>, %.6f }\n",
                              sr_test_uniform(g, -0.3, 0.3), sr_test_uniform(g, -0.3, 0.3),
                              sr_test_uniform(g, -2, 1));
    if (with_box)
        n += (size_t)snprintf(scene + n, sizeof scene - n, "box { <-1, 7, -1>, <1, 8, 1> }\n");
    assert_true(n < sizeof scene);
    return sr_test_ctx(&blk, scene, 8, 8);
}

/* A shading point on object k (or in space with k < 0), seen from outside
 * or inside. */
static sr_vec3 shading_point(sr_test_rng *g, const sr_context *ctx, int k, sr_shadow_self *self)
{
    const sr_object *o;
    sr_vec3 p, nrm;
    if (k < 0)
        return sr_v3(fu(g, -5, 5), fu(g, -1, 5), fu(g, -5, 5));
    o = &ctx->objects[k];
    self->obj = k;
    self->inside = 0;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        nrm = unit_vec(g);
        p = sr_v3_madd(o->g.sphere.centre, nrm, o->g.sphere.radius);
        self->inside = (int)(sr_test_next(g) & 1u);
        self->n = self->inside ? sr_v3_neg(nrm) : nrm;
        return p;
    case SR_OBJ_PLANE:
        nrm = o->g.plane.normal;
        p = sr_v3(fu(g, -5, 5), 0, fu(g, -5, 5));
        p = sr_v3_madd(p, nrm, o->g.plane.dist - sr_v3_dot(nrm, p));
        self->n = nrm;
        return p;
    case SR_OBJ_BOX:
        p = sr_v3(fu(g, -1, 1), o->g.box.hi.y, fu(g, -1, 1));
        self->n = sr_v3(0, SR_R(1), 0);
        return p;
    case SR_OBJ_DISC:            /* the scenes here have none */
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    return sr_v3(0, 0, 0);
}

/* A sample for the ray from p: anywhere, or aimed at a hard case. */
static sr_vec3 hard_sample(sr_test_rng *g, const sr_context *ctx, sr_vec3 p)
{
    const sr_object *o = &ctx->objects[sr_test_next(g) % (uint64_t)ctx->nobjects];
    uint64_t kind = sr_test_next(g) % 5u;
    float tiny = fu(g, -1e-5, 1e-5);
    if (kind == 0 || o->type != SR_OBJ_SPHERE) {
        if (kind == 1)   /* within 2e-4 of p, or just beyond */
            return sr_v3_madd(p, unit_vec(g), fu(g, 1e-4, 3e-4));
        return sr_v3(fu(g, -8, 8), fu(g, -2, 12), fu(g, -8, 8));
    }
    {
        sr_vec3 c = o->g.sphere.centre, to = sr_v3_sub(c, p), q, e;
        sr_real r = o->g.sphere.radius;
        if (kind == 2) {
            /* on the silhouette seen from p (nearly: e is across the view) */
            e = sr_v3_norm(sr_v3_cross(to, unit_vec(g)));
            q = sr_v3_madd(c, e, r * (SR_R(1) + tiny));
            return sr_v3_madd(p, sr_v3_sub(q, p), fu(g, 0.5, 3));
        }
        /* just inside or outside the sphere's surface */
        return sr_v3_madd(c, unit_vec(g), r * (SR_R(1) + tiny));
    }
}

/* light.c's sr_trace_to and shadow.c, one sample: 1 if lit */
static int scalar_lit(const sr_context *ctx, const sr_shadow_point *sp, sr_vec3 s, uint32_t *last)
{
    sr_vec3 d = sr_v3_sub(s, sp->p);
    sr_real dist = sr_v3_len(d);
    sr_ray r;
    if (!(dist > SR_SHADOW_TMIN * 2))
        return 1;
    sr_ray_init(&r, sp->p, sr_v3_div(d, dist));
    return !sr_shadow_blocked(sp, ctx, &r, s, dist, last);
}

static void test_lanes_match_scalar_rays(void **state)
{
    sr_test_rng g = { 77u };
    int scenes, lit = 0, dark = 0, tested = 0;
    (void)state;
    for (scenes = 0; scenes < 300; scenes++) {
        sr_context *ctx = random_scene(&g, 0);
        int pts;
        for (pts = 0; pts < 20; pts++) {
            sr_shadow_self self;
            sr_shadow_point sp;
            int k = (int)(sr_test_next(&g) % (uint64_t)(ctx->nobjects + 1)) - 1, batch;
            sr_vec3 p = shading_point(&g, ctx, k, &self);
            sr_lane_casters lc;
            sr_shadow_point_init(&sp, ctx, p, k >= 0 ? &self : NULL);
            assert_true(sr_shadow_lanes_ok(&sp, ctx));
            sr_shadow_lanes_casters(&sp, ctx, NULL, &lc);
            assert_int_equal(lc.n, sp.n);
            for (batch = 0; batch < 16; batch++) {
                sr_vec3 s[4];
                sr_v3x4 sl;
                uint32_t last_l = (uint32_t)(sr_test_next(&g) % (uint64_t)(ctx->nobjects + 1)), last_s = 0;
                uint64_t hits = 0;
                unsigned valid = 1u + (unsigned)(sr_test_next(&g) % 15u), got;
                int i;
                for (i = 0; i < 4; i++) {
                    s[i] = hard_sample(&g, ctx, p);
                    sl.x[i] = s[i].x;
                    sl.y[i] = s[i].y;
                    sl.z[i] = s[i].z;
                }
                got = sr_shadow_lanes(&sp, ctx, &lc, &sl, valid, &last_l, &hits);
                assert_true((got & ~valid) == 0);
                for (i = 0; i < 4; i++) {
                    int want;
                    if (!(valid & (1u << i)))
                        continue;
                    want = scalar_lit(ctx, &sp, s[i], &last_s);
                    if (want != (int)((got >> i) & 1u))
                        fail_msg("scene %d point %d: lane %d says %s, the scalar path %s", scenes, pts, i,
                                 (got >> i) & 1u ? "lit" : "blocked", want ? "lit" : "blocked");
                    tested++;
                    lit += want;
                    dark += !want;
                }
            }
        }
    }
    /* the cases really went both ways */
    assert_true(tested > 50000);
    assert_true(lit > tested / 20);
    assert_true(dark > tested / 20);
}

/* Culling (sr_shadow_lanes_casters): a pyramid from p over a random
 * parallelogram, spheres and planes placed just outside, on or just inside
 * its faces, samples anywhere in the parallelogram: the lanes with the
 * culled table answer as the scalar path with every caster. */
static void test_culled_casters_match_scalar(void **state)
{
    sr_test_rng g = { 4242u };
    int trial, tested = 0, dark = 0, dropped = 0, kept = 0;
    (void)state;
    for (trial = 0; trial < 3000; trial++) {
        double P[3] = { sr_test_uniform(&g, -3, 3), sr_test_uniform(&g, -1, 2), sr_test_uniform(&g, -3, 3) };
        double C[4][3], a1[3], a2[3], o[3];
        size_t n = 0;
        int i, j, f;
        sr_context *ctx;
        sr_shadow_point sp;
        sr_lane_casters lc;
        sr_vec3 corner[4];
        for (j = 0; j < 3; j++) {
            o[j] = j == 1 ? sr_test_uniform(&g, 3, 10) : sr_test_uniform(&g, -4, 4);
            a1[j] = sr_test_uniform(&g, -3, 3);
            a2[j] = sr_test_uniform(&g, -3, 3);
        }
        for (j = 0; j < 3; j++) {
            C[0][j] = o[j];
            C[1][j] = o[j] + a1[j];
            C[2][j] = o[j] + a1[j] + a2[j];
            C[3][j] = o[j] + a2[j];
        }
        n += (size_t)snprintf(scene + n, sizeof scene - n, "light_source { <0, 10, 0> color rgb 1 }\n");
        for (i = 0; i < 6; i++) {
            /* a point on a side face (p, corner f, corner f+1) or the base,
             * pushed out along the face's normal by r (1 + e), e small */
            double w1 = sr_test_uniform(&g, 0, 1), w2 = sr_test_uniform(&g, 0, 1 - w1), q[3], nn[3], ea[3], eb[3];
            double r = sr_test_uniform(&g, 0.05, 1.5), len, e = sr_test_uniform(&g, -0.05, 0.6), side = 0;
            f = (int)(sr_test_next(&g) % 5u);
            for (j = 0; j < 3; j++) {
                if (f < 4) {
                    ea[j] = C[f][j] - P[j];
                    eb[j] = C[(f + 1) & 3][j] - P[j];
                    q[j] = P[j] + w1 * ea[j] + w2 * eb[j];
                } else {
                    ea[j] = a1[j];
                    eb[j] = a2[j];
                    q[j] = o[j] + w1 * a1[j] + w2 * a2[j];
                }
            }
            nn[0] = ea[1] * eb[2] - ea[2] * eb[1];
            nn[1] = ea[2] * eb[0] - ea[0] * eb[2];
            nn[2] = ea[0] * eb[1] - ea[1] * eb[0];
            len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            if (!(len > 1e-6))
                continue;
            for (j = 0; j < 3; j++) {   /* outward: away from the pyramid's centre */
                double mid = (P[j] + C[0][j] + C[1][j] + C[2][j] + C[3][j]) / 5;
                side += nn[j] * (q[j] - mid);
            }
            for (j = 0; j < 3; j++)
                q[j] += (side < 0 ? -1 : 1) * nn[j] / len * r * (1 + e);
            n += (size_t)snprintf(scene + n, sizeof scene - n, "sphere { <%.7f, %.7f, %.7f>, %.7f }\n", q[0], q[1],
                                  q[2], r);
        }
        if (sr_test_next(&g) & 1u)
            n += (size_t)snprintf(scene + n, sizeof scene - n, "plane { y, %.7f }\n",
                                  sr_test_uniform(&g, -2, 3));
        ctx = sr_test_ctx(&blk, scene, 8, 8);
        if (ctx->nobjects == 0)
            continue;
        for (i = 0; i < 4; i++)
            corner[i] = sr_v3((float)C[i][0], (float)C[i][1], (float)C[i][2]);
        sr_shadow_point_init(&sp, ctx, sr_v3((float)P[0], (float)P[1], (float)P[2]), NULL);
        sr_shadow_lanes_casters(&sp, ctx, corner, &lc);
        dropped += sp.n - lc.n;
        kept += lc.n;
        for (i = 0; i < 64; i++) {
            sr_v3x4 sl;
            sr_vec3 s4[4];
            uint32_t last_l = 0, last_s = 0;
            uint64_t hits = 0;
            unsigned got;
            int k;
            for (k = 0; k < 4; k++) {
                float u = fu(&g, 0, 1), v = fu(&g, 0, 1);
                if (k == 0)
                    u = (float)(sr_test_next(&g) & 1u);     /* the edges too */
                s4[k] = sr_v3_add(corner[0], sr_v3_add(sr_v3_scale(sr_v3_sub(corner[1], corner[0]), u),
                                                       sr_v3_scale(sr_v3_sub(corner[3], corner[0]), v)));
                sl.x[k] = s4[k].x;
                sl.y[k] = s4[k].y;
                sl.z[k] = s4[k].z;
            }
            got = sr_shadow_lanes(&sp, ctx, &lc, &sl, 15u, &last_l, &hits);
            for (k = 0; k < 4; k++) {
                int want = scalar_lit(ctx, &sp, s4[k], &last_s);
                if (want != (int)((got >> k) & 1u))
                    fail_msg("trial %d sample %d: culled lanes say %s, the scalar path %s", trial, i,
                             (got >> k) & 1u ? "lit" : "blocked", want ? "lit" : "blocked");
                tested++;
                dark += !want;
            }
        }
    }
    print_message("culling: %d casters dropped, %d kept, %d of %d rays blocked\n", dropped, kept, dark, tested);
    assert_true(dropped > 1000);     /* culling happened */
    assert_true(kept > 1000);        /* and kept the near casters */
    assert_true(dark > tested / 50); /* and they did block */
}

static void test_lanes_refuse_boxes(void **state)
{
    sr_test_rng g = { 5u };
    sr_context *ctx = random_scene(&g, 1);
    sr_shadow_point sp;
    (void)state;
    sr_shadow_point_init(&sp, ctx, sr_v3(0, 0, 0), NULL);
    assert_false(sr_shadow_lanes_ok(&sp, ctx));
}

/* A whole grid: sr_light_visibility (four samples at a time) against the
 * scalar loop over the same sample points and POV-Ray's weights, on grid
 * widths that are and are not multiples of four, and on both sides of the
 * size from which the casters are culled (8 rows of four lanes: 7x4 is
 * traced unculled, 8x4 culled). */
static void test_grid_lanes_sum_the_scalar_weights(void **state)
{
    static const int sizes[][2] = { { 1, 2 }, { 2, 3 }, { 3, 5 }, { 4, 4 }, { 5, 6 }, { 7, 7 }, { 16, 16 }, { 9, 17 },
                                    { 7, 4 }, { 8, 4 } };
    sr_test_rng g = { 1234u };
    size_t si;
    int partial = 0;
    (void)state;
    for (si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
        int trial;
        for (trial = 0; trial < 40; trial++) {
            size_t n = 0;
            int i, u, v;
            sr_context *ctx;
            const sr_light *l;
            n += (size_t)snprintf(scene + n, sizeof scene - n,
                                  "light_source { <0, 10, 0> color rgb 1 area_light <6, 0, 0>, <0, 0, 6>, %d, %d }\n",
                                  sizes[si][0], sizes[si][1]);
            for (i = 0; i < 5; i++)
                n += (size_t)snprintf(scene + n, sizeof scene - n, "sphere { <%.6f, %.6f, %.6f>, %.6f }\n",
                                      sr_test_uniform(&g, -3, 3), sr_test_uniform(&g, 1, 8),
                                      sr_test_uniform(&g, -3, 3), sr_test_uniform(&g, 0.1, 1));
            ctx = sr_test_ctx(&blk, scene, 8, 8);
            l = &ctx->lights[0];
            for (i = 0; i < 10; i++) {
                sr_vec3 p = sr_v3(fu(&g, -4, 4), 0, fu(&g, -4, 4));
                sr_worker w;
                sr_sample_key key = { 0, 0, 0, 0 };
                sr_shadow_point sp;
                uint32_t sum = 0, last = 0;
                sr_real got;
                sr_worker_init(&w);
                got = sr_light_visibility(ctx, &w, 0, p, NULL, &key);
                sr_shadow_point_init(&sp, ctx, p, NULL);
                for (u = 0; u < l->n1; u++) {
                    uint32_t row = 0;
                    for (v = 0; v < l->n2; v++) {
                        sr_vec3 s = sr_v3_add(l->grid_origin, sr_v3_add(sr_v3_scale(l->step1, sr_from_int(u)),
                                                                        sr_v3_scale(l->step2, sr_from_int(v))));
                        if (scalar_lit(ctx, &sp, s, &last))
                            row += l->wv[v];
                    }
                    sum += row * l->wu[u];
                }
                assert_true(got == sr_from_q30(sum));
                assert_int_equal(w.stats.shadow_rays, (uint64_t)(l->n1 * l->n2));
                partial += got > 0 && got < 1;
            }
        }
    }
    assert_true(partial > 100);      /* penumbrae, not only lit or dark points */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lanes_match_scalar_rays),
        cmocka_unit_test(test_culled_casters_match_scalar),
        cmocka_unit_test(test_lanes_refuse_boxes),
        cmocka_unit_test(test_grid_lanes_sum_the_scalar_weights),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#else

int main(void)
{
    printf("test_shadow_lanes: this target has no lanes (SR_LANES 0): the scalar path is the only one\n");
    return 0;
}

#endif
