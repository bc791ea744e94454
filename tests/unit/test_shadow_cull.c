/* test_shadow_cull.c - src/shadow_cull.c: the scalar area-light grid's
 * culling (float here, fixed point in test_shadow_cull_fx) answers as the
 * plain scalar loop does, ray for ray.
 *
 * Random scenes: a plane, spheres placed at random and spheres pushed
 * against a shadow ray's line by r (1 + e), e in [-0.3, 0.3] (so tiles cut
 * silhouettes and sit just inside or outside them; half within 1 %), an
 * area light of a random size, tilt and grid (4..20 a side). Shading points on the plane,
 * on a sphere (outside or inside, its own object set) or in space. For
 * random tiles of the grid, sr_shadow_cull's verdict is checked against
 * every sample of the tile (all lit, all blocked, or each sample over the
 * casters kept as over all of them); for the whole grid,
 * sr_shadow_cull_grid's sum is the scalar loop's. Each verdict must occur,
 * so the shortcuts are exercised, not only the fallback.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <math.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "light.h"
#include "shadow_cull.h"

static sr_test_block blk;
static char scene[16 * 1024];

static sr_real rl(double x)
{
#if SR_FIXED
    return (sr_real)llround(x * 65536.0);
#else
    return (sr_real)x;
#endif
}

static sr_vec3 rv(double x, double y, double z) { return sr_v3(rl(x), rl(y), rl(z)); }

/* light.c's sr_trace_to and sr_shadow_blocked over all casters: 1 if lit */
static int scalar_lit(const sr_context *ctx, const sr_shadow_point *sp, sr_vec3 s, uint32_t *last)
{
    sr_vec3 d = sr_v3_sub(s, sp->p);
    sr_real dist = sr_v3_len(d);
    sr_ray r;
    if (!(dist > SR_SHADOW_TMIN * 2))
        return 1;
    r.o = sp->p;
    r.d = sr_v3_div(d, dist);
    if (ctx->needs_inv_d)
        sr_ray_init(&r, r.o, r.d);
    return !sr_shadow_blocked(sp, ctx, &r, s, dist, last);
}

/* the same over the casters of set */
static int subset_lit(const sr_context *ctx, const sr_shadow_point *sp, const sr_cull_set *set, sr_vec3 s,
                      uint32_t *last)
{
    sr_vec3 d = sr_v3_sub(s, sp->p);
    sr_real dist = sr_v3_len(d);
    sr_ray r;
    if (!(dist > SR_SHADOW_TMIN * 2))
        return 1;
    r.o = sp->p;
    r.d = sr_v3_div(d, dist);
    if (ctx->needs_inv_d)
        sr_ray_init(&r, r.o, r.d);
    return !sr_shadow_blocked_some(sp, ctx, &r, s, dist, last, set->idx, set->n);
}

static sr_vec3 sample_at(const sr_light *l, int u, int v)
{
    return sr_v3_add(l->grid_origin, sr_v3_add(sr_v3_scale(l->step1, sr_from_int(u)),
                                               sr_v3_scale(l->step2, sr_from_int(v))));
}

static sr_context *random_scene(sr_test_rng *g)
{
    size_t n = 0;
    double L[3] = { sr_test_uniform(g, -6, 6), sr_test_uniform(g, 5, 12), sr_test_uniform(g, -6, 6) };
    double size = sr_test_uniform(g, 0.5, 6), tilt = sr_test_uniform(g, -0.4, 0.4);
    int n1 = 4 + (int)(sr_test_next(g) % 17u), n2 = 4 + (int)(sr_test_next(g) % 17u), i, ns;
    n += (size_t)snprintf(scene + n, sizeof scene - n,
                          "light_source { <%.6f, %.6f, %.6f> color rgb 1 area_light <%.6f, %.6f, 0>, "
                          "<0, %.6f, %.6f>, %d, %d }\n",
                          L[0], L[1], L[2], size, size * tilt, -size * tilt, size, n1, n2);
    n += (size_t)snprintf(scene + n, sizeof scene - n, "plane { y, 0 }\n");
    ns = 1 + (int)(sr_test_next(g) % 5u);
    for (i = 0; i < ns; i++) {
        double r = sr_test_uniform(g, 0.1, 1.5), C[3];
        if (sr_test_next(g) & 1u) {
            C[0] = sr_test_uniform(g, -4, 4);
            C[1] = sr_test_uniform(g, 0, 4);
            C[2] = sr_test_uniform(g, -4, 4);
        } else {
            /* against the line from a ground point toward a light sample:
             * its distance r (1 + e) */
            double P[3] = { sr_test_uniform(g, -4, 4), 0, sr_test_uniform(g, -4, 4) };
            double S[3] = { L[0] + sr_test_uniform(g, -size / 2, size / 2), L[1],
                            L[2] + sr_test_uniform(g, -size / 2, size / 2) };
            double t = sr_test_uniform(g, 0.2, 0.7), d[3], w[3] = { 0, 0, 1 };
            double e = sr_test_uniform(g, -0.3, 0.3) / (sr_test_next(g) & 1u ? 1 : 30);
            double x[3], len;
            int j;
            for (j = 0; j < 3; j++)
                d[j] = S[j] - P[j];
            x[0] = d[1] * w[2] - d[2] * w[1];
            x[1] = d[2] * w[0] - d[0] * w[2];
            x[2] = d[0] * w[1] - d[1] * w[0];
            len = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
            for (j = 0; j < 3; j++)
                C[j] = P[j] + t * d[j] + x[j] / len * r * (1 + e);
        }
        n += (size_t)snprintf(scene + n, sizeof scene - n, "sphere { <%.6f, %.6f, %.6f>, %.6f }\n", C[0], C[1],
                              C[2], r);
    }
    assert_true(n < sizeof scene);
    return sr_test_ctx(&blk, scene, 8, 8);
}

/* a shading point: on the plane, on a sphere (seen from outside or
 * inside) or in space */
static sr_vec3 shading_point(sr_test_rng *g, const sr_context *ctx, sr_shadow_self *self, int *has_self)
{
    int k = (int)(sr_test_next(g) % (uint64_t)(ctx->nobjects + 1)) - 1;
    const sr_object *o;
    *has_self = 0;
    if (k < 0)
        return rv(sr_test_uniform(g, -5, 5), sr_test_uniform(g, 0.1, 5), sr_test_uniform(g, -5, 5));
    o = &ctx->objects[k];
    *has_self = 1;
    self->obj = k;
    self->inside = 0;
    if (o->type == SR_OBJ_PLANE) {
        self->n = o->g.plane.normal;
        return rv(sr_test_uniform(g, -5, 5), 0, sr_test_uniform(g, -5, 5));
    }
    {
        double a = sr_test_uniform(g, 0, 2 * SR_TEST_PI), z = sr_test_uniform(g, -1, 1), h = sqrt(1 - z * z);
        sr_vec3 nrm = rv(h * cos(a), z, h * sin(a));
        self->inside = (sr_test_next(g) % 8u) == 0;
        self->n = self->inside ? sr_v3_neg(nrm) : nrm;
        return sr_v3_madd(o->g.sphere.centre, nrm, o->g.sphere.radius);
    }
}

static void test_cull_matches_scalar(void **state)
{
    sr_test_rng g = { 2026u };
    int trial, verdicts[4] = { 0, 0, 0, 0 }, grids = 0, partial = 0;
    long rays = 0;
    (void)state;
    for (trial = 0; trial < 1200; trial++) {
        sr_context *ctx = random_scene(&g);
        const sr_light *l = &ctx->lights[0];
        int pts;
        assert_true(l->area && l->plain_grid);
        for (pts = 0; pts < 12; pts++) {
            sr_shadow_self self;
            sr_shadow_point sp;
            sr_cull_set all, set;
            int has_self, tiles, i, u, v;
            uint32_t want = 0, got, last_s = 0, last_c = 0;
            uint64_t nrays = 0, hits = 0;
            sr_vec3 p = shading_point(&g, ctx, &self, &has_self);
            sr_shadow_point_init(&sp, ctx, p, has_self ? &self : NULL);
            all.n = sp.n;
            for (i = 0; i < sp.n; i++)
                all.idx[i] = (uint8_t)i;
            /* random tiles: the verdict holds for each of their samples */
            for (tiles = 0; tiles < 6; tiles++) {
                int u0 = (int)(sr_test_next(&g) % (uint64_t)l->n1), v0 = (int)(sr_test_next(&g) % (uint64_t)l->n2);
                int u1 = u0 + (int)(sr_test_next(&g) % (uint64_t)(l->n1 - u0));
                int v1 = v0 + (int)(sr_test_next(&g) % (uint64_t)(l->n2 - v0));
                sr_vec3 corner[4];
                sr_cull_verdict k;
                if (tiles == 0) {
                    u0 = v0 = 0;
                    u1 = l->n1 - 1;
                    v1 = l->n2 - 1;
                }
                corner[0] = sample_at(l, u0, v0);
                corner[1] = sample_at(l, u1, v0);
                corner[2] = sample_at(l, u1, v1);
                corner[3] = sample_at(l, u0, v1);
                k = sr_shadow_cull(&sp, ctx, corner, &all, &set);
                verdicts[k]++;
                for (u = u0; u <= u1; u++)
                    for (v = v0; v <= v1; v++) {
                        sr_vec3 s = sample_at(l, u, v);
                        int lit = scalar_lit(ctx, &sp, s, &last_s);
                        rays++;
                        if ((k == SR_CULL_ALL_LIT && !lit) || ((k == SR_CULL_ALL_DARK || k == SR_CULL_ALL_BLOCKED) && lit) ||
                            (k == SR_CULL_TRACE && subset_lit(ctx, &sp, &set, s, &last_c) != lit))
                            fail_msg("trial %d point %d tile [%d,%d]x[%d,%d] verdict %d: sample (%d,%d) is %s\n%s",
                                     trial, pts, u0, u1, v0, v1, (int)k, u, v, lit ? "lit" : "blocked", scene);
                    }
            }
            /* the whole grid: the scalar loop's sum */
            for (u = 0; u < l->n1; u++) {
                uint32_t row = 0;
                for (v = 0; v < l->n2; v++)
                    if (scalar_lit(ctx, &sp, sample_at(l, u, v), &last_s))
                        row += l->wv[v];
                want += row * l->wu[u];
            }
            got = sr_shadow_cull_grid(&sp, ctx, l, &last_c, &nrays, &hits);
            if (got != want)
                fail_msg("trial %d point %d: culled grid sums %u, the scalar loop %u\n%s", trial, pts, got, want, scene);
            assert_true(nrays == (uint64_t)l->n1 * (uint64_t)l->n2);
            grids++;
            partial += want != 0 && want != (1u << 30);
        }
    }
    print_message("verdicts: trace %d, lit %d, dark %d, blocked %d; %ld rays checked; %d of %d grids partly lit\n",
                  verdicts[0], verdicts[1], verdicts[2], verdicts[3], rays, partial, grids);
    /* every verdict happened often enough to have been tested */
    assert_true(verdicts[SR_CULL_TRACE] > 500);
    assert_true(verdicts[SR_CULL_ALL_LIT] > 500);
    assert_true(verdicts[SR_CULL_ALL_DARK] > 100);
    assert_true(verdicts[SR_CULL_ALL_BLOCKED] > 100);
    assert_true(partial > grids / 20);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cull_matches_scalar),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
