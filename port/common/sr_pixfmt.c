/* sr_pixfmt.c - RGB888 scanline to 565 / gray / any 16- or 32-bit layout. */
#include "sr_pixfmt.h"

#include <stddef.h>
#include <string.h>

/* 4x4 Bayer matrix, ranks 0..15. Neighbouring ranks are far apart, so a
 * flat area turns into a fine, even pattern rather than blobs. */
static const uint8_t sr_bayer4[4][4] = {
    {  0,  8,  2, 10 },
    { 12,  4, 14,  6 },
    {  3, 11,  1,  9 },
    { 15,  7, 13,  5 },
};

/* Threshold of pixel (x, y) in 0..255: ranks spread evenly over one
 * quantisation step, (2 * rank + 1) / 32 of it, so the average output over
 * a 4x4 tile equals the input (no brightness shift). */
static unsigned sr_threshold(int x, int y)
{
    unsigned rank = sr_bayer4[(unsigned)y & 3u][(unsigned)x & 3u];
    return (2u * rank + 1u) * 255u / 32u;   /* 7 .. 247 */
}

unsigned sr_pixfmt_quantize(unsigned v, int bits, int x, int y, sr_dither dither)
{
    unsigned top;

    if (v > 255u)
        v = 255u;
    if (bits >= 8)
        return v;
    if (bits <= 0)
        return 0u;
    top = (1u << bits) - 1u;
    /* v * top / 255 is the exact level; adding a threshold below 255 and
     * flooring keeps 0 -> 0 and 255 -> top (255 * top + 247 < 256 * top
     * for top >= 1). Rounding adds half a step instead. */
    if (dither == SR_DITHER_NONE)
        return (v * top + 127u) / 255u;
    return (v * top + sr_threshold(x, y)) / 255u;
}

static uint32_t sr_mask(const sr_bitfield *f)
{
    if (f->length <= 0)
        return 0u;
    return (uint32_t)(((uint64_t)1 << f->length) - 1u) << f->offset;
}

const char *sr_pixfmt_check(const sr_pixfmt *fmt)
{
    const sr_bitfield *ch[4];
    uint32_t used = 0u;
    int i;

    if (fmt == NULL)
        return "no format";
    if (fmt->bits_per_pixel != 16 && fmt->bits_per_pixel != 32)
        return "bits per pixel is not 16 or 32";
    ch[0] = &fmt->red;
    ch[1] = &fmt->green;
    ch[2] = &fmt->blue;
    ch[3] = &fmt->transp;
    for (i = 0; i < 4; i++) {
        uint32_t m;
        if (ch[i]->length < 0 || ch[i]->offset < 0)
            return "negative channel offset or length";
        if (ch[i]->length == 0)
            continue;
        if (ch[i]->length > 8)
            return "channel wider than 8 bits";
        if (ch[i]->offset + ch[i]->length > fmt->bits_per_pixel)
            return "channel outside the pixel";
        m = sr_mask(ch[i]);
        if (used & m)
            return "channels overlap";
        used |= m;
    }
    if (fmt->red.length == 0 && fmt->green.length == 0 && fmt->blue.length == 0)
        return "no color channel";
    if (fmt->order != SR_ORDER_NATIVE && fmt->order != SR_ORDER_LE &&
        fmt->order != SR_ORDER_BE)
        return "unknown byte order";
    return NULL;
}

/* Which channel owns bit b: 'R', 'G', 'B', 'A' or 'X' (none). */
static char sr_owner(const sr_pixfmt *fmt, int b)
{
    uint32_t bit = (uint32_t)1 << b;
    if (sr_mask(&fmt->red) & bit)
        return 'R';
    if (sr_mask(&fmt->green) & bit)
        return 'G';
    if (sr_mask(&fmt->blue) & bit)
        return 'B';
    if (sr_mask(&fmt->transp) & bit)
        return 'A';
    return 'X';
}

void sr_pixfmt_name(const sr_pixfmt *fmt, char *buf, unsigned len)
{
    char letters[33], sizes[33];
    int nl = 0, b;
    unsigned i = 0;

    if (buf == NULL || len == 0)
        return;
    buf[0] = '\0';
    if (sr_pixfmt_check(fmt) != NULL)
        return;
    /* runs of bits with one owner, most significant first */
    for (b = fmt->bits_per_pixel - 1; b >= 0;) {
        char who = sr_owner(fmt, b);
        int run = 0;
        while (b >= 0 && sr_owner(fmt, b) == who) {
            run++;
            b--;
        }
        letters[nl] = who;
        sizes[nl] = (char)(run < 10 ? '0' + run : '+');   /* '+': 10+ unused bits */
        nl++;
    }
    for (b = 0; b < nl && i + 1 < len; b++)
        buf[i++] = letters[b];
    for (b = 0; b < nl && i + 1 < len; b++)
        buf[i++] = sizes[b];
    buf[i] = '\0';
}

int sr_pixfmt_bytes(const sr_pixfmt *fmt)
{
    return fmt->bits_per_pixel / 8;
}

/* Store one pixel value of `bytes` bytes (2 or 4) in the given order. */
static void sr_store(uint8_t *p, uint32_t v, int bytes, sr_byteorder order)
{
    int i;

    if (order == SR_ORDER_NATIVE) {
        if (bytes == 2) {
            uint16_t h = (uint16_t)v;
            memcpy(p, &h, 2);
        } else {
            memcpy(p, &v, 4);
        }
        return;
    }
    for (i = 0; i < bytes; i++) {
        int shift = (order == SR_ORDER_LE) ? 8 * i : 8 * (bytes - 1 - i);
        p[i] = (uint8_t)(v >> shift);
    }
}

void sr_pixfmt_convert(const sr_pixfmt *fmt, const uint8_t *rgb, int width,
                       int y, sr_dither dither, void *dst)
{
    uint8_t *out = dst;
    uint32_t alpha;
    int bytes, x;

    if (sr_pixfmt_check(fmt) != NULL)
        return;
    bytes = sr_pixfmt_bytes(fmt);
    alpha = sr_mask(&fmt->transp);          /* opaque: all alpha bits set */
    for (x = 0; x < width; x++, rgb += 3, out += bytes) {
        uint32_t v = alpha;
        if (fmt->red.length)
            v |= (uint32_t)sr_pixfmt_quantize(rgb[0], fmt->red.length, x, y, dither)
                 << fmt->red.offset;
        if (fmt->green.length)
            v |= (uint32_t)sr_pixfmt_quantize(rgb[1], fmt->green.length, x, y, dither)
                 << fmt->green.offset;
        if (fmt->blue.length)
            v |= (uint32_t)sr_pixfmt_quantize(rgb[2], fmt->blue.length, x, y, dither)
                 << fmt->blue.offset;
        sr_store(out, v, bytes, fmt->order);
    }
}

void sr_pixfmt_rgb565be(const uint8_t *rgb, int width, int y, sr_dither dither,
                        uint8_t *dst)
{
    sr_pixfmt f = SR_PIXFMT_RGB565;
    f.order = SR_ORDER_BE;
    sr_pixfmt_convert(&f, rgb, width, y, dither, dst);
}

void sr_pixfmt_rgb565le(const uint8_t *rgb, int width, int y, sr_dither dither,
                        uint8_t *dst)
{
    sr_pixfmt f = SR_PIXFMT_RGB565;
    f.order = SR_ORDER_LE;
    sr_pixfmt_convert(&f, rgb, width, y, dither, dst);
}

void sr_pixfmt_gray8(const uint8_t *rgb, int width, int y, sr_dither dither,
                     uint8_t *dst)
{
    int x;

    for (x = 0; x < width; x++, rgb += 3) {
        /* 77 + 150 + 29 = 256: luma in 8.8 fixed point, 0 .. 65280 */
        unsigned l = 77u * rgb[0] + 150u * rgb[1] + 29u * rgb[2];
        /* the rank times 16 plus 8 spreads 16 thresholds over the 256
         * fraction values; the sum stays below 65536 */
        unsigned t = (dither == SR_DITHER_NONE)
                         ? 128u
                         : sr_bayer4[(unsigned)y & 3u][(unsigned)x & 3u] * 16u + 8u;
        dst[x] = (uint8_t)((l + t) >> 8);
    }
}

size_t sr_pixfmt_gray4_bytes(int width)
{
    return width < 1 ? 0u : ((size_t)width + 1u) / 2u;
}

void sr_pixfmt_gray4(const uint8_t *rgb, int width, int y, sr_dither dither,
                     uint8_t *dst)
{
    int x;

    for (x = 0; x < width; x++, rgb += 3) {
        /* luma in 8.8 as gray8: 0 .. 65280 (= 255 * 256) */
        uint32_t l = 77u * rgb[0] + 150u * rgb[1] + 29u * rgb[2];
        /* l * 15 / 65280 is the exact level; a threshold in 0 .. 65279
         * added before the floor dithers (rank r: (2r + 1) / 32 of a
         * step, as sr_pixfmt_quantize), half a step rounds. The sum
         * stays below 16 * 65280, so white gives 15. */
        uint32_t t = (dither == SR_DITHER_NONE)
                         ? 32640u
                         : (2u * sr_bayer4[(unsigned)y & 3u][(unsigned)x & 3u] + 1u) * 65280u / 32u;
        unsigned level = (unsigned)((l * 15u + t) / 65280u);
        if (x & 1)
            dst[x >> 1] = (uint8_t)(dst[x >> 1] | level);
        else
            dst[x >> 1] = (uint8_t)(level << 4);
    }
}
