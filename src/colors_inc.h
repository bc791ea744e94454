/* colors_inc.h - the built-in table behind #include "colors.inc". */
#ifndef SR_COLORS_INC_H
#define SR_COLORS_INC_H

#include <stddef.h>
#include "scanray/sr_real.h"

#if SR_ENABLE_COLORS_INC
/* The colour colors.inc names name[0..len): 1 and its red, green, blue and
 * filter in rgbf, or 0 if colors.inc has no such name. */
int sr_colors_inc_find(const char *name, size_t len, sr_real rgbf[4]);
#endif

#endif
