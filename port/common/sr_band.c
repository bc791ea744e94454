/* sr_band.c - rows into caller-owned band buffers, flushed band by band. */
#include "sr_band.h"

size_t sr_band_bytes(int width, int rows_per_band, int bytes_per_pixel)
{
    if (width <= 0 || rows_per_band <= 0 || bytes_per_pixel <= 0)
        return 0;
    return (size_t)width * (size_t)rows_per_band * (size_t)bytes_per_pixel;
}

static size_t sr_band_row_bytes(const sr_band_sink *b)
{
    return (size_t)b->width * (size_t)b->bytes_per_pixel;
}

/* Wait for buffer i's transfer, if one may be running. */
static void sr_band_wait(sr_band_sink *b, int i)
{
    if (b->pending[i] && b->wait)
        b->wait(b->user, b->buf[i]);
    b->pending[i] = 0;
}

/* Hand the current band to flush and move to the other buffer (if any). */
static int sr_band_flush(sr_band_sink *b)
{
    int i = b->cur;
    if (b->rows_in_band == 0)
        return 0;
    if (b->buf[1])
        sr_band_wait(b, 1 - i);           /* one transfer at a time, in order */
    b->bands++;
    if (b->flush && b->flush(b->user, b->band_y, b->rows_in_band, b->buf[i])) {
        b->failed = 1;                    /* a failed start is not waited for */
        return 1;
    }
    b->pending[i] = 1;
    b->rows_in_band = 0;
    if (b->buf[1])
        b->cur = 1 - i;
    return 0;
}

static int sr_band_begin(void *user, int width, int height, int y0, int y1)
{
    sr_band_sink *b = user;
    (void)height;
    (void)y1;
    b->width = width;
    b->band_y = y0;
    if (!b->buf[0] || b->rows_per_band < 1 || (!b->convert && b->bytes_per_pixel != 3) ||
        sr_band_bytes(width, b->rows_per_band, b->bytes_per_pixel) == 0 ||
        sr_band_bytes(width, b->rows_per_band, b->bytes_per_pixel) > b->buf_size) {
        b->failed = 1;
        return 1;
    }
    return 0;
}

static int sr_band_lines(void *user, int y, int count, const uint8_t *rgb)
{
    sr_band_sink *b = user;
    size_t in_bytes = (size_t)b->width * 3u, out_bytes = sr_band_row_bytes(b);
    int r;
    for (r = 0; r < count; r++, y++, rgb += in_bytes) {
        uint8_t *dst;
        if (b->rows_in_band == 0) {
            sr_band_wait(b, b->cur);      /* its previous band has left */
            b->band_y = y;
        }
        dst = b->buf[b->cur] + (size_t)b->rows_in_band * out_bytes;
        if (b->convert) {
            b->convert(rgb, b->width, y, b->dither, dst);
        } else {
            size_t i;
            for (i = 0; i < in_bytes; i++)
                dst[i] = rgb[i];
        }
        if (++b->rows_in_band == b->rows_per_band && sr_band_flush(b))
            return 1;
    }
    return 0;
}

/* The last, shorter band, then every transfer waited for: when sr_render
 * returns, the buffers are free. */
static void sr_band_end(void *user, sr_status status)
{
    sr_band_sink *b = user;
    if (status == SR_OK && !b->failed)
        sr_band_flush(b);
    sr_band_wait(b, 0);
    sr_band_wait(b, 1);
}

void sr_band_sink_bind(sr_band_sink *band, sr_sink *sink)
{
    band->width = 0;
    band->cur = 0;
    band->band_y = 0;
    band->rows_in_band = 0;
    band->pending[0] = band->pending[1] = 0;
    band->bands = 0;
    band->failed = 0;
    sink->user = band;
    sink->begin = sr_band_begin;
    sink->lines = sr_band_lines;
    sink->end = sr_band_end;
    sink->progress = 0;
}
