/* colors_inc.h - the built-in table behind #include "colors.inc". */
#ifndef SR_COLORS_INC_H
#define SR_COLORS_INC_H

#include "scanray/sr_real.h"

typedef struct sr_named_colour {
    const char *name;
    sr_real rgb[3];
    int filter;      /* 1 for Clear (rgbf 1): transparency, outside the subset */
} sr_named_colour;

extern const sr_named_colour sr_colors_inc[];   /* sorted by name (strcmp order) */
extern const int sr_colors_inc_count;

#endif
