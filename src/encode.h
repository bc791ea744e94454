/* encode.h - output encoding: a linear colour component to its output byte
 * through the output curve (sRGB, a power, or linear). Built once at
 * sr_create, read-only after. */
#ifndef SR_ENCODE_H
#define SR_ENCODE_H

#include <stdint.h>
#include "scanray/sr_real.h"

#if SR_FIXED
/* Fixed point: the thresholds t of bytes 1..255 lie in [0, 1], 0..65536
 * steps, one value more than 16 bits hold. For c >= 1 step, t <= c is
 * t - 1 < c, so each is kept as t - 1 (0 for t = 0) in 16 bits, exactly;
 * c <= 0 is answered apart: 0 below zero, `zeros` (the bytes whose
 * threshold is 0) at zero. Byte 0 begins at -infinity. */
typedef struct sr_encoding {
    uint16_t threshold_m1[256];   /* [b]: t - 1 steps (b >= 1) */
    uint8_t zeros;
} sr_encoding;
#else
typedef struct sr_encoding {
    sr_real threshold[256];   /* the linear value where output byte b begins */
} sr_encoding;
#endif

/* linear: the scene turned gamma correction off (POV-Ray then writes linear
 * values whatever its file gamma); else gamma_milli as in sr_config. */
/* assumed_gamma: the scene's working gamma G (0 or 1: linear); a rendered
 * value v stands for the light v^G, as POV-Ray 3.7 decodes it on output */
void sr_encoding_build(sr_encoding *e, int linear, unsigned gamma_milli, sr_real assumed_gamma);

/* The byte of linear value c: floor(255 * curve(clamp(c)) + 1/2). */
uint8_t sr_encode(const sr_encoding *e, sr_real c);

#endif
