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

#endif
