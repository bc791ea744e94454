/* encode.c - output encoding: linear colour -> output byte. */
#include "encode.h"

#if SR_FIXED
static void sr_encoding_set(sr_encoding *e, int b, sr_real lin)
{
    /* the curve maps [0, 1] into [0, 1]: a threshold rounded outside it
     * would be a bug in sr_pow, clamped all the same */
    int32_t t = lin < 0 ? 0 : lin > SR_FX_ONE ? SR_FX_ONE : lin;
    if (t == 0)
        e->zeros = (uint8_t)b;
    e->threshold_m1[b] = (uint16_t)(t > 0 ? t - 1 : 0);
}
#else
static void sr_encoding_set(sr_encoding *e, int b, sr_real lin)
{
    e->threshold[b] = lin;
}
#endif

/* The linear value where output byte b begins, for b = 1..255: the inverse
 * of the output curve at (b - 1/2)/255. */
void sr_encoding_build(sr_encoding *e, int linear, unsigned gamma_milli, sr_real assumed_gamma)
{
    int b;
    int working = !linear && assumed_gamma > 0 && assumed_gamma != SR_R(1);
    sr_real inv_g = working ? sr_div(SR_R(1), assumed_gamma) : SR_R(1);
#if SR_FIXED
    e->zeros = 0;
    e->threshold_m1[0] = 0;      /* never read: byte 0 begins at -infinity */
#else
    e->threshold[0] = -SR_REAL_MAX;
#endif
    for (b = 1; b < 256; b++) {
        sr_real v = sr_div(sr_from_int(2 * b - 1), SR_R(510));
        sr_real lin;
        if (linear) {
            /* POV-Ray with gamma correction off writes linear values
             * whatever its File_Gamma says (measured) */
            lin = v;
        } else if (gamma_milli == 0) {
            /* sRGB: v = 12.92 x below x = 0.0031308, else 1.055 x^(1/2.4) - 0.055 */
            lin = v <= SR_R(0.04045) ? sr_div(v, SR_R(12.92))
                                     : sr_pow(sr_div(v + SR_R(0.055), SR_R(1.055)), SR_R(2.4));
        } else if (gamma_milli == 1000) {
            lin = v;
        } else {
            lin = sr_pow(v, sr_div(sr_from_int((int32_t)gamma_milli), SR_R(1000)));
        }
        /* assumed_gamma G: the value v whose light v^G is that threshold
         * (POV-Ray 3.7: #version 3.6 and 3.7 scenes alike, measured) */
        if (working)
            lin = sr_pow(lin, inv_g);
        sr_encoding_set(e, b, lin);
    }
}

/* The byte is how many thresholds the clamped linear value reaches (the
 * thresholds rise with b), found by bisection: the largest b with
 * threshold[b] <= c. From [0, 256) the probes lo + 128, lo + 64, ... each
 * halve the interval, with no branch to mispredict (a conditional add);
 * the same probes, in the same order, as a lo/hi bisection of [0, 255]
 * with mid = (lo + hi + 1) / 2, so the same byte. */
uint8_t sr_encode(const sr_encoding *e, sr_real c)
{
    int lo = 0, step;
#if SR_FIXED
    if (c <= 0)
        return c < 0 ? 0 : e->zeros;
    /* threshold <= c as threshold - 1 < c (c >= 1 step); unrolled: -Os
     * keeps the loop, which costs twice the probes themselves */
#define SR_ENC_PROBE(step) lo += (int32_t)e->threshold_m1[lo + (step)] < c ? (step) : 0
    SR_ENC_PROBE(128); SR_ENC_PROBE(64); SR_ENC_PROBE(32); SR_ENC_PROBE(16);
    SR_ENC_PROBE(8); SR_ENC_PROBE(4); SR_ENC_PROBE(2); SR_ENC_PROBE(1);
#undef SR_ENC_PROBE
    (void)step;
#else
    for (step = 128; step > 0; step >>= 1)
        lo += e->threshold[lo + step] <= c ? step : 0;
#endif
    return (uint8_t)lo;
}
