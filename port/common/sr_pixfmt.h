/* sr_pixfmt.h - convert one RGB888 scanline to a display's pixel format.
 *
 * Pure functions: no allocation, no globals, no I/O. Every function takes
 * the row as the core hands it to a sink (width RGB888 pixels) plus the
 * row's y, because ordered dithering is keyed by the pixel's (x, y) alone:
 * a pixel's output never depends on which other rows were converted, or in
 * what order, so a band-by-band render gives the same bytes as a whole one.
 *
 * x is the index of the pixel in the row (0 = rgb[0..2]), in image
 * coordinates: a sink that crops the row must convert the whole row (or
 * pass the cropped start's pixels knowing their x is shifted).
 */
#ifndef SR_PIXFMT_H
#define SR_PIXFMT_H

#include <stddef.h>
#include <stdint.h>

/* How to reduce 8-bit channels to fewer bits. */
typedef enum sr_dither {
    SR_DITHER_NONE = 0,   /* round to the nearest level */
    SR_DITHER_BAYER4      /* 4x4 ordered (Bayer) dither keyed by (x & 3, y & 3) */
} sr_dither;

/* Byte order of one pixel in memory. */
typedef enum sr_byteorder {
    SR_ORDER_NATIVE = 0,  /* the CPU's order: what Linux framebuffers use */
    SR_ORDER_LE,
    SR_ORDER_BE           /* most significant byte first: SPI panels (ST7789) */
} sr_byteorder;

/* One channel inside a pixel value: bits offset .. offset+length-1, the
 * same meaning as struct fb_bitfield. length 0 = channel absent. */
typedef struct sr_bitfield {
    int offset;
    int length;           /* 0..8 (wider channels are not supported) */
} sr_bitfield;

/* A truecolor pixel layout: what FBIOGET_VSCREENINFO reports. */
typedef struct sr_pixfmt {
    int bits_per_pixel;   /* 16 or 32 */
    sr_bitfield red, green, blue;
    sr_bitfield transp;   /* alpha; if present it is written fully opaque */
    sr_byteorder order;
} sr_pixfmt;

/* Common layouts (in bit terms of the pixel value, most significant first):
 * RGB565   r 11..15, g 5..10, b 0..4      BGR565   b 11..15, g 5..10, r 0..4
 * XRGB8888 r 16..23, g 8..15, b 0..7      RGBA8888 r 24..31, ..., a 0..7 */
#define SR_PIXFMT_RGB565   { 16, { 11, 5 }, { 5, 6 }, {  0, 5 }, { 0, 0 }, SR_ORDER_NATIVE }
#define SR_PIXFMT_BGR565   { 16, {  0, 5 }, { 5, 6 }, { 11, 5 }, { 0, 0 }, SR_ORDER_NATIVE }
#define SR_PIXFMT_XRGB8888 { 32, { 16, 8 }, { 8, 8 }, {  0, 8 }, { 0, 0 }, SR_ORDER_NATIVE }
#define SR_PIXFMT_RGBA8888 { 32, { 24, 8 }, { 16, 8 }, { 8, 8 }, { 0, 8 }, SR_ORDER_NATIVE }

/* 0 if fmt can be converted to: 16 or 32 bpp, every channel 0..8 bits
 * wide and inside the pixel, no two channels overlapping, at least one of
 * red/green/blue present. Otherwise a short static reason ("channel wider
 * than 8 bits", ...). Never NULL on failure. */
const char *sr_pixfmt_check(const sr_pixfmt *fmt);

/* A name for the layout, channels from the most significant bit down,
 * unused bits as X, DRM style: "BGR565", "XRGB8888", "ABGR8888". On
 * little-endian memory the letters read right to left: ABGR8888 is the
 * byte sequence R, G, B, A. len >= 16 holds any valid format. */
void sr_pixfmt_name(const sr_pixfmt *fmt, char *buf, unsigned len);

/* Bytes per pixel of a (checked) format: 2 or 4. */
int sr_pixfmt_bytes(const sr_pixfmt *fmt);

/* Quantise one 8-bit value v to `bits` bits (1..8) at pixel (x, y).
 * Exposed for tests and for sinks with other layouts. 0 maps to 0 and
 * 255 to the top level with either dither mode. */
unsigned sr_pixfmt_quantize(unsigned v, int bits, int x, int y, sr_dither dither);

/* Convert width pixels of row y to fmt; dst receives width * bytes.
 * fmt must have passed sr_pixfmt_check (otherwise nothing is written). */
void sr_pixfmt_convert(const sr_pixfmt *fmt, const uint8_t *rgb, int width,
                       int y, sr_dither dither, void *dst);

/* Convenience forms. dst: width * 2 bytes (565) or width bytes (gray8). */
void sr_pixfmt_rgb565be(const uint8_t *rgb, int width, int y, sr_dither dither,
                        uint8_t *dst);
void sr_pixfmt_rgb565le(const uint8_t *rgb, int width, int y, sr_dither dither,
                        uint8_t *dst);
/* Luma (BT.601 weights 0.299/0.587/0.114 in 8.8 fixed point); the
 * fraction is dithered away or rounded. */
void sr_pixfmt_gray8(const uint8_t *rgb, int width, int y, sr_dither dither,
                     uint8_t *dst);
/* 4-bit grey, two pixels a byte, the left (even x) pixel in the high
 * nibble: what SSD0323-class OLED controllers take (16 grey levels).
 * dst: (width + 1) / 2 bytes; an odd width leaves the last low nibble 0.
 * Level = luma (gray8's weights, in 8.8) * 15 / 65280, dithered with the
 * 4x4 Bayer thresholds or rounded; 0 -> 0 and white -> 15 either way. */
void sr_pixfmt_gray4(const uint8_t *rgb, int width, int y, sr_dither dither,
                     uint8_t *dst);
size_t sr_pixfmt_gray4_bytes(int width);   /* (width + 1) / 2; 0 for width < 1 */

#endif
