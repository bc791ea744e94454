/* vec.h - 3-vectors and RGB colours over sr_real. */
#ifndef SR_VEC_H
#define SR_VEC_H

#include "scanray/sr_real.h"

typedef struct sr_vec3 { sr_real x, y, z; } sr_vec3;
typedef struct sr_rgb { sr_real r, g, b; } sr_rgb;

static inline sr_vec3 sr_v3(sr_real x, sr_real y, sr_real z)
{
    sr_vec3 v;
    v.x = x; v.y = y; v.z = z;
    return v;
}
static inline sr_vec3 sr_v3_add(sr_vec3 a, sr_vec3 b) { return sr_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline sr_vec3 sr_v3_sub(sr_vec3 a, sr_vec3 b) { return sr_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline sr_vec3 sr_v3_neg(sr_vec3 a) { return sr_v3(-a.x, -a.y, -a.z); }
static inline sr_vec3 sr_v3_scale(sr_vec3 a, sr_real s)
{
    return sr_v3(sr_mul_hot(a.x, s), sr_mul_hot(a.y, s), sr_mul_hot(a.z, s));
}
/* sr_v3_scale(a, sr_from_int(i)) to the bit, |i| < 32768 */
static inline sr_vec3 sr_v3_scale_int(sr_vec3 a, int32_t i)
{
    return sr_v3(sr_mul_int(a.x, i), sr_mul_int(a.y, i), sr_mul_int(a.z, i));
}
/* a + b*s, the ray-point form */
static inline sr_vec3 sr_v3_madd(sr_vec3 a, sr_vec3 b, sr_real s)
{
    return sr_v3(a.x + sr_mul_hot(b.x, s), a.y + sr_mul_hot(b.y, s), a.z + sr_mul_hot(b.z, s));
}
/* The dot product kept wide (Q32.32 in fixed point): for squared lengths
 * and discriminants, where Q16.16 would overflow past 181. */
static inline sr_wide sr_v3_dotw(sr_vec3 a, sr_vec3 b)
{
    return sr_wmul(a.x, b.x) + sr_wmul(a.y, b.y) + sr_wmul(a.z, b.z);
}
static inline sr_real sr_v3_dot(sr_vec3 a, sr_vec3 b) { return sr_wto(sr_v3_dotw(a, b)); }
static inline sr_vec3 sr_v3_cross(sr_vec3 a, sr_vec3 b)
{
    return sr_v3(sr_mul(a.y, b.z) - sr_mul(a.z, b.y),
                 sr_mul(a.z, b.x) - sr_mul(a.x, b.z),
                 sr_mul(a.x, b.y) - sr_mul(a.y, b.x));
}
static inline sr_real sr_v3_len(sr_vec3 a) { return sr_wsqrt(sr_v3_dotw(a, a)); }

/* a / s for s > 0. Float multiplies by the reciprocal; fixed point divides
 * each component (1/s of a long vector would keep too few bits). */
static SR_HOT_INLINE sr_vec3 sr_v3_div(sr_vec3 a, sr_real s)
{
#if SR_FIXED
    sr_real q[3];
    sr_fx_div3(q, a.x, a.y, a.z, s);     /* = sr_div of each, one reciprocal */
    return sr_v3(q[0], q[1], q[2]);
#else
    return sr_v3_scale(a, sr_div(SR_R(1), s));
#endif
}

/* Unit vector along a; a zero vector stays zero (callers that cannot
 * accept that check the length first). Fixed point: a short vector is
 * first doubled (exact: the direction does not change) until its largest
 * component reaches 2^13 units, so its length keeps ~30 bits; divided by a
 * length of a few raw steps the result was up to 0.1 % too long (the
 * camera basis of a scene modelled at scale 0.001, built before the
 * load-time scaling, zoomed by that much). The largest component stays
 * below 2^14 units: squares sum to under 3 x 2^60 in Q32.32, the length is
 * under 2^31 raw, and a component x 2^16 fits in 64 bits (sr_div). */
static inline sr_vec3 sr_v3_norm(sr_vec3 a)
{
    sr_real l;
#if SR_FIXED
    sr_real m = sr_max(sr_abs(a.x), sr_max(sr_abs(a.y), sr_abs(a.z)));
    if (m > 0 && m < ((sr_real)1 << 29)) {
        /* the doubling in one step: 2^s with m 2^s in [2^29, 2^30) */
#if __SIZEOF_INT__ >= 4
        sr_real k = (sr_real)1 << (__builtin_clz((uint32_t)m) - 2);
#else   /* AVR: __builtin_clz takes a 16-bit unsigned int */
        sr_real k = (sr_real)1 << (__builtin_clzl((uint32_t)m) - 2);
#endif
        a = sr_v3(a.x * k, a.y * k, a.z * k);
    }
#endif
    l = sr_v3_len(a);
    return l > 0 ? sr_v3_div(a, l) : a;
}

static inline sr_rgb sr_rgb3(sr_real r, sr_real g, sr_real b)
{
    sr_rgb c;
    c.r = r; c.g = g; c.b = b;
    return c;
}
static inline sr_rgb sr_rgb_add(sr_rgb a, sr_rgb b) { return sr_rgb3(a.r + b.r, a.g + b.g, a.b + b.b); }
static inline sr_rgb sr_rgb_mul(sr_rgb a, sr_rgb b)
{
    return sr_rgb3(sr_mul_hot(a.r, b.r), sr_mul_hot(a.g, b.g), sr_mul_hot(a.b, b.b));
}
static inline sr_rgb sr_rgb_scale(sr_rgb a, sr_real s)
{
    return sr_rgb3(sr_mul_hot(a.r, s), sr_mul_hot(a.g, s), sr_mul_hot(a.b, s));
}
/* acc + a*b*s, the shading accumulate */
static inline sr_rgb sr_rgb_madd(sr_rgb acc, sr_rgb a, sr_rgb b, sr_real s)
{
    return sr_rgb_add(acc, sr_rgb_scale(sr_rgb_mul(a, b), s));
}
static inline sr_real sr_rgb_maxc(sr_rgb a) { return sr_max(a.r, sr_max(a.g, a.b)); }

#endif
