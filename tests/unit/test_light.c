/* test_light.c - src/light.c: shadow rays toward point lights and area-light
 * grids (sample positions, counts, POV-Ray's weights, adaptive corners,
 * circular, orient, jitter), the shadow-ray tolerances, and the light terms
 * end to end (an unoccluded area light renders as a point light).
 *
 * POV-Ray 3.7, measured (tests/parity/POVRAY-FACTS.md, "Area lights"):
 * sample (u, v) sits at centre + axis1 (u/(n1-1) - 1/2) + axis2 (v/(n2-1) - 1/2); without
 * `adaptive` every sample is traced and averaged by recursive quadrants
 * (uniform for n = 2^k, [1 2 1; 2 4 2; 1 2 1]/16 for 3x3); `adaptive N`
 * traces the 4 corners of a region, each grid point at most once, and
 * splits while the level is below N or adjacent corners differ by more than
 * 0.1 in |dR|+|dG|+|dB|. scanray's shadow-ray occluder counts when
 * 1e-4 < t < distance - 1e-4 (src/geom.h; POVRAY-FACTS.md, "Shadow rays"),
 * and the object the point lies on blocks exactly when the ray heads into it and the sample lies outside it.
 *
 * Every scene here has its light centre at (0,10,0) over the shading point
 * at the origin, axes 4x and 4z unless said otherwise; an occluder for one
 * grid sample is a small sphere halfway along that sample's shadow ray.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "light.h"
#include "sample.h"

static sr_test_block blk;
static char scene[64 * 1024];
static size_t scene_len;

static void scene_reset(void)
{
    scene_len = 0;
    scene[0] = '\0';
}

static void scene_add(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    scene_len += (size_t)vsnprintf(scene + scene_len, sizeof scene - scene_len, fmt, ap);
    va_end(ap);
    assert_true(scene_len < sizeof scene);
}

/* The standard area light: n1 x n2 over 4x, 4z at (0,10,0), plus items. */
static void add_area_light(int n1, int n2, const char *items)
{
    scene_add("light_source { <0,10,0> color rgb 1 area_light <4,0,0>, <0,0,4>, %d, %d %s }\n", n1, n2, items);
}

/* A sphere halfway from the origin to grid sample (u, v) of that light,
 * an eighth of the sample spacing in radius: it blocks that sample's ray
 * and no other. */
static void block_sample(int n1, int n2, int u, int v)
{
    double x = n1 > 1 ? 4.0 * ((double)u / (n1 - 1) - 0.5) : 0;
    double z = n2 > 1 ? 4.0 * ((double)v / (n2 - 1) - 0.5) : 0;
    double sp1 = n1 > 1 ? 4.0 / (n1 - 1) : 4, sp2 = n2 > 1 ? 4.0 / (n2 - 1) : 4;
    double rad = (sp1 < sp2 ? sp1 : sp2) / 8;
    scene_add("sphere { <%.9g, 5, %.9g>, %.9g }\n", x / 2, z / 2, rad);
}

static sr_context *scene_ctx(void)
{
    return sr_test_ctx(&blk, scene, 8, 8);
}

/* Visibility of light 0 from p with a fresh worker; *rays = shadow rays cast. */
static sr_real vis_at(const sr_context *ctx, sr_vec3 p, uint64_t *rays)
{
    sr_worker w;
    sr_sample_key key = { 0, 0, 0, 0 };
    sr_real v;
    sr_worker_init(&w);
    v = sr_light_visibility(ctx, &w, 0, p, NULL, &key);
    if (rays)
        *rays = w.stats.shadow_rays;
    return v;
}

static sr_real vis(const sr_context *ctx, uint64_t *rays)
{
    return vis_at(ctx, sr_v3(0, 0, 0), rays);
}

#define ASSERT_VIS(ctx, want, want_rays)                                                   \
    do {                                                                                   \
        uint64_t rays_;                                                                    \
        sr_real v_ = vis((ctx), &rays_);                                                   \
        SR_ASSERT_NEAR(v_, (want), 0);                                                     \
        assert_int_equal(rays_, (want_rays));                                              \
    } while (0)

/* ---- full grids ---------------------------------------------------------- */

static void test_unoccluded_grid_is_fully_lit(void **state)
{
    static const int sizes[][2] = { { 2, 2 }, { 3, 3 }, { 4, 4 }, { 5, 5 }, { 2, 3 }, { 3, 7 },
                                    { 1, 4 }, { 6, 5 }, { 16, 16 }, { 17, 17 }, { 65, 33 } };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        int n1 = sizes[i][0], n2 = sizes[i][1];
        sr_context *ctx;
        sr_plan plan;
        scene_reset();
        add_area_light(n1, n2, "");
        ctx = scene_ctx();
        /* exactly 1 (the weights sum to one), one ray per grid point */
        ASSERT_VIS(ctx, 1, (uint64_t)(n1 * n2));
        sr_get_plan(ctx, &plan);
        assert_int_equal(plan.area_lights, 1);
        assert_int_equal(plan.lights, 1);
    }
}

static void test_point_and_1x1_lights_cast_one_ray(void **state)
{
    sr_context *ctx;
    sr_plan plan;
    (void)state;
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    ctx = scene_ctx();
    ASSERT_VIS(ctx, 1, 1);
    /* a 1x1 area light is a point light at its centre */
    scene_reset();
    add_area_light(1, 1, "");
    ctx = scene_ctx();
    ASSERT_VIS(ctx, 1, 1);
    sr_get_plan(ctx, &plan);
    assert_int_equal(plan.area_lights, 0);
    /* ... and is blocked by an occluder at the centre */
    block_sample(1, 1, 0, 0);
    ctx = scene_ctx();
    ASSERT_VIS(ctx, 0, 1);
    /* a zero-size area light likewise */
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 area_light <0,0,0>, <0,0,0>, 4, 4 }\n");
    ctx = scene_ctx();
    ASSERT_VIS(ctx, 1, 1);
}

static void test_grid_sample_positions(void **state)
{
    int n1 = 3, n2 = 4, u, v;
    (void)state;
    /* each grid point, blocked alone, removes exactly its own weight: the
     * samples sit where the edges-included formula puts them */
    for (u = 0; u < n1; u++)
        for (v = 0; v < n2; v++) {
            /* per-axis weights: n = 3 -> [1 2 1]/4, n = 4 (2^2) -> uniform */
            double wu = (u == 1 ? 2.0 : 1.0) / 4, wv = 1.0 / 4;
            scene_reset();
            add_area_light(n1, n2, "");
            block_sample(n1, n2, u, v);
            ASSERT_VIS(scene_ctx(), 1 - wu * wv, (uint64_t)(n1 * n2));
        }
}

/* 3x3: POV-Ray's quadrant recursion weighs [1 2 1; 2 4 2; 1 2 1]/16. */
static void test_3x3_weights(void **state)
{
    (void)state;
    scene_reset();
    add_area_light(3, 3, "");
    block_sample(3, 3, 0, 0);               /* a corner */
    ASSERT_VIS(scene_ctx(), 1 - 1.0 / 16, 9);
    scene_reset();
    add_area_light(3, 3, "");
    block_sample(3, 3, 1, 1);               /* the centre */
    ASSERT_VIS(scene_ctx(), 1 - 4.0 / 16, 9);
    scene_reset();
    add_area_light(3, 3, "");
    block_sample(3, 3, 1, 0);               /* an edge's middle */
    ASSERT_VIS(scene_ctx(), 1 - 2.0 / 16, 9);
    scene_reset();
    add_area_light(3, 3, "");
    block_sample(3, 3, 0, 0);
    block_sample(3, 3, 2, 2);
    block_sample(3, 3, 1, 1);
    ASSERT_VIS(scene_ctx(), 1 - 6.0 / 16, 9);
}

/* Powers of two: every sample weighs the same, 1/(n1 n2). */
static void test_power_of_two_grids_are_uniform(void **state)
{
    int u, v;
    (void)state;
    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) {
            scene_reset();
            add_area_light(4, 4, "");
            block_sample(4, 4, u, v);
            ASSERT_VIS(scene_ctx(), 1 - 1.0 / 16, 16);
        }
    scene_reset();
    add_area_light(2, 2, "");
    block_sample(2, 2, 1, 0);
    ASSERT_VIS(scene_ctx(), 0.75, 4);
    scene_reset();
    add_area_light(8, 2, "");
    block_sample(8, 2, 5, 1);
    block_sample(8, 2, 2, 0);
    ASSERT_VIS(scene_ctx(), 1 - 2.0 / 16, 16);
}

/* 5x5: splitting [0,4] at 2 gives [0,2] and [2,4] (the middle line shared),
 * then unit intervals: per-axis weights [1 2 2 2 1]/8. */
static void test_5x5_weights(void **state)
{
    static const struct { int u, v; double w; } cases[] = {
        { 0, 0, 1.0 / 64 }, { 1, 1, 4.0 / 64 }, { 2, 0, 2.0 / 64 }, { 2, 2, 4.0 / 64 }, { 4, 3, 2.0 / 64 },
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        scene_reset();
        add_area_light(5, 5, "");
        block_sample(5, 5, cases[i].u, cases[i].v);
        ASSERT_VIS(scene_ctx(), 1 - cases[i].w, 25);
    }
}

static void test_half_blocked_and_umbra(void **state)
{
    (void)state;
    /* 4x4: the columns u = 0, 1 (x = -2, -2/3) cross y = 5 at x = -1, -1/3;
     * a slab over x in [-3, 0] there blocks exactly half of the grid */
    scene_reset();
    add_area_light(4, 4, "");
    scene_add("box { <-3, 4.9, -3>, <0, 5.1, 3> }\n");
    ASSERT_VIS(scene_ctx(), 0.5, 16);
    /* the whole light behind a big box: umbra */
    scene_reset();
    add_area_light(4, 4, "");
    scene_add("box { <-10, 4, -10>, <10, 6, 10> }\n");
    ASSERT_VIS(scene_ctx(), 0, 16);
    /* no_shadow objects do not occlude */
    scene_reset();
    add_area_light(4, 4, "");
    scene_add("box { <-10, 4, -10>, <10, 6, 10> no_shadow }\n");
    ASSERT_VIS(scene_ctx(), 1, 16);
}

/* ---- adaptive ------------------------------------------------------------ */

static void test_adaptive_0_traces_four_corners(void **state)
{
    static const int sizes[] = { 3, 5, 9, 17, 33 };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        int n = sizes[i];
        scene_reset();
        add_area_light(n, n, "adaptive 0");
        ASSERT_VIS(scene_ctx(), 1, 4);                 /* fully lit: 4 rays */
        scene_add("box { <-10, 4, -10>, <10, 6, 10> }\n");
        ASSERT_VIS(scene_ctx(), 0, 4);                 /* umbra: 4 rays */
    }
}

static void test_adaptive_levels(void **state)
{
    (void)state;
    /* adaptive 1 on 5x5: the corners, then one split into quadrants whose
     * corners are the 3x3 lattice {0,2,4}^2: 9 distinct points */
    scene_reset();
    add_area_light(5, 5, "adaptive 1");
    ASSERT_VIS(scene_ctx(), 1, 9);
    /* adaptive 2 on 5x5: down to unit cells, every point once: 25 */
    scene_reset();
    add_area_light(5, 5, "adaptive 2");
    ASSERT_VIS(scene_ctx(), 1, 25);
    /* adaptive 2 on 9x9: the lattice {0,2,4,6,8}^2: 25 */
    scene_reset();
    add_area_light(9, 9, "adaptive 2");
    ASSERT_VIS(scene_ctx(), 1, 25);
}

/* Where corners differ the region splits; shared corners are traced once
 * (without the memo 3x3 would take 4 + 4*4 = 20 rays). The result equals
 * the full grid's here: 15/16. */
static void test_adaptive_subdivides_once_per_point(void **state)
{
    (void)state;
    scene_reset();
    add_area_light(3, 3, "adaptive 0");
    block_sample(3, 3, 0, 0);
    ASSERT_VIS(scene_ctx(), 1 - 1.0 / 16, 9);
    /* 5x5 with a corner blocked: level 0 corners (4), the quadrant lattice
     * {0,2,4}^2 (5 more), then only the quadrant [0,2]^2 splits, adding
     * (1,0), (0,1), (1,1), (2,1), (1,2): 14 rays. Its value: the three
     * unsplit quadrants are lit (3/4); the split one has four unit cells,
     * one with a dark corner: (3/4 + 3)/4 / 4 */
    scene_reset();
    add_area_light(5, 5, "adaptive 0");
    block_sample(5, 5, 0, 0);
    ASSERT_VIS(scene_ctx(), 0.75 + (0.75 + 3) / 16, 14);
}

/* A sample-sized occluder between the corners is missed by adaptive 0:
 * POV-Ray's documented trade-off. */
static void test_adaptive_misses_small_occluders(void **state)
{
    (void)state;
    scene_reset();
    add_area_light(5, 5, "adaptive 0");
    block_sample(5, 5, 2, 2);
    ASSERT_VIS(scene_ctx(), 1, 4);
    /* the full grid sees it */
    scene_reset();
    add_area_light(5, 5, "");
    block_sample(5, 5, 2, 2);
    ASSERT_VIS(scene_ctx(), 1 - 4.0 / 64, 25);
}

/* A dim light (|R|+|G|+|B| <= 0.1): corners that differ do not matter, the
 * region is the mean of its four corners. */
static void test_adaptive_dim_light_does_not_split(void **state)
{
    (void)state;
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 0.03 area_light <4,0,0>, <0,0,4>, 3, 3 adaptive 0 }\n");
    block_sample(3, 3, 0, 0);
    ASSERT_VIS(scene_ctx(), 0.75, 4);
    /* bright enough: it splits */
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 0.04 area_light <4,0,0>, <0,0,4>, 3, 3 adaptive 0 }\n");
    block_sample(3, 3, 0, 0);
    ASSERT_VIS(scene_ctx(), 1 - 1.0 / 16, 9);
}

/* Random occluders: never more rays than grid points, visibility in [0, 1],
 * and more rays than the same light unoccluded only where corners differ. */
static void test_adaptive_random_occluders(void **state)
{
    sr_test_rng g = { 77u };
    int k, split = 0;
    (void)state;
    for (k = 0; k < 200; k++) {
        int n = (k % 3 == 0) ? 9 : (k % 3 == 1 ? 17 : 6), j, lvl = (int)(sr_test_next(&g) % 3);
        uint64_t rays, base;
        sr_real v;
        char items[32];
        snprintf(items, sizeof items, "adaptive %d", lvl);
        scene_reset();
        add_area_light(n, n + 2, items);
        v = vis(scene_ctx(), &base);
        assert_true(v == 1);
        for (j = 0; j < 3; j++)
            scene_add("sphere { <%.6f, %.6f, %.6f>, %.6f }\n", sr_test_uniform(&g, -1.5, 1.5),
                      sr_test_uniform(&g, 3, 7), sr_test_uniform(&g, -1.5, 1.5), sr_test_uniform(&g, 0.05, 0.6));
        v = vis(scene_ctx(), &rays);
        assert_true(v >= 0 && v <= 1);
        assert_true(rays >= base && rays <= (uint64_t)(n * (n + 2)));
        if (rays > base)
            split++;
    }
    assert_true(split > 20);    /* the occluders did make regions split */
}

/* ---- circular, orient, jitter ------------------------------------------- */

/* circular maps the grid onto the disc: the square's corner (-2,10,-2)
 * moves to radius 2 at 225 degrees, (-1.414, 10, -1.414); its shadow ray
 * passes 0.41 from the sphere that blocks the square corner's ray. */
static void test_circular_moves_corners(void **state)
{
    (void)state;
    scene_reset();
    add_area_light(3, 3, "circular");
    ASSERT_VIS(scene_ctx(), 1, 9);
    block_sample(3, 3, 0, 0);
    ASSERT_VIS(scene_ctx(), 1, 9);
    /* the middle of an edge stays where it was on the square */
    scene_reset();
    add_area_light(3, 3, "circular");
    block_sample(3, 3, 1, 0);
    ASSERT_VIS(scene_ctx(), 1 - 2.0 / 16, 9);
}

/* orient turns the rectangle to face the point, keeping the axes' lengths.
 * Axes 4x and 4y seen from below: 4y points at the point, and orient turns
 * it into +-4z, so the grid has samples at z = +-2 (and without orient all
 * samples are in the plane z = 0). */
static void test_orient_faces_the_point(void **state)
{
    (void)state;
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 area_light <4,0,0>, <0,4,0>, 3, 3 circular orient }\n");
    ASSERT_VIS(scene_ctx(), 1, 9);
    scene_add("sphere { <0, 5, 1>, 0.3 }\n");             /* halfway to (0,10,2) */
    ASSERT_VIS(scene_ctx(), 1 - 2.0 / 16, 9);
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 area_light <4,0,0>, <0,4,0>, 3, 3 circular }\n");
    scene_add("sphere { <0, 5, 1>, 0.3 }\n");
    ASSERT_VIS(scene_ctx(), 1, 9);
}

/* POV-Ray's circular map (sr_square_to_circle): each point of the square
 * [-1/2, 1/2]^2 keeps its direction from the centre and moves to the
 * distance max(|a|, |b|): the square's edge lands on the circle of radius
 * 1/2, everything else inside it. Not the concentric map, which turns
 * points (compared at (0.5, 0.25), where the two differ by 4 degrees). */
static void test_circular_map_is_radial(void **state)
{
    int i, j, n = 0;
    (void)state;
    for (i = -20; i <= 20; i++)
        for (j = -20; j <= 20; j++) {
            /* a 41 x 41 grid with the 0.001 offset, and its tiny copy near
             * the centre (1e-3 of it) */
            int tiny;
            for (tiny = 0; tiny < 2; tiny++) {
                double k = tiny ? 1e-3 : 1.0;
                double a0 = k * (i / 40.0 + 0.001), b0 = k * (j / 40.0 + 0.001);
                double want_r = fmax(fabs(a0), fabs(b0)), r, cross;
                sr_real a = (sr_real)a0, b = (sr_real)b0;
                sr_square_to_circle(&a, &b);
                r = sqrt((double)a * a + (double)b * b);
                SR_ASSERT_NEAR(r, want_r, 1e-6 * k);
                assert_true(r <= 0.501 + 1e-6);      /* the +0.001 side's edge */
                /* same direction: no turn, no flip */
                cross = (double)a * b0 - (double)b * a0;
                SR_ASSERT_NEAR(cross, 0, 1e-6 * k * k);
                assert_true((double)a * a0 + (double)b * b0 > 0);
                if (!tiny && (i == -20 || j == -20) && fabs(want_r - 0.499) < 1e-9)
                    n++;     /* on the square's edge: on the circle */
            }
        }
    assert_true(n > 0);
    {
        sr_real a = SR_R(0.5), b = SR_R(0.25), c = SR_R(0.5), d = SR_R(0.25);
        sr_square_to_circle(&a, &b);
        sr_square_to_disc(&c, &d);
        SR_ASSERT_NEAR(atan2((double)b, (double)a), atan2(0.25, 0.5), 1e-6);
        assert_true(fabs(atan2((double)d, (double)c) - atan2((double)b, (double)a)) > 0.06);
    }
    {
        sr_real a = 0, b = 0;       /* the centre stays (no 0/0) */
        sr_square_to_circle(&a, &b);
        assert_true(a == 0 && b == 0);
    }
}

/* A circular 9x9 light: every traced sample is on the disc of radius 2
 * (axes 4x, 4z), the rim is reached, and no sample is where the square's
 * corner was. Occluders can only tell rays apart, so the samples are read
 * by blocking: a box just under the light over the square's corner region
 * outside the disc blocks nothing. */
static void test_circular_samples_stay_on_the_disc(void **state)
{
    (void)state;
    scene_reset();
    add_area_light(9, 9, "circular");
    /* thin plate at y = 9.9 covering x, z in [1.5, 2.1]: outside the disc of
     * radius 2 except a sliver -- the corner sample (2, 2) of the square
     * would be under it, the disc's samples at radius <= 2 are not
     * (the closest, at 45 degrees, sits at (1.41, 1.41)) */
    scene_add("box { <1.5, 9.8, 1.5>, <2.1, 9.9, 2.1> }\n");
    ASSERT_VIS(scene_ctx(), 1, 81);
    /* the same plate over the rim at 0 degrees, (2, 0): blocks samples */
    scene_reset();
    add_area_light(9, 9, "circular");
    scene_add("box { <1.9, 9.8, -0.1>, <2.1, 9.9, 0.1> }\n");
    assert_true(vis(scene_ctx(), NULL) < 1);
}

/* POV-Ray's orient frame for p seen from the light: axis1' = unit(d x z)
 * (unit(d x y) when |d.z| is within 0.01 of 1), axis2' = unit(d x axis1'),
 * both |axis1| long whatever axis2's length; d = unit(centre - p). Checked
 * for points all around the light, near the poles and on them. */
static void test_orient_frame(void **state)
{
    static const double pts[][3] = {
        { 0, 0, 0 }, { 3, 1, -2 }, { -5, 12, 7 }, { 0.5, 10, 0 }, { 0, 10, -9 }, { 0, 10, 9 },
        { 0.05, 10, 5 }, { 0.3, 10.2, 4 }, { 0.8, 9.3, -3 }, { 20, 10, 0 }, { 0, -30, 0.001 },
    };
    sr_light l;
    size_t i;
    (void)state;
    memset(&l, 0, sizeof l);
    l.pos = sr_v3(0, 10, 0);
    l.axis1 = sr_v3(3, 0, 0);
    l.axis2 = sr_v3(0, 0, 1.5);         /* unequal: only axis1's length counts */
    l.orient_len = 3;
    for (i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        sr_vec3 p = sr_v3((sr_real)pts[i][0], (sr_real)pts[i][1], (sr_real)pts[i][2]);
        sr_vec3 a1, a2;
        double dx = 0 - pts[i][0], dy = 10 - pts[i][1], dz = 0 - pts[i][2];
        double dl = sqrt(dx * dx + dy * dy + dz * dz);
        dx /= dl, dy /= dl, dz /= dl;
        sr_orient_axes(&l, p, &a1, &a2);
        SR_ASSERT_NEAR(sqrt((double)sr_v3_dot(a1, a1)), 3, 1e-5);
        SR_ASSERT_NEAR(sqrt((double)sr_v3_dot(a2, a2)), 3, 1e-5);
        SR_ASSERT_NEAR(sr_v3_dot(a1, a2), 0, 1e-5);
        SR_ASSERT_NEAR(a1.x * dx + a1.y * dy + a1.z * dz, 0, 1e-5);
        SR_ASSERT_NEAR(a2.x * dx + a2.y * dy + a2.z * dz, 0, 1e-5);
        if (fabs(fabs(dz) - 1) < 0.01) {
            /* d x y = (-dz, 0, dx) */
            SR_ASSERT_NEAR(a1.y, 0, 1e-6);
            assert_true(a1.x * -dz + a1.z * dx > 0);
        } else {
            /* d x z = (dy, -dx, 0) */
            SR_ASSERT_NEAR(a1.z, 0, 1e-6);
            assert_true(a1.x * dy - a1.y * dx > 0);
        }
        /* axis2' = d x axis1' (right-handed), not its negative */
        SR_ASSERT_NEAR(a2.x, (dy * a1.z - dz * a1.y), 1e-5);
        SR_ASSERT_NEAR(a2.y, (dz * a1.x - dx * a1.z), 1e-5);
        SR_ASSERT_NEAR(a2.z, (dx * a1.y - dy * a1.x), 1e-5);
    }
}

/* Through the parser and the grid: orient with axes 4x and 1z makes a
 * circle of radius 2 facing the point (axis1's length for both): a sample
 * sits 2 units off the centre along axis2' = d x axis1', where the 1z axis2
 * would have put none. From the origin d = +y, axis1' = y x z = +x,
 * axis2' = y x x = -z: the middle column has samples at z = -+2 (v = 0, 2).
 * The same light without orient (circular only) has them at z = -+0.5. */
static void test_orient_uses_axis1_length(void **state)
{
    (void)state;
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 area_light <4,0,0>, <0,0,1>, 3, 3 orient }\n");
    ASSERT_VIS(scene_ctx(), 1, 9);
    scene_add("sphere { <0.0005, 5, -1>, 0.3 }\n");        /* halfway to (0, 10, -2) */
    assert_true(vis(scene_ctx(), NULL) < 1);
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 area_light <4,0,0>, <0,0,1>, 3, 3 circular }\n");
    scene_add("sphere { <0.0005, 5, -1>, 0.3 }\n");
    ASSERT_VIS(scene_ctx(), 1, 9);
}

/* ---- area_illumination ---------------------------------------------------- */

typedef struct shade_probe {
    int calls;
    sr_vec3 only;       /* shade 1 at this sample position, 0 elsewhere */
    int use_only;
} shade_probe;

static sr_rgb probe_shade(void *user, sr_vec3 s)
{
    shade_probe *pr = user;
    pr->calls++;
    if (pr->use_only) {
        sr_vec3 d = sr_v3_sub(s, pr->only);
        return sr_v3_dot(d, d) < SR_R(1e-6) ? sr_rgb3(1, 1, 1) : sr_rgb3(0, 0, 0);
    }
    return sr_rgb3(s.x + 3, 1, 0);    /* positive; mean over the 4x4 square: 3 */
}

static sr_rgb illuminate(const sr_context *ctx, shade_probe *pr, uint64_t *rays)
{
    sr_worker w;
    sr_sample_key key = { 0, 0, 0, 0 };
    sr_rgb c;
    sr_worker_init(&w);
    c = sr_light_area_illuminate(ctx, &w, 0, sr_v3(0, 0, 0), NULL, &key, probe_shade, pr);
    *rays = w.stats.shadow_rays;
    return c;
}

/* POV-Ray's ComputeFullAreaDiffuseLight: the whole grid's shadow fraction
 * (its quadrant weights) times the plain mean of the per-sample shading
 * over all n1 x n2 samples -- a blocked sample's shading still counts. */
static void test_area_illumination_is_fraction_times_mean(void **state)
{
    shade_probe pr;
    uint64_t rays;
    sr_rgb c;
    (void)state;
    /* unblocked 3x3: mean of (x + 3) over the grid is 3 */
    scene_reset();
    add_area_light(3, 3, "area_illumination");
    memset(&pr, 0, sizeof pr);
    c = illuminate(scene_ctx(), &pr, &rays);
    assert_int_equal(pr.calls, 9);
    assert_int_equal(rays, 9);
    SR_ASSERT_NEAR(c.r, 3, 1e-5);
    SR_ASSERT_NEAR(c.g, 1, 1e-5);
    /* the centre sample blocked: fraction 1 - 4/16 (its quadrant weight),
     * the mean unchanged */
    block_sample(3, 3, 1, 1);
    memset(&pr, 0, sizeof pr);
    c = illuminate(scene_ctx(), &pr, &rays);
    SR_ASSERT_NEAR(c.r, 3 * 0.75, 1e-5);
    SR_ASSERT_NEAR(c.g, 0.75, 1e-5);
    /* only the blocked sample shades: it still gives 1/9 of the mean */
    memset(&pr, 0, sizeof pr);
    pr.use_only = 1;
    pr.only = sr_v3(0, 10, 0);
    c = illuminate(scene_ctx(), &pr, &rays);
    SR_ASSERT_NEAR(c.r, 0.75 / 9, 1e-5);
    /* a corner blocked on 5x5 (weight 1/64) */
    scene_reset();
    add_area_light(5, 5, "area_illumination");
    block_sample(5, 5, 0, 0);
    memset(&pr, 0, sizeof pr);
    c = illuminate(scene_ctx(), &pr, &rays);
    assert_int_equal(pr.calls, 25);
    SR_ASSERT_NEAR(c.g, 1 - 1.0 / 64, 1e-5);
    SR_ASSERT_NEAR(c.r, 3 * (1 - 1.0 / 64), 1e-4);
    /* fully blocked: nothing, and nothing shaded */
    scene_reset();
    add_area_light(3, 3, "area_illumination");
    scene_add("box { <-5, 4, -5>, <5, 5, 5> }\n");
    memset(&pr, 0, sizeof pr);
    c = illuminate(scene_ctx(), &pr, &rays);
    assert_true(c.r == 0 && c.g == 0 && c.b == 0);
    assert_int_equal(pr.calls, 0);
}

/* With adaptive the shadow fraction is adaptive's (4 corner rays when
 * nothing differs) and the shading still uses every sample. */
static void test_area_illumination_with_adaptive(void **state)
{
    shade_probe pr;
    uint64_t rays;
    sr_rgb c;
    (void)state;
    scene_reset();
    add_area_light(5, 5, "adaptive 0 area_illumination");
    memset(&pr, 0, sizeof pr);
    c = illuminate(scene_ctx(), &pr, &rays);
    assert_int_equal(rays, 4);
    assert_int_equal(pr.calls, 25);
    SR_ASSERT_NEAR(c.r, 3, 1e-5);
    /* a sample adaptive 0 never traces is blocked: the fraction stays 1 */
    block_sample(5, 5, 2, 2);
    memset(&pr, 0, sizeof pr);
    c = illuminate(scene_ctx(), &pr, &rays);
    assert_int_equal(rays, 4);
    SR_ASSERT_NEAR(c.g, 1, 1e-5);
}

static void test_jitter_is_reproducible(void **state)
{
    sr_context *ctx;
    sr_worker w;
    sr_real first[32];
    int k, distinct = 0;
    (void)state;
    scene_reset();
    add_area_light(4, 4, "jitter");
    ctx = scene_ctx();
    ASSERT_VIS(ctx, 1, 16);
    /* an occluder edge under the column u = 2 (x = 2/3; its rays cross
     * y = 5 at x = 1/3 +- 1/3 when jittered): those samples flip */
    scene_add("box { <-3, 4.9, -3>, <0.3, 5.1, 3> }\n");
    ctx = scene_ctx();
    sr_worker_init(&w);
    for (k = 0; k < 32; k++) {
        sr_sample_key key;
        key.x = (uint32_t)k;
        key.y = 3;
        key.sample = 0;
        key.level = 1;
        first[k] = sr_light_visibility(ctx, &w, 0, sr_v3(0, 0, 0), NULL, &key);
        assert_true(first[k] >= 0 && first[k] <= 1);
        if (k > 0 && first[k] != first[0])
            distinct++;
    }
    assert_int_equal(w.stats.shadow_rays, 32 * 16);
    assert_true(distinct > 0);            /* it does jitter */
    /* the same keys give the same values with a fresh worker */
    sr_worker_init(&w);
    for (k = 31; k >= 0; k--) {
        sr_sample_key key;
        key.x = (uint32_t)k;
        key.y = 3;
        key.sample = 0;
        key.level = 1;
        assert_true(sr_light_visibility(ctx, &w, 0, sr_v3(0, 0, 0), NULL, &key) == first[k]);
    }
}

/* ---- shadow-ray tolerances and the occluder cache ----------------------- */

static void test_shadow_ray_tolerances(void **state)
{
    (void)state;
    /* a thin slab entirely within 1e-4 of the point: ignored */
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    scene_add("box { <-1, 0.00002, -1>, <1, 0.00008, 1> }\n");
    ASSERT_VIS(scene_ctx(), 1, 1);
    /* just beyond 1e-4 (POV-Ray's full test would ignore it: 1e-3): it shadows */
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    scene_add("box { <-1, 0.00015, -1>, <1, 0.0002, 1> }\n");
    ASSERT_VIS(scene_ctx(), 0, 1);
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    scene_add("box { <-1, 0.0005, -1>, <1, 0.0008, 1> }\n");
    ASSERT_VIS(scene_ctx(), 0, 1);
    /* an occluder starting within 1e-4 of the light: ignored */
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    scene_add("box { <-1, 9.99995, -1>, <1, 12, 1> }\n");
    ASSERT_VIS(scene_ctx(), 1, 1);
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    scene_add("box { <-1, 9.9997, -1>, <1, 12, 1> }\n");
    ASSERT_VIS(scene_ctx(), 0, 1);
    /* beyond the light: ignored */
    scene_reset();
    scene_add("light_source { <0,10,0> color rgb 1 }\n");
    scene_add("sphere { <0, 15, 0>, 1 }\n");
    ASSERT_VIS(scene_ctx(), 1, 1);
}

/* ---- the object the point lies on (shadow.c) ------------------------------ */

/* Visibility of light 0 from p on object 0, seen from outside or inside. */
static sr_real vis_self(const sr_context *ctx, sr_vec3 p, sr_vec3 n, int inside)
{
    sr_worker w;
    sr_sample_key key = { 0, 0, 0, 0 };
    sr_shadow_self self;
    self.obj = 0;
    self.inside = inside;
    self.n = n;
    sr_worker_init(&w);
    return sr_light_visibility(ctx, &w, 0, p, &self, &key);
}

/* A unit sphere seen from outside at p = (1,0,0) (tangent plane x = 1),
 * lit by a 1x3 area light whose samples (weights 1/4, 1/2, 1/4) lie above,
 * on, inside or behind it. */
static void test_self_sphere_outside_shadows_samples_below_tangent_plane(void **state)
{
    sr_context *ctx;
    (void)state;
    /* samples (1,2,-4), (1,2,0), (1,2,4): all on the tangent plane, where the
     * ray only grazes the sphere: not blocked */
    scene_reset();
    scene_add("sphere { 0, 1 }\n");
    scene_add("light_source { <1,2,0> color rgb 1 area_light <0,0,0>, <0,0,8>, 1, 3 }\n");
    ctx = scene_ctx();
    SR_ASSERT_NEAR(vis_self(ctx, sr_v3(1, 0, 0), sr_v3(1, 0, 0), 0), SR_R(1), 0);
    scene_reset();
    scene_add("sphere { 0, 1 }\n");
    scene_add("light_source { <5,0,0> color rgb 1 area_light <0,0,0>, <-10,0,0>, 1, 3 }\n");
    ctx = scene_ctx();
    /* samples at x = 10, 5, 0: the last is inside the sphere: not blocked */
    SR_ASSERT_NEAR(vis_self(ctx, sr_v3(1, 0, 0), sr_v3(1, 0, 0), 0), SR_R(1), 0);
    scene_reset();
    scene_add("sphere { 0, 1 }\n");
    scene_add("light_source { <5,0,0> color rgb 1 area_light <0,0,0>, <-14,0,0>, 1, 3 }\n");
    ctx = scene_ctx();
    /* samples at x = 12, 5, -2: the last is behind the sphere: blocked */
    SR_ASSERT_NEAR(vis_self(ctx, sr_v3(1, 0, 0), sr_v3(1, 0, 0), 0), SR_R(0.75), 0);
    /* the same from a point off the axis, the sample row offset in y: the
     * ray toward (-2, 0.5, 0) from (0.6, 0.8, 0) heads into the sphere */
    scene_reset();
    scene_add("sphere { 0, 1 }\n");
    scene_add("light_source { <5,0.5,0> color rgb 1 area_light <0,0,0>, <-14,0,0>, 1, 3 }\n");
    ctx = scene_ctx();
    SR_ASSERT_NEAR(vis_self(ctx, sr_v3(0.6, 0.8, 0), sr_v3(0.6, 0.8, 0), 0), SR_R(0.75), 0);
}

static void test_self_plane_never_shadows(void **state)
{
    sr_context *ctx;
    (void)state;
    /* half the samples below the plane: POV-Ray lights them all */
    scene_reset();
    scene_add("plane { y, 0 }\n");
    scene_add("light_source { <0,1,0> color rgb 1 area_light <0,0,0>, <0,4,0>, 1, 3 }\n");
    ctx = scene_ctx();
    SR_ASSERT_NEAR(vis_self(ctx, sr_v3(0, 0, 0), sr_v3(0, 1, 0), 0), SR_R(1), 0);
    SR_ASSERT_NEAR(vis_self(ctx, sr_v3(3, 0, 2), sr_v3(0, 1, 0), 1), SR_R(1), 0);
}

/* Inside a sphere or a box: a light inside is never shadowed by it, a light
 * outside always is, at every scale the subset accepts. */
static void test_self_inside_sphere_and_box(void **state)
{
    static const double radii[] = { 10, 1000, 8000, 16000 };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof radii / sizeof radii[0]; i++) {
        double r = radii[i];
        sr_context *ctx;
        /* p on the sphere at 60 degrees, n pointing to the centre */
        sr_vec3 p = sr_v3(SR_R(0.6 * r), SR_R(0.8 * r), 0), n = sr_v3(SR_R(-0.6), SR_R(-0.8), 0);
        scene_reset();
        scene_add("sphere { 0, %.9g }\n", r);
        scene_add("light_source { <%.9g, %.9g, %.9g> color rgb 1 }\n", 0.3 * r, -0.2 * r, 0.1 * r);
        ctx = scene_ctx();
        SR_ASSERT_NEAR(vis_self(ctx, p, n, 1), SR_R(1), 0);
        scene_reset();
        scene_add("sphere { 0, %.9g }\n", r);
        scene_add("light_source { <%.9g, %.9g, %.9g> color rgb 1 }\n", 0.3 * r, -1.2 * r, 0.1 * r);
        ctx = scene_ctx();
        SR_ASSERT_NEAR(vis_self(ctx, p, n, 1), SR_R(0), 0);
        /* a box: p on its top face y = r, seen from below */
        p = sr_v3(SR_R(0.25 * r), SR_R(r), SR_R(-0.5 * r));
        n = sr_v3(0, SR_R(-1), 0);
        scene_reset();
        scene_add("box { -%.9g, %.9g }\n", r, r);
        scene_add("light_source { <%.9g, %.9g, %.9g> color rgb 1 }\n", -0.9 * r, -0.99 * r, 0.9 * r);
        ctx = scene_ctx();
        SR_ASSERT_NEAR(vis_self(ctx, p, n, 1), SR_R(1), 0);
        scene_reset();
        scene_add("box { -%.9g, %.9g }\n", r, r);
        scene_add("light_source { <%.9g, %.9g, %.9g> color rgb 1 }\n", -0.9 * r, -0.99 * r, 1.1 * r);
        ctx = scene_ctx();
        SR_ASSERT_NEAR(vis_self(ctx, p, n, 1), SR_R(0), 0);
    }
}

/* The last-occluder cache never changes an answer: the same points with one
 * shared worker and with a fresh worker each give the same visibility. */
static void test_occluder_cache_does_not_change_results(void **state)
{
    sr_test_rng g = { 31u };
    sr_context *ctx;
    sr_worker shared;
    sr_sample_key key = { 0, 0, 0, 0 };
    int k, j;
    (void)state;
    scene_reset();
    add_area_light(4, 4, "");
    for (j = 0; j < 12; j++)
        scene_add("sphere { <%.6f, %.6f, %.6f>, %.6f }\n", sr_test_uniform(&g, -4, 4), sr_test_uniform(&g, 2, 8),
                  sr_test_uniform(&g, -4, 4), sr_test_uniform(&g, 0.2, 1));
    ctx = scene_ctx();
    sr_worker_init(&shared);
    for (k = 0; k < 400; k++) {
        sr_vec3 p = sr_v3((float)sr_test_uniform(&g, -5, 5), 0, (float)sr_test_uniform(&g, -5, 5));
        sr_real a = sr_light_visibility(ctx, &shared, 0, p, NULL, &key);
        assert_true(a == vis_at(ctx, p, NULL));
    }
    assert_true(shared.stats.occluder_cache_hits > 0);
}

/* ---- end to end ---------------------------------------------------------- */

static void render_all(sr_context *ctx, uint8_t *img, sr_stats *st)
{
    int y, h = ctx->cfg.height;
    sr_worker w;
    sr_worker_init(&w);
    for (y = 0; y < h; y++)
        assert_int_equal(sr_render_line(ctx, &w, y, img + (size_t)y * (size_t)ctx->cfg.width * 3u), SR_OK);
    if (st)
        *st = w.stats;
}

/* With no occluders an area light renders exactly like a point light at its
 * centre (shading is computed from the centre; the grid only scales it),
 * and every lit point casts n1 n2 shadow rays. */
static void test_unoccluded_area_light_renders_as_point_light(void **state)
{
    static const char *cam = "camera { location <0,6,-6> look_at <0,0,0> }\n";
    static const char *floor_ = "plane { y, 0 pigment { color rgb <0.8,0.7,0.6> } finish { phong 0.5 specular 0.3 } }\n";
    static uint8_t a[16 * 12 * 3], b[16 * 12 * 3];
    sr_stats sa, sb;
    (void)state;
    scene_reset();
    scene_add("%s%slight_source { <1,8,-2> color rgb <1,0.9,0.8> }\n", cam, floor_);
    render_all(sr_test_ctx(&blk, scene, 16, 12), a, &sa);
    scene_reset();
    scene_add("%s%slight_source { <1,8,-2> color rgb <1,0.9,0.8> area_light <3,0,0>, <0,0,3>, 4, 3 }\n",
              cam, floor_);
    render_all(sr_test_ctx(&blk, scene, 16, 12), b, &sb);
    assert_memory_equal(a, b, sizeof a);
    assert_int_equal(sa.shadow_rays, 16 * 12);            /* every pixel sees the lit floor */
    assert_int_equal(sb.shadow_rays, 16 * 12 * 12);
}

/* N.L below epsilon at the light's centre: no contribution, no shadow rays.
 * The light is under the floor the camera sees from above. */
static void test_light_behind_surface_casts_no_rays(void **state)
{
    sr_stats st;
    static uint8_t img[8 * 8 * 3];
    int i;
    (void)state;
    scene_reset();
    scene_add("camera { location <0,5,-5> look_at <0,0,0> }\n"
              "plane { y, 0 pigment { color rgb 1 } finish { ambient 0 } }\n"
              "light_source { <0,-10,0> color rgb 1 area_light <4,0,0>, <0,0,4>, 4, 4 }\n");
    render_all(sr_test_ctx(&blk, scene, 8, 8), img, &st);
    assert_int_equal(st.shadow_rays, 0);
    for (i = 0; i < (int)sizeof img; i++)
        assert_int_equal(img[i], 0);
}

/* shadowless: no shadow rays, no shadows, and no highlights. */
static void test_shadowless(void **state)
{
    static uint8_t a[8 * 8 * 3], b[8 * 8 * 3];
    sr_stats st;
    (void)state;
    scene_reset();
    scene_add("camera { location <0,5,-5> look_at <0,0,0> }\n"
              "plane { y, 0 pigment { color rgb 0.5 } finish { phong 1 specular 1 } }\n"
              "box { <-10,8,-10>, <10,8.5,10> }\n"       /* would shadow everything */
              "light_source { <0,10,0> color rgb 1 shadowless }\n");
    render_all(sr_test_ctx(&blk, scene, 8, 8), a, &st);
    assert_int_equal(st.shadow_rays, 0);
    scene_reset();
    scene_add("camera { location <0,5,-5> look_at <0,0,0> }\n"
              "plane { y, 0 pigment { color rgb 0.5 } }\n"
              "light_source { <0,10,0> color rgb 1 shadowless }\n");
    render_all(sr_test_ctx(&blk, scene, 8, 8), b, NULL);
    assert_memory_equal(a, b, sizeof a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_unoccluded_grid_is_fully_lit),
        cmocka_unit_test(test_point_and_1x1_lights_cast_one_ray),
        cmocka_unit_test(test_grid_sample_positions),
        cmocka_unit_test(test_3x3_weights),
        cmocka_unit_test(test_power_of_two_grids_are_uniform),
        cmocka_unit_test(test_5x5_weights),
        cmocka_unit_test(test_half_blocked_and_umbra),
        cmocka_unit_test(test_adaptive_0_traces_four_corners),
        cmocka_unit_test(test_adaptive_levels),
        cmocka_unit_test(test_adaptive_subdivides_once_per_point),
        cmocka_unit_test(test_adaptive_misses_small_occluders),
        cmocka_unit_test(test_adaptive_dim_light_does_not_split),
        cmocka_unit_test(test_adaptive_random_occluders),
        cmocka_unit_test(test_circular_moves_corners),
        cmocka_unit_test(test_orient_faces_the_point),
        cmocka_unit_test(test_circular_map_is_radial),
        cmocka_unit_test(test_circular_samples_stay_on_the_disc),
        cmocka_unit_test(test_orient_frame),
        cmocka_unit_test(test_orient_uses_axis1_length),
        cmocka_unit_test(test_area_illumination_is_fraction_times_mean),
        cmocka_unit_test(test_area_illumination_with_adaptive),
        cmocka_unit_test(test_jitter_is_reproducible),
        cmocka_unit_test(test_shadow_ray_tolerances),
        cmocka_unit_test(test_self_sphere_outside_shadows_samples_below_tangent_plane),
        cmocka_unit_test(test_self_plane_never_shadows),
        cmocka_unit_test(test_self_inside_sphere_and_box),
        cmocka_unit_test(test_occluder_cache_does_not_change_results),
        cmocka_unit_test(test_unoccluded_area_light_renders_as_point_light),
        cmocka_unit_test(test_light_behind_surface_casts_no_rays),
        cmocka_unit_test(test_shadowless),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
