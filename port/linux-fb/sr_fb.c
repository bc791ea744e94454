/* sr_fb.c - Linux fbdev sink: probe the mode, mmap, convert rows into it. */
#define _DEFAULT_SOURCE 1   /* mmap flags, ioctl */

#include "sr_fb.h"
#include "sr_errf.h"

#include <errno.h>
#include <fcntl.h>
#include <linux/fb.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#define SR_FB_MAX_SIDE 65535   /* sanity bound on image and screen sides */

struct sr_fb {
    int fd;
    uint8_t *map;            /* what mmap returned */
    size_t map_len;
    uint8_t *mem;            /* byte 0 of the framebuffer (map + page offset) */
    sr_fb_info info;
    int bytes;               /* per pixel: 2 or 4 */
    int img_w, img_h;
    int col0, cols;          /* visible image columns col0 .. col0 + cols - 1 */
    sr_dither dither;
    uint8_t *row;            /* img_w pixels in screen format */
};

/* Refuse what the converter cannot write. Returns 0 or -1 with err set. */
static int sr_fb_check_mode(const char *dev, const struct fb_fix_screeninfo *fix,
                            const struct fb_var_screeninfo *var,
                            char *err, size_t errlen)
{
    if (fix->type != FB_TYPE_PACKED_PIXELS) {
        sr_errf(err, errlen, "%s: framebuffer type %u (planar or interleaved) "
                "is not supported; need packed 16 or 32 bpp truecolor",
                dev, fix->type);
        return -1;
    }
    if (fix->visual == FB_VISUAL_PSEUDOCOLOR ||
        fix->visual == FB_VISUAL_STATIC_PSEUDOCOLOR ||
        fix->visual == FB_VISUAL_MONO01 || fix->visual == FB_VISUAL_MONO10) {
        sr_errf(err, errlen, "%s: %u bpp palette/mono format (visual %u) is not "
                "supported; need 16 or 32 bpp truecolor (set the mode first, "
                "e.g. fbset -depth 16)", dev, var->bits_per_pixel, fix->visual);
        return -1;
    }
    if (fix->visual != FB_VISUAL_TRUECOLOR) {
        sr_errf(err, errlen, "%s: visual %u at %u bpp is not supported "
                "(directcolor, FOURCC); need 16 or 32 bpp truecolor",
                dev, fix->visual, var->bits_per_pixel);
        return -1;
    }
    if (var->grayscale > 1) {
        sr_errf(err, errlen, "%s: FOURCC mode 0x%08x is not supported; need "
                "16 or 32 bpp truecolor", dev, var->grayscale);
        return -1;
    }
    if (var->bits_per_pixel != 16 && var->bits_per_pixel != 32) {
        sr_errf(err, errlen, "%s: %u bpp truecolor is not supported; need 16 "
                "or 32 bpp", dev, var->bits_per_pixel);
        return -1;
    }
    if (var->red.msb_right || var->green.msb_right || var->blue.msb_right) {
        sr_errf(err, errlen, "%s: bit-reversed channels (msb_right) are not "
                "supported", dev);
        return -1;
    }
    if (var->xres == 0 || var->yres == 0 ||
        var->xres > SR_FB_MAX_SIDE || var->yres > SR_FB_MAX_SIDE) {
        sr_errf(err, errlen, "%s: implausible resolution %ux%u", dev,
                var->xres, var->yres);
        return -1;
    }
    return 0;
}

static void sr_fb_bitfield(sr_bitfield *to, const struct fb_bitfield *from)
{
    to->offset = (int)from->offset;
    to->length = (int)from->length;
}

/* Fill fb->info from the driver's report; -1 with err on a bad layout. */
static int sr_fb_layout(sr_fb *fb, const char *dev,
                        const struct fb_fix_screeninfo *fix,
                        const struct fb_var_screeninfo *var,
                        char *err, size_t errlen)
{
    sr_fb_info *in = &fb->info;
    const char *why;
    size_t need;

    memset(in, 0, sizeof *in);
    in->fmt.bits_per_pixel = (int)var->bits_per_pixel;
    sr_fb_bitfield(&in->fmt.red, &var->red);
    sr_fb_bitfield(&in->fmt.green, &var->green);
    sr_fb_bitfield(&in->fmt.blue, &var->blue);
    sr_fb_bitfield(&in->fmt.transp, &var->transp);
    in->fmt.order = SR_ORDER_NATIVE;
    why = sr_pixfmt_check(&in->fmt);
    if (why != NULL) {
        sr_errf(err, errlen, "%s: %u bpp layout r%u:%u g%u:%u b%u:%u a%u:%u "
                "is not supported (%s)", dev, var->bits_per_pixel,
                var->red.offset, var->red.length, var->green.offset,
                var->green.length, var->blue.offset, var->blue.length,
                var->transp.offset, var->transp.length, why);
        return -1;
    }
    sr_pixfmt_name(&in->fmt, in->name, sizeof in->name);
    fb->bytes = sr_pixfmt_bytes(&in->fmt);
    in->xres = (int)var->xres;
    in->yres = (int)var->yres;
    in->xoffset = (int)var->xoffset;
    in->yoffset = (int)var->yoffset;
    /* some drivers leave line_length 0: then rows are packed */
    in->line_length = fix->line_length ? (int)fix->line_length
                                       : (int)(var->xres_virtual * (unsigned)fb->bytes);
    /* the last visible byte must lie inside the memory the driver gave */
    need = (size_t)(in->yoffset + in->yres - 1) * (size_t)in->line_length +
           (size_t)(in->xoffset + in->xres) * (size_t)fb->bytes;
    if (in->line_length < in->xres * fb->bytes || need > fix->smem_len) {
        sr_errf(err, errlen, "%s: visible area %dx%d at +%d+%d (line %d bytes) "
                "does not fit in %u bytes of video memory", dev, in->xres,
                in->yres, in->xoffset, in->yoffset, in->line_length,
                fix->smem_len);
        return -1;
    }
    return 0;
}

/* Centre the image; negative positions crop it symmetrically. */
static void sr_fb_place(sr_fb *fb)
{
    sr_fb_info *in = &fb->info;
    int end;

    in->img_x = (in->xres - fb->img_w) / 2;
    in->img_y = (in->yres - fb->img_h) / 2;
    fb->col0 = in->img_x < 0 ? -in->img_x : 0;
    end = in->xres - in->img_x;            /* first image column past the screen */
    if (end > fb->img_w)
        end = fb->img_w;
    fb->cols = end - fb->col0;
}

static uint8_t *sr_fb_rowptr(const sr_fb *fb, int sy, int sx)
{
    return fb->mem + (size_t)(fb->info.yoffset + sy) * (size_t)fb->info.line_length +
           (size_t)(fb->info.xoffset + sx) * (size_t)fb->bytes;
}

static void sr_fb_clear(sr_fb *fb)
{
    int sy;

    for (sy = 0; sy < fb->info.yres; sy++)
        memset(sr_fb_rowptr(fb, sy, 0), 0, (size_t)fb->info.xres * (size_t)fb->bytes);
}

static int sr_fb_map(sr_fb *fb, const char *dev, const struct fb_fix_screeninfo *fix,
                     char *err, size_t errlen)
{
    long page = sysconf(_SC_PAGESIZE);
    size_t lead = (page > 0) ? (size_t)(fix->smem_start % (unsigned long)page) : 0;
    void *p;

    fb->map_len = lead + fix->smem_len;
    p = mmap(NULL, fb->map_len, PROT_READ | PROT_WRITE, MAP_SHARED, fb->fd, 0);
    if (p == MAP_FAILED) {
        sr_errf(err, errlen, "%s: mmap of %zu bytes failed: %s", dev,
                fb->map_len, strerror(errno));
        return -1;
    }
    fb->map = p;
    fb->mem = fb->map + lead;   /* smem_start need not be page aligned */
    return 0;
}

int sr_fb_open(sr_fb **out, const char *dev, int img_w, int img_h,
               char *err, size_t errlen)
{
    struct fb_fix_screeninfo fix;
    struct fb_var_screeninfo var;
    sr_fb *fb;

    if (out == NULL)
        return -1;
    *out = NULL;
    if (dev == NULL || img_w < 1 || img_h < 1 ||
        img_w > SR_FB_MAX_SIDE || img_h > SR_FB_MAX_SIDE) {
        sr_errf(err, errlen, "%s: bad image size %dx%d", dev ? dev : "(null)",
                img_w, img_h);
        return -1;
    }
    fb = calloc(1, sizeof *fb);
    if (fb == NULL) {
        sr_errf(err, errlen, "%s: out of memory", dev);
        return -1;
    }
    fb->map = MAP_FAILED;
    fb->img_w = img_w;
    fb->img_h = img_h;
    fb->dither = SR_DITHER_BAYER4;
    fb->fd = open(dev, O_RDWR | O_CLOEXEC);
    if (fb->fd < 0) {
        sr_errf(err, errlen, "%s: cannot open: %s", dev, strerror(errno));
        goto fail;
    }
    if (ioctl(fb->fd, FBIOGET_FSCREENINFO, &fix) != 0) {
        sr_errf(err, errlen, "%s: FBIOGET_FSCREENINFO failed (not a framebuffer?): %s",
                dev, strerror(errno));
        goto fail;
    }
    if (ioctl(fb->fd, FBIOGET_VSCREENINFO, &var) != 0) {
        sr_errf(err, errlen, "%s: FBIOGET_VSCREENINFO failed: %s", dev,
                strerror(errno));
        goto fail;
    }
    if (sr_fb_check_mode(dev, &fix, &var, err, errlen) != 0 ||
        sr_fb_layout(fb, dev, &fix, &var, err, errlen) != 0)
        goto fail;
    fb->row = malloc((size_t)img_w * (size_t)fb->bytes);
    if (fb->row == NULL) {
        sr_errf(err, errlen, "%s: out of memory", dev);
        goto fail;
    }
    if (sr_fb_map(fb, dev, &fix, err, errlen) != 0)
        goto fail;
    sr_fb_place(fb);
    sr_fb_clear(fb);
    *out = fb;
    return 0;
fail:
    sr_fb_close(fb);
    return -1;
}

int sr_fb_write_lines(sr_fb *fb, int y, int count, const uint8_t *rgb)
{
    size_t stride;
    int i;

    if (fb == NULL || rgb == NULL || count < 0 || y < 0 || y > fb->img_h - count)
        return -1;
    stride = (size_t)fb->img_w * 3u;
    for (i = 0; i < count; i++, rgb += stride) {
        int sy = fb->info.img_y + y + i;
        if (sy < 0 || sy >= fb->info.yres || fb->cols <= 0)
            continue;
        /* the whole row, so the dither stays keyed by image x */
        sr_pixfmt_convert(&fb->info.fmt, rgb, fb->img_w, y + i, fb->dither, fb->row);
        memcpy(sr_fb_rowptr(fb, sy, fb->info.img_x + fb->col0),
               fb->row + (size_t)fb->col0 * (size_t)fb->bytes,
               (size_t)fb->cols * (size_t)fb->bytes);
    }
    return 0;
}

void sr_fb_set_dither(sr_fb *fb, sr_dither dither)
{
    if (fb != NULL)
        fb->dither = dither;
}

void sr_fb_get_info(const sr_fb *fb, sr_fb_info *info)
{
    if (fb != NULL && info != NULL)
        *info = fb->info;
}

void sr_fb_close(sr_fb *fb)
{
    if (fb == NULL)
        return;
    if (fb->map != MAP_FAILED && fb->map != NULL)
        munmap(fb->map, fb->map_len);
    if (fb->fd >= 0)
        close(fb->fd);
    free(fb->row);
    free(fb);
}
