/* sample.c - sample patterns. */
#include "sample.h"

uint32_t sr_radical_inverse2(uint32_t k)
{
    /* reverse the bits */
    k = (k << 16) | (k >> 16);
    k = ((k & 0x00ff00ffu) << 8) | ((k & 0xff00ff00u) >> 8);
    k = ((k & 0x0f0f0f0fu) << 4) | ((k & 0xf0f0f0f0u) >> 4);
    k = ((k & 0x33333333u) << 2) | ((k & 0xccccccccu) >> 2);
    k = ((k & 0x55555555u) << 1) | ((k & 0xaaaaaaaau) >> 1);
    return k;
}

uint32_t sr_radical_inverse3(uint32_t k)
{
    /* digits of k in base 3, mirrored after the point: r / 3^d, scaled to
     * 2^32 in integer arithmetic (3^20 < 2^32, k < 3^20 here) */
    uint64_t r = 0, scale = 1;
    int d;
    for (d = 0; d < 20 && k; d++) {
        r = r * 3u + k % 3u;
        k /= 3u;
        scale *= 3u;
    }
    return scale > 1 ? (uint32_t)((r << 32) / scale) : 0u;
}

void sr_square_to_disc(sr_real *a, sr_real *b)
{
    sr_real x = *a * 2, y = *b * 2, r, phi;
    if (x == 0 && y == 0)
        return;
    if (sr_abs(x) > sr_abs(y)) {
        r = x;
        phi = sr_mul(SR_PI / 4, sr_div(y, x));
    } else {
        r = y;
        phi = SR_PI / 2 - sr_mul(SR_PI / 4, sr_div(x, y));
    }
    *a = sr_mul(r, sr_cos(phi)) / 2;
    *b = sr_mul(r, sr_sin(phi)) / 2;
}

void sr_square_to_circle(sr_real *a, sr_real *b)
{
    /* (a, b) * max(|a|, |b|) / |(a, b)|, written as 1 / sqrt(1 + t^2) with
     * t = min / max in [0, 1]: no square of a small number (Q16.16 would
     * lose it near the centre) */
    sr_real x = sr_abs(*a), y = sr_abs(*b);
    sr_real big = sr_max(x, y), t, k;
    if (big == 0)
        return;
    t = sr_div(sr_min(x, y), big);
    k = sr_div(SR_R(1), sr_sqrt(SR_R(1) + sr_mul(t, t)));
    *a = sr_mul(*a, k);
    *b = sr_mul(*b, k);
}
