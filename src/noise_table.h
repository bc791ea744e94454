/* noise_table.h - POV-Ray's noise lattice values (noise_table.c). */
#ifndef SR_NOISE_TABLE_H
#define SR_NOISE_TABLE_H

#include "scanray/sr_real.h"

#define SR_NOISE_VALUES 267
extern const sr_real sr_noise_values[SR_NOISE_VALUES];

#endif
