/* sr_band.h - the core's scanlines gathered into N-row bands in buffers the
 * caller owns, LVGL's partial-buffer contract: the display driver gets one
 * band at a time (flush), and with two buffers the next band is rendered
 * while the previous one is still being sent (a DMA transfer, an SPI FIFO).
 *
 *     static uint8_t band_a[8 * 320 * 2], band_b[8 * 320 * 2];
 *     sr_band_sink band = { { band_a, band_b }, sizeof band_a, 8, 2,
 *                           sr_pixfmt_rgb565be, SR_DITHER_BAYER4,
 *                           lcd_start_dma, lcd_wait_dma, &lcd };
 *     sr_sink sink;
 *     sr_band_sink_bind(&band, &sink);
 *     st = sr_render(ctx, &sink, 0, height, NULL);
 *     if (st != SR_OK || band.failed) ...
 *
 * It is a plain sr_sink (no core change): the core hands over each row as it
 * is rendered; the row is converted into its place in the current band; a
 * full band (and the last, shorter one) goes to flush. flush may return
 * while the transfer is still running: wait(buffer) is called before that
 * buffer is written again and before the next flush starts (at most one
 * transfer runs, bands leave in order), and for every buffer before
 * sr_render returns. The bytes sent do not depend on the band
 * height or the number of buffers: conversion is keyed by the pixel's
 * (x, y) alone (sr_pixfmt.h).
 *
 * No allocation, no globals, no libc: fits a bare-metal port.
 */
#ifndef SR_BAND_H
#define SR_BAND_H

#include <stddef.h>
#include <stdint.h>

#include "scanray/scanray.h"
#include "sr_pixfmt.h"

/* One row of RGB888 to the display's format: sr_pixfmt_rgb565be,
 * sr_pixfmt_rgb565le and sr_pixfmt_gray8 have this shape. */
typedef void (*sr_band_convert_fn)(const uint8_t *rgb, int width, int y, sr_dither dither,
                                   uint8_t *dst);

typedef struct sr_band_sink {
    /* set by the caller */
    uint8_t *buf[2];           /* buf[0], and buf[1] to overlap (NULL: one buffer) */
    size_t buf_size;           /* bytes of each buffer: >= sr_band_bytes(...) */
    int rows_per_band;         /* N >= 1 */
    int bytes_per_pixel;       /* of the converted pixels: 2 (565), 1 (gray8), 3 (RGB888) */
    sr_band_convert_fn convert; /* NULL: the RGB888 rows as they are (bytes_per_pixel 3) */
    sr_dither dither;          /* passed to convert */
    /* start sending rows y .. y+rows-1 (rows * width * bytes_per_pixel bytes);
     * non-zero aborts the render (SR_ERR_ABORTED) */
    int (*flush)(void *user, int y, int rows, const uint8_t *band);
    /* block until the transfer of `band` has ended; NULL: flush sends
     * synchronously */
    void (*wait)(void *user, const uint8_t *band);
    void *user;                /* passed to flush and wait */

    /* state: set by sr_band_sink_bind and the render */
    int width;                 /* from the render's begin */
    int cur;                   /* the buffer being filled: 0 or 1 */
    int band_y;                /* image row of the current band's first row */
    int rows_in_band;          /* rows converted into it so far */
    int pending[2];            /* a flush of buf[i] may still be running */
    int bands;                 /* bands flushed */
    int failed;                /* a flush failed, or the buffer was too small */
} sr_band_sink;

/* Bytes one band buffer needs. */
size_t sr_band_bytes(int width, int rows_per_band, int bytes_per_pixel);

/* Reset band's state and point sink (begin, lines, end) at it. A render
 * whose band does not fit buf_size is aborted at begin with failed set. */
void sr_band_sink_bind(sr_band_sink *band, sr_sink *sink);

#endif
