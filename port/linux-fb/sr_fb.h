/* sr_fb.h - a Linux framebuffer (/dev/fbN) as a scanline sink.
 *
 *     sr_fb *fb;
 *     char err[256];
 *     if (sr_fb_open(&fb, "/dev/fb0", 320, 240, err, sizeof err) != 0)
 *         die(err);                 // names the device and the reason
 *     ... sink.lines = rows -> sr_fb_write_lines(fb, y, count, rgb)
 *     sr_fb_close(fb);
 *
 * The image is centred on the visible screen; an image larger than the
 * screen is cropped around its centre. The rest of the visible screen is
 * cleared to black at open. The driver's reported layout is honoured:
 * line_length, the panning offsets xoffset/yoffset and the red/green/blue
 * (and transp) bit offsets and lengths. 16 and 32 bpp truecolor only;
 * palettes, planar and FOURCC modes are refused with an error.
 *
 * If the kernel's framebuffer console (fbcon) is bound to the device, it
 * keeps drawing (its blinking cursor, kernel messages) over the image: a
 * kiosk unbinds it (echo 0 > /sys/class/vtconsole/vtconN/bind) or puts the
 * VT in KD_GRAPHICS mode. sr_fb leaves that policy to its caller.
 */
#ifndef SR_FB_H
#define SR_FB_H

#include <stddef.h>
#include <stdint.h>

#include "sr_pixfmt.h"

typedef struct sr_fb sr_fb;

/* Where and how the image lands: filled by sr_fb_get_info(). */
typedef struct sr_fb_info {
    int xres, yres;          /* visible screen */
    int xoffset, yoffset;    /* visible screen's origin in the virtual one */
    int line_length;         /* bytes from one screen row to the next */
    int img_x, img_y;        /* screen position of image pixel (0,0); < 0 when cropped */
    sr_pixfmt fmt;           /* as the driver reports it, native byte order */
    char name[16];           /* sr_pixfmt_name(), e.g. "BGR565" */
} sr_fb_info;

/* Open dev (e.g. "/dev/fb0") for an img_w x img_h image. On success returns
 * 0 and *out; on failure returns -1, *out = NULL and err (if not NULL)
 * holds one line naming the device: open, ioctl or mmap failing (with
 * strerror) or an unsupported format (naming the format). */
int sr_fb_open(sr_fb **out, const char *dev, int img_w, int img_h,
               char *err, size_t errlen);

/* Write `count` rows of img_w * 3 bytes (RGB888) starting at image row y.
 * Rows outside the screen are skipped. Returns 0, or -1 if the rows are
 * not inside the image (nothing is written then). */
int sr_fb_write_lines(sr_fb *fb, int y, int count, const uint8_t *rgb);

/* Ordered dithering for channels narrower than 8 bits: on by default
 * (SR_DITHER_BAYER4, keyed by image x, y); it changes nothing at 32 bpp. */
void sr_fb_set_dither(sr_fb *fb, sr_dither dither);

void sr_fb_get_info(const sr_fb *fb, sr_fb_info *info);

/* Unmap and close. NULL is ignored. */
void sr_fb_close(sr_fb *fb);

#endif
