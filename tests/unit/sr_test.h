/* sr_test.h - helpers shared by the core's cmocka unit tests.
 *
 * Everything here is static (inline) so each test program stays one
 * translation unit and -Wmissing-prototypes has nothing to complain about.
 * Include after <cmocka.h>.
 */
#ifndef SR_TEST_H
#define SR_TEST_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "scanray/scanray.h"
#include "scene.h"

#define SR_TEST_PI 3.14159265358979323846

/* One memory block for contexts: 8-aligned (a union with uint64_t and
 * double), large enough for every scene the tests build. */
#define SR_TEST_BLOCK_SIZE (1u << 20)
typedef union sr_test_block {
    uint64_t align_u64;
    double align_d;
    unsigned char bytes[SR_TEST_BLOCK_SIZE];
} sr_test_block;

/* Fails the test with both values when |a - b| > tol (or either is NaN). */
#define SR_ASSERT_NEAR(a, b, tol)                                                          \
    do {                                                                                   \
        double sr_a_ = (double)(a), sr_b_ = (double)(b), sr_t_ = (double)(tol);            \
        if (!(fabs(sr_a_ - sr_b_) <= sr_t_)) {                                             \
            print_error("%s:%d: %s = %.9g, expected %s = %.9g (tolerance %.3g)\n",         \
                        __FILE__, __LINE__, #a, sr_a_, #b, sr_b_, sr_t_);                  \
            fail();                                                                        \
        }                                                                                  \
    } while (0)

/* Fails when the NUL-terminated haystack does not contain needle. */
#define SR_ASSERT_CONTAINS(haystack, needle)                                               \
    do {                                                                                   \
        const char *sr_h_ = (haystack), *sr_n_ = (needle);                                 \
        if (!strstr(sr_h_, sr_n_)) {                                                       \
            print_error("%s:%d: \"%s\" does not contain \"%s\"\n", __FILE__, __LINE__,     \
                        sr_h_, sr_n_);                                                     \
            fail();                                                                        \
        }                                                                                  \
    } while (0)

/* sr_create over the block with a w x h linear-output config. */
static inline sr_status sr_test_create_cfg(sr_test_block *b, const char *text, const sr_config *cfg,
                                           sr_context **ctx, sr_error *err)
{
    return sr_create(ctx, b->bytes, sizeof b->bytes, cfg, text, text ? strlen(text) : 0,
                     "test.pov", err);
}

/* sr_create that must succeed: fails the test with the parse error if not. */
static inline sr_context *sr_test_ctx(sr_test_block *b, const char *text, int w, int h)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx = NULL;
    sr_error err;
    sr_status st;
    cfg.width = w;
    cfg.height = h;
    cfg.gamma_milli = 1000u;
    st = sr_test_create_cfg(b, text, &cfg, &ctx, &err);
    if (st != SR_OK) {
        print_error("sr_create failed: %s at %d:%d: %s\n", sr_strerror(st), err.line, err.col, err.msg);
        fail();
    }
    return ctx;
}

/* splitmix64: a fixed-seed generator for property tests (independent of the
 * core's RNG, so the tests do not share its mistakes). */
typedef struct sr_test_rng {
    uint64_t s;
} sr_test_rng;

static inline uint64_t sr_test_next(sr_test_rng *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/* Uniform double in [lo, hi). */
static inline double sr_test_uniform(sr_test_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * ((double)(sr_test_next(r) >> 11) * (1.0 / 9007199254740992.0));
}

/* Float -> decimal text that reads back as the same float (9 digits). */
static inline void sr_test_fmt(char *buf, size_t n, float v)
{
    snprintf(buf, n, "%.9g", (double)v);
}


/* Double-precision vectors: the independent reference the camera and lens
 * tests compare the core with. */
typedef struct dvec {
    double x, y, z;
} dvec;

static inline dvec dmk(double x, double y, double z)
{
    dvec d;
    d.x = x;
    d.y = y;
    d.z = z;
    return d;
}
static inline dvec dv(sr_vec3 v) { return dmk(v.x, v.y, v.z); }
static inline double ddot(dvec a, dvec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline double dlen(dvec a) { return sqrt(ddot(a, a)); }
static inline dvec dscale(dvec a, double s) { return dmk(a.x * s, a.y * s, a.z * s); }
static inline dvec dadd(dvec a, dvec b) { return dmk(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline dvec dsub(dvec a, dvec b) { return dmk(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline dvec dmadd(dvec a, dvec b, double s) { return dmk(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s); }

#endif
