/* sr_png.h - PNG output for the host CLI, through libpng (Debian
 * libpng-dev). The rows arrive one at a time, in order, as they are
 * rendered, and are compressed as they come: the image is never held whole.
 * The encoded bytes leave through a write callback (the CLI's sr_output,
 * so a PNG follows the same atomic-replace rules as a PPM).
 *
 * Built without libpng (SR_HAVE_PNG undefined), sr_png_built() is 0 and
 * sr_png_open() fails with a message naming the package. */
#ifndef SR_PNG_H
#define SR_PNG_H

#include <stddef.h>
#include <stdint.h>

/* Where encoded bytes go; returns 0, or non-zero to abort the image. */
typedef int (*sr_png_write_fn)(void *user, const void *data, size_t n);

typedef struct sr_png sr_png;

/* What a scanray without libpng says when asked for a PNG. */
#define SR_PNG_NOT_BUILT \
    "PNG support was not built into this scanray (install the Debian package libpng-dev and rebuild)"

/* 1 when this scanray can write PNG. */
int sr_png_built(void);

/* Start an 8-bit RGB image of width x height. gamma_milli is the CLI's
 * --gamma (0: sRGB, written as POV-Ray 3.7 does: an sRGB chunk and gAMA
 * 1/2.2; otherwise gAMA 1/G). Writes the signature and header chunks.
 * Returns NULL with a message in err on failure. */
sr_png *sr_png_open(int width, int height, unsigned gamma_milli,
                    sr_png_write_fn write, void *user, char *err, size_t errlen);

/* One row of width*3 bytes RGB888, top to bottom. Returns 0 or -1. */
int sr_png_row(sr_png *p, const uint8_t *rgb);

/* ok: finish the image (the last IDAT and IEND); then free everything.
 * !ok: only free. Returns 0, or -1 if finishing failed. NULL is allowed. */
int sr_png_close(sr_png *p, int ok);

#endif
