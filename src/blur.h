/* blur.h - POV-Ray's adaptive stop of a pixel's focal-blur samples
 * (camera confidence and variance). */
#ifndef SR_BLUR_H
#define SR_BLUR_H

#include <stdint.h>
#include "scene.h"

/* The per-channel sums of a pixel's samples, each colour quantised to
 * 2^-12 and clamped to [-16, 16] (so |q| <= 2^16). With n <= 16383 < 2^14
 * samples: |s1| < 2^30, s1^2 < 2^60, s2 < 2^46, n s2 < 2^60: every product
 * of the test below fits a 64-bit integer, and the test is integer-exact
 * (the same decisions on every architecture, float or fixed). */
typedef struct sr_blur_stat {
    int64_t s1[3];
    uint64_t s2[3];
} sr_blur_stat;

/* At load: the chi-square constants of cam->confidence (sets cam->blur_z,
 * cam->blur_chi_last). */
void sr_blur_prepare(sr_camera *cam);

/* Samples in batch `level` (0, 1, ...): POV-Ray's hex-grid batch list for
 * the sample count, then batches of 4. */
int sr_blur_batch(const sr_camera *cam, int level);

void sr_blur_stat_add(sr_blur_stat *s, sr_rgb c);

/* After a batch, nr samples taken: 1 if the pixel may stop (POV-Ray: at
 * least the minimum samples, and each channel's variance of the mean below
 * the confidence threshold for nr samples). */
int sr_blur_done(const sr_camera *cam, const sr_blur_stat *s, int nr);

/* Radical inverse of k in a small prime base, as a 32-bit fraction. */
uint32_t sr_blur_radical(uint32_t k, uint32_t base);

#endif
