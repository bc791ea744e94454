/* transform.c - an object under an affine transform: the ray goes into
 * the object's space (q = inv (p - t)), the base type intersects it there,
 * the normal comes back by the inverse transpose (geom.c calls these).
 *
 * Fixed point: normalize.c scales inv by a power of two so that the
 * absolute sum of each of its rows is at most 1 (and the base's geometry by
 * the same, exactly: the object stays where it was). An object-space
 * coordinate is then at most the largest world offset |p - t| per
 * coordinate, which keeps every value of the base's test within the range
 * argument of geom.h; |inv d| <= 1, and normalize.c refuses a transform
 * whose |det inv| is below 2^-10 (|inv d| >= 2^-10: the unit direction
 * keeps at least 6 of Q16.16's bits per step). */
#include "transform.h"

static sr_vec3 sr_rows(const sr_real m[3][3], sr_vec3 v)
{
    return sr_v3(sr_v3_dot(sr_v3(m[0][0], m[0][1], m[0][2]), v),
                 sr_v3_dot(sr_v3(m[1][0], m[1][1], m[1][2]), v),
                 sr_v3_dot(sr_v3(m[2][0], m[2][1], m[2][2]), v));
}

sr_real sr_xform_ray(const sr_xform *xf, const sr_ray *r, sr_ray *out)
{
    sr_vec3 d = sr_rows(xf->inv, r->d);
    sr_real len = sr_v3_len(d);
    if (!(len > 0))
        return 0;
    sr_ray_init(out, sr_xform_point(xf, r->o), sr_v3_norm(d));
    return len;
}

sr_vec3 sr_xform_point(const sr_xform *xf, sr_vec3 p)
{
    return sr_rows(xf->inv, sr_v3_sub(p, xf->t));
}

sr_vec3 sr_xform_normal(const sr_xform *xf, sr_vec3 n)
{
    const sr_real (*m)[3] = xf->inv;
    return sr_v3(sr_v3_dot(sr_v3(m[0][0], m[1][0], m[2][0]), n),
                 sr_v3_dot(sr_v3(m[0][1], m[1][1], m[2][1]), n),
                 sr_v3_dot(sr_v3(m[0][2], m[1][2], m[2][2]), n));
}

void sr_xform_box(const sr_xform *xf, sr_vec3 lo, sr_vec3 hi, sr_vec3 *wlo, sr_vec3 *whi)
{
    const sr_real *c0 = &lo.x, *c1 = &hi.x;
    sr_real *l = &wlo->x, *h = &whi->x;
    const sr_real *t = &xf->t.x;
    int i, j;
    for (i = 0; i < 3; i++) {
        /* centre and half size per axis, in wide: a product of fwd and a
         * half size may exceed Q16.16 before the sum is known to be small */
        sr_wide c = 0, e = 0;
        for (j = 0; j < 3; j++) {
            sr_real mid = c0[j] + (c1[j] - c0[j]) / 2, half = (c1[j] - c0[j]) / 2;
            c += sr_wmul(xf->fwd[i][j], mid);
            e += sr_wmul(sr_abs(xf->fwd[i][j]), half);
        }
        /* one step out each way: the rounding of inv against fwd */
        l[i] = t[i] + sr_wto(c - e) - SR_REAL_EPS * 4;
        h[i] = t[i] + sr_wto(c + e) + SR_REAL_EPS * 4;
    }
}
