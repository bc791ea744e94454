/* sample.h - sample patterns: low-discrepancy sequences and the disc map. */
#ifndef SR_SAMPLE_H
#define SR_SAMPLE_H

#include <stdint.h>
#include "scanray/sr_real.h"

/* Radical inverses of k as 32-bit fractions (value = result / 2^32). */
uint32_t sr_radical_inverse2(uint32_t k);
uint32_t sr_radical_inverse3(uint32_t k);

/* Shirley-Chiu concentric map of the square [-1/2, 1/2]^2 onto the disc of
 * radius 1/2: area-preserving, no rejection loop. */
void sr_square_to_disc(sr_real *a, sr_real *b);

/* POV-Ray's `circular` area-light map of the same square onto the same
 * disc: each point moves along its own direction from the centre until its
 * distance equals its old max(|a|, |b|) (squares of the grid become circles;
 * not area-preserving). */
void sr_square_to_circle(sr_real *a, sr_real *b);

#endif
