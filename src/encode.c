/* encode.c - output encoding: linear colour -> output byte. */
#include "encode.h"

/* The linear value where output byte b begins, for b = 1..255: the inverse
 * of the output curve at (b - 1/2)/255. */
void sr_encoding_build(sr_encoding *e, int linear, unsigned gamma_milli, sr_real assumed_gamma)
{
    int b;
    int working = !linear && assumed_gamma > 0 && assumed_gamma != SR_R(1);
    sr_real inv_g = working ? sr_div(SR_R(1), assumed_gamma) : SR_R(1);
    e->threshold[0] = -SR_REAL_MAX;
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
        e->threshold[b] = lin;
    }
}

/* The byte is how many thresholds the clamped linear value reaches (the
 * thresholds rise with b), found by bisection: from [0, 256) the probes
 * lo + 128, lo + 64, ... each halve the interval, with no branch to
 * mispredict (a conditional add). */
uint8_t sr_encode(const sr_encoding *e, sr_real c)
{
    int lo = 0, step;
    for (step = 128; step > 0; step >>= 1)   /* largest b with threshold[b] <= c */
        lo += e->threshold[lo + step] <= c ? step : 0;
    return (uint8_t)lo;
}
