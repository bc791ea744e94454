/* sr_psnr.c - compare two binary PPM images: PSNR, RMSE, largest difference.
 *
 *     sr_psnr [--min DB] A.ppm B.ppm
 *
 * Prints one line
 *
 *     psnr=<dB> rmse=<value> maxdiff=<n> differing=<count>
 *
 * where the error is taken over all channels of all pixels (R, G and B
 * alike, as ImageMagick's `compare -metric PSNR` does):
 *
 *     RMSE = sqrt( sum (a - b)^2 / (3 * width * height) )
 *     PSNR = 20 * log10(255 / RMSE)          ("inf" when the images are equal)
 *
 * maxdiff is the largest |a - b| of any channel (0..255) and differing the
 * number of pixels with at least one channel that differs.
 *
 * Exit status: 0 = compared (and PSNR >= DB when --min is given),
 *              1 = PSNR below --min,
 *              2 = usage error, unreadable or malformed file, size mismatch.
 *
 * Input: binary PPM ("P6") with maxval 255, as POV-Ray 3.7 and scanray write
 * it. '#' comments are allowed between header fields (POV-Ray writes several).
 * Hosted C99, no dependencies beyond libc and libm.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PSNR_PEAK 255.0   /* the largest sample value of an 8-bit channel */
#define MAX_SIDE 65535L   /* refuse absurd sizes before allocating */

typedef struct image {
    const char *name;     /* file name, for error messages */
    long width, height;
    unsigned char *rgb;   /* width * height * 3 bytes */
} image;

static int fail(const char *name, const char *what)
{
    fprintf(stderr, "sr_psnr: %s: %s\n", name, what);
    return 0;
}

/* Skip whitespace and '#' comments (to end of line) in the header. */
static int skip_space(FILE *f)
{
    int c = getc(f);
    for (;;) {
        if (c == '#') {
            while (c != '\n' && c != '\r' && c != EOF)
                c = getc(f);
        } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' ||
                   c == '\v' || c == '\f') {
            c = getc(f);
        } else {
            return c;
        }
    }
}

/* Read one unsigned decimal header field; returns -1 if there is none.
 * `last` marks maxval, which must be followed by exactly one whitespace
 * byte (then the pixel data); other fields may be followed by a comment. */
static long read_field(FILE *f, int last)
{
    long v = 0;
    int c = skip_space(f), digits = 0;
    while (c >= '0' && c <= '9') {
        if (v > 10000000L)
            return -1;            /* far too large for any field we accept */
        v = v * 10 + (c - '0');
        digits++;
        c = getc(f);
    }
    if (digits == 0)
        return -1;
    if (c == '#' && !last)
        ungetc(c, f);
    else if (!(c == ' ' || c == '\t' || c == '\n' || c == '\r' ||
               c == '\v' || c == '\f'))
        return -1;
    return v;
}

/* Load a P6 file into *img. Returns 1 on success, 0 after printing why not. */
static int load_ppm(const char *name, image *img)
{
    FILE *f;
    long maxval;
    size_t bytes, got;
    int ok = 0;

    img->name = name;
    img->rgb = NULL;
    f = fopen(name, "rb");
    if (!f)
        return fail(name, strerror(errno));

    if (getc(f) != 'P' || getc(f) != '6') {
        fail(name, "not a binary PPM (the file does not start with \"P6\")");
        goto done;
    }
    img->width = read_field(f, 0);
    img->height = read_field(f, 0);
    maxval = read_field(f, 1);
    if (img->width < 0 || img->height < 0 || maxval < 0) {
        fail(name, "malformed PPM header (width, height and maxval expected)");
        goto done;
    }
    if (img->width == 0 || img->height == 0 ||
        img->width > MAX_SIDE || img->height > MAX_SIDE) {
        char msg[96];
        sprintf(msg, "unsupported image size %ldx%ld", img->width, img->height);
        fail(name, msg);
        goto done;
    }
    if (maxval != 255) {
        char msg[96];
        sprintf(msg, "maxval is %ld; only 8-bit PPM (maxval 255) is supported", maxval);
        fail(name, msg);
        goto done;
    }

    bytes = (size_t)img->width * (size_t)img->height * 3u;
    img->rgb = malloc(bytes);
    if (!img->rgb) {
        fail(name, "out of memory");
        goto done;
    }
    got = fread(img->rgb, 1, bytes, f);
    if (got != bytes) {
        char msg[128];
        sprintf(msg, "truncated pixel data: %lu of %lu bytes for %ldx%ld",
                (unsigned long)got, (unsigned long)bytes, img->width, img->height);
        fail(name, msg);
        goto done;
    }
    ok = 1;
done:
    if (!ok) {
        free(img->rgb);
        img->rgb = NULL;
    }
    fclose(f);
    return ok;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: sr_psnr [--min DB] A.ppm B.ppm\n"
            "  prints psnr=<dB> rmse=<value> maxdiff=<n> differing=<pixels>\n"
            "  exit 0 ok, 1 psnr below --min, 2 bad input\n");
}

int main(int argc, char **argv)
{
    const char *files[2];
    int nfiles = 0, i, have_min = 0;
    double min_db = 0.0, sum2 = 0.0, rmse, psnr;
    unsigned maxdiff = 0;
    unsigned long differing = 0;
    size_t p, npix;
    image a, b;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--min") == 0) {
            char *end;
            if (i + 1 >= argc) {
                fprintf(stderr, "sr_psnr: --min needs a value in dB\n");
                usage();
                return 2;
            }
            min_db = strtod(argv[++i], &end);
            if (end == argv[i] || *end != '\0') {
                fprintf(stderr, "sr_psnr: --min: '%s' is not a number\n", argv[i]);
                return 2;
            }
            have_min = 1;
        } else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            usage();
            return 0;
        } else if (nfiles < 2 && (argv[i][0] != '-' || argv[i][1] == '\0')) {
            files[nfiles++] = argv[i];
        } else {
            fprintf(stderr, "sr_psnr: unexpected argument '%s'\n", argv[i]);
            usage();
            return 2;
        }
    }
    if (nfiles != 2) {
        usage();
        return 2;
    }

    if (!load_ppm(files[0], &a))
        return 2;
    if (!load_ppm(files[1], &b)) {
        free(a.rgb);
        return 2;
    }
    if (a.width != b.width || a.height != b.height) {
        fprintf(stderr, "sr_psnr: size mismatch: %s is %ldx%ld, %s is %ldx%ld\n",
                a.name, a.width, a.height, b.name, b.width, b.height);
        free(a.rgb);
        free(b.rgb);
        return 2;
    }

    npix = (size_t)a.width * (size_t)a.height;
    for (p = 0; p < npix; p++) {
        size_t c;
        int pixel_differs = 0;
        for (c = 0; c < 3; c++) {
            int d = (int)a.rgb[3 * p + c] - (int)b.rgb[3 * p + c];
            unsigned ad = (unsigned)(d < 0 ? -d : d);
            sum2 += (double)d * d;
            if (ad > maxdiff)
                maxdiff = ad;
            if (ad)
                pixel_differs = 1;
        }
        differing += (unsigned long)pixel_differs;
    }
    free(a.rgb);
    free(b.rgb);

    rmse = sqrt(sum2 / (3.0 * (double)npix));
    if (sum2 == 0.0) {
        printf("psnr=inf rmse=0 maxdiff=0 differing=0\n");
        return 0;
    }
    psnr = 20.0 * log10(PSNR_PEAK / rmse);
    printf("psnr=%.3f rmse=%.6f maxdiff=%u differing=%lu\n", psnr, rmse, maxdiff, differing);
    if (have_min && psnr < min_db)
        return 1;
    return 0;
}
