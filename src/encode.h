/* encode.h - output encoding: a linear colour component to its output byte
 * through the output curve (sRGB, a power, or linear). Built once at
 * sr_create, read-only after. */
#ifndef SR_ENCODE_H
#define SR_ENCODE_H

#include <stdint.h>
#include "scanray/sr_real.h"

typedef struct sr_encoding {
    sr_real threshold[256];   /* the linear value where output byte b begins */
} sr_encoding;

/* linear: the scene turned gamma correction off (POV-Ray then writes linear
 * values whatever its file gamma); else gamma_milli as in sr_config. */
/* assumed_gamma: the scene's working gamma G (0 or 1: linear); a rendered
 * value v stands for the light v^G, as POV-Ray 3.7 decodes it on output */
void sr_encoding_build(sr_encoding *e, int linear, unsigned gamma_milli, sr_real assumed_gamma);

/* The byte of linear value c: floor(255 * curve(clamp(c)) + 1/2). */
uint8_t sr_encode(const sr_encoding *e, sr_real c);

#endif
