/* lanes.h - four floats side by side (GCC vector extensions: SSE on x86-64,
 * NEON on aarch64), for the shadow rays of one area-light row.
 *
 * Each lane does exactly the scalar code's IEEE operations in the same
 * order: + - * / and a correctly rounded square root give the same bits in
 * a lane as in a scalar register, so an image does not depend on whether
 * this path ran (armhf and the boards take the scalar one; tests/cross
 * compares). No lane op is fused (-ffp-contract=off) or reassociated (no
 * -ffast-math). Comparisons give a mask: -1 (all bits) where true, 0 where
 * false; NaN compares false, as in scalar code.
 *
 * SR_LANES is 1 where the path is built: float, GCC or Clang, and a target
 * whose vector unit is IEEE single precision. SR_ENABLE_LANES=0 turns it
 * off (the scalar path is the reference the unit test compares against). */
#ifndef SR_LANES_H
#define SR_LANES_H

#include "vec.h"

#ifndef SR_ENABLE_LANES
#define SR_ENABLE_LANES 1
#endif

#if SR_ENABLE_LANES && !SR_FIXED && defined(__GNUC__) && (defined(__SSE2__) || defined(__aarch64__))
#define SR_LANES 1
#else
#define SR_LANES 0
#endif

#if SR_LANES

#define SR_NLANES 4

typedef float sr_f4 __attribute__((vector_size(16)));
typedef int32_t sr_m4 __attribute__((vector_size(16)));   /* a mask */

static inline sr_f4 sr_f4_all(float a)
{
    sr_f4 v = { a, a, a, a };
    return v;
}

/* where m: a, else b (bitwise, so -0 and NaN pass unchanged) */
static inline sr_f4 sr_f4_select(sr_m4 m, sr_f4 a, sr_f4 b)
{
    return (sr_f4)((m & (sr_m4)a) | (~m & (sr_m4)b));
}

/* sr_min and sr_max per lane: a < b ? a : b and a > b ? a : b (SSE's
 * minps and maxps are exactly these) */
static inline sr_f4 sr_f4_min(sr_f4 a, sr_f4 b)
{
#if defined(__SSE2__)
    return __builtin_ia32_minps(a, b);
#else
    return sr_f4_select(a < b, a, b);
#endif
}
static inline sr_f4 sr_f4_max(sr_f4 a, sr_f4 b)
{
#if defined(__SSE2__)
    return __builtin_ia32_maxps(a, b);
#else
    return sr_f4_select(a > b, a, b);
#endif
}

static inline sr_f4 sr_f4_abs(sr_f4 a)
{
    return (sr_f4)((sr_m4)a & (sr_m4){ 0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff });
}

/* sr_sqrt per lane: a > 0 ? sqrt(a) : 0 */
static inline sr_f4 sr_f4_sqrt(sr_f4 a)
{
    sr_f4 r;
#if defined(__SSE2__)
    r = __builtin_ia32_sqrtps(a);
#elif defined(__aarch64__) && !defined(__clang__)
    r = __builtin_aarch64_sqrtv4sf(a);
#else
    r[0] = sr_sqrt(a[0]);
    r[1] = sr_sqrt(a[1]);
    r[2] = sr_sqrt(a[2]);
    r[3] = sr_sqrt(a[3]);
#endif
    return (sr_f4)((sr_m4)r & (a > 0));
}

/* bit k set where lane k of m is true */
static inline unsigned sr_m4_bits(sr_m4 m)
{
#if defined(__SSE2__)
    return (unsigned)__builtin_ia32_movmskps((sr_f4)m);
#else
    return (unsigned)(m[0] & 1) | (unsigned)(m[1] & 2) | (unsigned)(m[2] & 4) | (unsigned)(m[3] & 8);
#endif
}

/* a 3-vector per lane */
typedef struct sr_v3x4 { sr_f4 x, y, z; } sr_v3x4;

/* a.b per lane for one vector a: (ax bx + ay by) + az bz, the scalar order */
static inline sr_f4 sr_f4_dot1(sr_vec3 a, const sr_v3x4 *b)
{
    return (sr_f4_all(a.x) * b->x + sr_f4_all(a.y) * b->y) + sr_f4_all(a.z) * b->z;
}

#endif /* SR_LANES */

#endif
