/* rng.h - counter-based random numbers: a value is a pure function of its
 * key (x, y, sample, stream), so pixels never depend on render order. */
#ifndef SR_RNG_H
#define SR_RNG_H

#include <stdint.h>
#include "scanray/sr_real.h"

/* Streams: independent dimensions drawn for one sample. */
enum {
    SR_RNG_LENS = 1,      /* lens point rotation (Cranley-Patterson shift) */
    SR_RNG_SUBPIXEL = 2,  /* sub-pixel position */
    SR_RNG_JITTER = 3     /* area-light jitter */
};

/* A 32-bit hash of four words (lowbias32-style finaliser chained). */
uint32_t sr_hash4(uint32_t a, uint32_t b, uint32_t c, uint32_t d);

/* Uniform in [0, 1). */
static inline sr_real sr_rng_unit(uint32_t x, uint32_t y, uint32_t sample, uint32_t stream)
{
    return sr_from_u32_unit(sr_hash4(x, y, sample, stream));
}

#endif
