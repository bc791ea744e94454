/* real.h - the scalar layer's out-of-line services for reading numbers:
 * decimal conversion and range-checked arithmetic (real_float.c,
 * real_fixed.c). The parser uses them; they know nothing of the parser. */
#ifndef SR_REAL_INTERNAL_H
#define SR_REAL_INTERNAL_H

#include "scanray/sr_real.h"

/* mant * 10^exp10, correctly rounded where the representation allows;
 * -1 if out of range. */
int sr_real_from_decimal(uint64_t mant, int32_t exp10, sr_real *out);

/* a op b ('+', '-', '*', '/'); -1 (and *out untouched) if |result| > limit
 * (or not a number). Fixed point forms it in 64 bits, so an overflow is an
 * error, never a wrap. */
int sr_real_op_within(char op, sr_real a, sr_real b, sr_real limit, sr_real *out);

/* Did a op b ('*' or '/') round a small result? Fixed point: 1 when the
 * exact result is not a multiple of Q16.16's step and |result| is below
 * SR_FX_SMALL (2^-6: under 1024 steps, so the rounding is over 1/2048 of
 * the value). Such values are fine in a scene of ordinary size; in a scene
 * so small that it is scaled up 2^10 times at load (normalize.c) they are
 * geometry that kept too few bits. Float: always 0. */
int sr_real_op_lossy(char op, sr_real a, sr_real b);

#endif
