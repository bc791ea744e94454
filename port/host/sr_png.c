/* sr_png.c - PNG output through libpng, one row at a time (see sr_png.h).
 *
 * libpng reports errors by longjmp to the setjmp of the call that failed,
 * so every entry point below sets its own. The write callback hands bytes
 * to the CLI's output stream; a failed write becomes a libpng error. The
 * file holds no time stamp: the same render gives the same bytes. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sr_png.h"

#ifdef SR_HAVE_PNG

#include <png.h>

#include "scanray/scanray.h"

struct sr_png {
    png_structp png;
    png_infop info;
    sr_png_write_fn write;
    void *user;
    int height, rows;
    char msg[128];            /* libpng's last error */
};

int sr_png_built(void)
{
    return 1;
}

static void sr_png_on_error(png_structp png, png_const_charp msg)
{
    sr_png *p = png_get_error_ptr(png);
    snprintf(p->msg, sizeof p->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void sr_png_on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;                /* nothing we write can warn; stay quiet */
}

static void sr_png_on_write(png_structp png, png_bytep data, size_t n)
{
    sr_png *p = png_get_io_ptr(png);
    if (p->write(p->user, data, n) != 0) {
        char msg[96];
        snprintf(msg, sizeof msg, "write failed: %s", strerror(errno));
        png_error(png, msg);
    }
}

static void sr_png_on_flush(png_structp png)
{
    (void)png;                /* sr_output flushes streams itself */
}

/* The file gamma, as POV-Ray 3.7 writes it: sRGB output gets an sRGB chunk
 * (perceptual intent) and gAMA 45455 (1/2.2); an output gamma G gets
 * gAMA 1/G, in libpng's units of 1/100000. */
static void sr_png_set_gamma(sr_png *p, unsigned gamma_milli)
{
    if (gamma_milli == 0) {
        png_set_sRGB(p->png, p->info, PNG_sRGB_INTENT_PERCEPTUAL);
        png_set_gAMA_fixed(p->png, p->info, 45455);
    } else {
        png_set_gAMA_fixed(p->png, p->info,
                           (png_fixed_point)((100000000u + gamma_milli / 2u) / gamma_milli));
    }
}

/* The signature and the header chunks; 0, or -1 with p->msg set. */
static int sr_png_start(sr_png *p, int width, int height, unsigned gamma_milli)
{
    png_text text;
    if (setjmp(png_jmpbuf(p->png)))
        return -1;
    png_set_write_fn(p->png, p, sr_png_on_write, sr_png_on_flush);
    png_set_IHDR(p->png, p->info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    sr_png_set_gamma(p, gamma_milli);
    memset(&text, 0, sizeof text);
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = (png_charp) "Software";
    text.text = (png_charp) "scanray " SR_VERSION_STRING;
    png_set_text(p->png, p->info, &text, 1);
    png_write_info(p->png, p->info);
    return 0;
}

sr_png *sr_png_open(int width, int height, unsigned gamma_milli,
                    sr_png_write_fn write, void *user, char *err, size_t errlen)
{
    sr_png *p = calloc(1, sizeof *p);
    if (!p) {
        snprintf(err, errlen, "PNG: out of memory");
        return NULL;
    }
    p->write = write;
    p->user = user;
    p->height = height;
    p->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, p, sr_png_on_error, sr_png_on_warning);
    if (p->png)
        p->info = png_create_info_struct(p->png);
    if (!p->png || !p->info) {
        snprintf(err, errlen, "PNG: out of memory");
        sr_png_close(p, 0);
        return NULL;
    }
    if (sr_png_start(p, width, height, gamma_milli) != 0) {
        snprintf(err, errlen, "PNG: %s", p->msg);
        sr_png_close(p, 0);
        return NULL;
    }
    return p;
}

int sr_png_row(sr_png *p, const uint8_t *rgb)
{
    if (p->rows >= p->height)
        return -1;
    if (setjmp(png_jmpbuf(p->png)))
        return -1;
    png_write_row(p->png, rgb);
    p->rows++;
    return 0;
}

/* The last IDAT and IEND; 0 or -1. */
static int sr_png_finish(sr_png *p)
{
    if (p->rows != p->height)
        return -1;
    if (setjmp(png_jmpbuf(p->png)))
        return -1;
    png_write_end(p->png, p->info);
    return 0;
}

int sr_png_close(sr_png *p, int ok)
{
    int rc = 0;
    if (!p)
        return 0;
    if (ok && p->png && p->info)
        rc = sr_png_finish(p);
    if (p->png)
        png_destroy_write_struct(&p->png, p->info ? &p->info : NULL);
    free(p);
    return rc;
}

#else /* no libpng: the CLI still builds and says what is missing */

int sr_png_built(void)
{
    return 0;
}

sr_png *sr_png_open(int width, int height, unsigned gamma_milli,
                    sr_png_write_fn write, void *user, char *err, size_t errlen)
{
    (void)width;
    (void)height;
    (void)gamma_milli;
    (void)write;
    (void)user;
    snprintf(err, errlen, SR_PNG_NOT_BUILT);
    return NULL;
}

int sr_png_row(sr_png *p, const uint8_t *rgb)
{
    (void)p;
    (void)rgb;
    return -1;
}

int sr_png_close(sr_png *p, int ok)
{
    (void)p;
    (void)ok;
    return 0;
}

#endif
