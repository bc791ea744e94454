/* vm_fbcheck.c - does the framebuffer hold exactly the PPM, converted?
 *
 *   vm_fbcheck DEV IMAGE.ppm [dither=bayer4|none] [dump=SCREEN.ppm]
 *
 * Reads the mode (FBIOGET_*), the visible screen (honouring line_length and
 * xoffset/yoffset) and the P6 image, and checks every visible pixel:
 *  1. exact: inside the image (centred; cropped around the centre if
 *     larger) the bytes equal sr_pixfmt_convert() of the PPM row with the
 *     driver's layout; outside it the screen is black (all bits 0);
 *  2. independent: each pixel decoded with the bitfields is within one
 *     quantisation step of the PPM and alpha is opaque, so a wrong channel
 *     order or shift is caught even if the converter and the sink agreed.
 * dump= writes the visible screen, decoded to RGB, as a PPM for people.
 * Prints one summary line; exit 0 if all pixels pass, 1 otherwise.
 */
#define _DEFAULT_SOURCE 1

#include <errno.h>
#include <fcntl.h>
#include <linux/fb.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include "sr_pixfmt.h"

typedef struct image {
    int w, h;
    unsigned char *rgb;
} image;

static int read_ppm(const char *path, image *im)
{
    FILE *f = fopen(path, "rb");
    int maxv, c;

    if (f == NULL)
        return -1;
    if (fscanf(f, "P6 %d %d %d", &im->w, &im->h, &maxv) != 3 || maxv != 255 ||
        im->w < 1 || im->h < 1 || im->w > 16384 || im->h > 16384) {
        fclose(f);
        return -1;
    }
    c = fgetc(f);   /* the one whitespace byte after maxval */
    (void)c;
    im->rgb = malloc((size_t)im->w * (size_t)im->h * 3u);
    if (im->rgb == NULL ||
        fread(im->rgb, 3, (size_t)im->w * (size_t)im->h, f) != (size_t)im->w * (size_t)im->h) {
        fclose(f);
        return -1;
    }
    fclose(f);
    return 0;
}

static uint32_t load(const unsigned char *p, int bytes)
{
    uint16_t h;
    uint32_t w;

    if (bytes == 2) {
        memcpy(&h, p, 2);
        return h;
    }
    memcpy(&w, p, 4);
    return w;
}

/* Channel of pixel value v scaled back to 0..255. */
static unsigned channel(uint32_t v, const sr_bitfield *f)
{
    unsigned top, q;

    if (f->length == 0)
        return 0;
    top = (1u << f->length) - 1u;
    q = (v >> f->offset) & top;
    return (q * 255u + top / 2u) / top;
}

static int near(unsigned got, unsigned want, const sr_bitfield *f)
{
    int step = f->length ? 255 / ((1 << f->length) - 1) + 1 : 256;
    int d = (int)got - (int)want;

    return d >= -step && d <= step;
}

int main(int argc, char **argv)
{
    struct fb_var_screeninfo var;
    struct fb_fix_screeninfo fix;
    sr_dither dither = SR_DITHER_BAYER4;
    const char *dump = NULL;
    unsigned char *mem, *expect;
    long exact_bad = 0, decode_bad = 0, outside_bad = 0, inside = 0;
    sr_pixfmt fmt;
    image im;
    char name[16];
    int fd, i, bytes, ix, iy, sx, sy;
    FILE *df = NULL;

    if (argc < 3) {
        fprintf(stderr, "usage: vm_fbcheck DEV IMAGE.ppm [dither=bayer4|none] [dump=FILE]\n");
        return 1;
    }
    for (i = 3; i < argc; i++) {
        if (strcmp(argv[i], "dither=none") == 0) dither = SR_DITHER_NONE;
        else if (strcmp(argv[i], "dither=bayer4") == 0) dither = SR_DITHER_BAYER4;
        else if (strncmp(argv[i], "dump=", 5) == 0) dump = argv[i] + 5;
        else { fprintf(stderr, "vm_fbcheck: unknown option %s\n", argv[i]); return 1; }
    }
    if (read_ppm(argv[2], &im) != 0) {
        fprintf(stderr, "vm_fbcheck: %s: not a readable P6 image\n", argv[2]);
        return 1;
    }
    fd = open(argv[1], O_RDONLY);
    if (fd < 0 || ioctl(fd, FBIOGET_VSCREENINFO, &var) != 0 ||
        ioctl(fd, FBIOGET_FSCREENINFO, &fix) != 0) {
        fprintf(stderr, "vm_fbcheck: %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    memset(&fmt, 0, sizeof fmt);
    fmt.bits_per_pixel = (int)var.bits_per_pixel;
    fmt.red.offset = (int)var.red.offset;       fmt.red.length = (int)var.red.length;
    fmt.green.offset = (int)var.green.offset;   fmt.green.length = (int)var.green.length;
    fmt.blue.offset = (int)var.blue.offset;     fmt.blue.length = (int)var.blue.length;
    fmt.transp.offset = (int)var.transp.offset; fmt.transp.length = (int)var.transp.length;
    if (sr_pixfmt_check(&fmt) != NULL) {
        fprintf(stderr, "vm_fbcheck: %s: layout not checkable: %s\n", argv[1],
                sr_pixfmt_check(&fmt));
        return 1;
    }
    sr_pixfmt_name(&fmt, name, sizeof name);
    bytes = sr_pixfmt_bytes(&fmt);
    mem = mmap(NULL, fix.smem_len, PROT_READ, MAP_SHARED, fd, 0);
    if (mem == MAP_FAILED) {
        fprintf(stderr, "vm_fbcheck: %s: mmap: %s\n", argv[1], strerror(errno));
        return 1;
    }
    expect = malloc((size_t)im.w * (size_t)bytes);
    if (dump != NULL && (df = fopen(dump, "wb")) != NULL)
        fprintf(df, "P6\n%u %u\n255\n", var.xres, var.yres);
    /* the placement rule of sr_fb: centred, C division */
    {
        int img_x = ((int)var.xres - im.w) / 2, img_y = ((int)var.yres - im.h) / 2;
        for (sy = 0; sy < (int)var.yres; sy++) {
            const unsigned char *line = mem + (size_t)(var.yoffset + (unsigned)sy) * fix.line_length +
                                        (size_t)var.xoffset * (size_t)bytes;
            iy = sy - img_y;
            if (iy >= 0 && iy < im.h)
                sr_pixfmt_convert(&fmt, im.rgb + (size_t)iy * (size_t)im.w * 3u, im.w, iy,
                                  dither, expect);
            for (sx = 0; sx < (int)var.xres; sx++) {
                const unsigned char *px = line + (size_t)sx * (size_t)bytes;
                uint32_t v = load(px, bytes);
                unsigned r = channel(v, &fmt.red), g = channel(v, &fmt.green),
                         b = channel(v, &fmt.blue);
                ix = sx - img_x;
                if (df != NULL) {
                    fputc((int)r, df); fputc((int)g, df); fputc((int)b, df);
                }
                if (iy < 0 || iy >= im.h || ix < 0 || ix >= im.w) {
                    outside_bad += (v != 0);
                    continue;
                }
                inside++;
                {
                    const unsigned char *want = im.rgb + ((size_t)iy * (size_t)im.w + (size_t)ix) * 3u;
                    uint32_t amask = fmt.transp.length
                        ? ((1u << fmt.transp.length) - 1u) << fmt.transp.offset : 0u;
                    if (memcmp(px, expect + (size_t)ix * (size_t)bytes, (size_t)bytes) != 0) {
                        if (exact_bad++ < 5)
                            fprintf(stderr, "vm_fbcheck: pixel %d,%d (screen %d,%d): 0x%x\n",
                                    ix, iy, sx, sy, v);
                    }
                    if (!near(r, want[0], &fmt.red) || !near(g, want[1], &fmt.green) ||
                        !near(b, want[2], &fmt.blue) || (v & amask) != amask)
                        decode_bad++;
                }
            }
        }
        printf("fbcheck %s: %ux%u+%u+%u %s line %u, image %dx%d at %d,%d: %ld pixels, "
               "%ld not exact, %ld off by more than a step, %ld stray outside\n",
               argv[1], var.xres, var.yres, var.xoffset, var.yoffset, name, fix.line_length,
               im.w, im.h, img_x, img_y, inside, exact_bad, decode_bad, outside_bad);
    }
    if (df != NULL)
        fclose(df);
    return (exact_bad || decode_bad || outside_bad || inside == 0) ? 1 : 0;
}
