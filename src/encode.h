/* encode.h - output encoding: a linear colour component to its output byte
 * through the output curve (sRGB, a power, or linear). Built once at
 * sr_create, read-only after. */
#ifndef SR_ENCODE_H
#define SR_ENCODE_H

#include <stdint.h>
#include "scanray/sr_real.h"

#if SR_FIXED
/* Fixed point: the thresholds of bytes 1..255 lie in [0, 1], steps
 * 0..65536; each is kept in 16 bits as its steps minus 65536 from
 * `first_one` on (the first byte whose threshold reaches 1.0), so every
 * threshold is exact in half the table. Byte 0 begins at -infinity. */
typedef struct sr_encoding {
    uint16_t threshold[256];
    int first_one;
} sr_encoding;
#else
typedef struct sr_encoding {
    sr_real threshold[256];   /* the linear value where output byte b begins */
} sr_encoding;
#endif

/* linear: the scene turned gamma correction off (POV-Ray then writes linear
 * values whatever its file gamma); else gamma_milli as in sr_config. */
void sr_encoding_build(sr_encoding *e, int linear, unsigned gamma_milli);

/* The byte of linear value c: floor(255 * curve(clamp(c)) + 1/2). */
uint8_t sr_encode(const sr_encoding *e, sr_real c);

#endif
