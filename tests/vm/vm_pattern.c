/* vm_pattern.c - the ports without the ray tracer: "render" a fixed test
 * pattern row by row to a framebuffer (sr_fb) and a PPM, driving the status
 * LEDs (sr_leds) the way the CLI does. The lower-level half of check-vm.
 *
 *   vm_pattern [--fb DEV] [--leds SPEC] [-W w] [-H h] [-o out.ppm]
 *              [--fail-at ROW] [--delay-ms N] [--hold-ms N] [-q]
 *
 * --fail-at ROW  stop before ROW as a failing render would: error LED, exit 1
 * --delay-ms N   sleep N ms after each row (so a test can watch busy)
 * --hold-ms N    keep the LEDs requested N ms after the end (watch done)
 * Exit 0 ok, 1 render/framebuffer failure, 2 usage (bad LED spec).
 * LED problems other than the spec are warnings: the render goes on.
 */
#define _DEFAULT_SOURCE 1

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sr_fb.h"
#include "sr_leds.h"

typedef struct opts {
    const char *fb, *leds, *out;
    int w, h, fail_at, delay_ms, hold_ms, quiet;
} opts;

/* Pixel (x, y) of the pattern: ramps that exercise every quantisation
 * level and the dither, and a checker that shows misplaced rows. */
static void pattern_row(int w, int h, int y, unsigned char *rgb)
{
    int x;

    for (x = 0; x < w; x++, rgb += 3) {
        rgb[0] = (unsigned char)(w > 1 ? x * 255 / (w - 1) : 0);
        rgb[1] = (unsigned char)(h > 1 ? y * 255 / (h - 1) : 0);
        rgb[2] = (unsigned char)(((x / 4 + y / 4) & 1) ? 200 + (x + y) % 50 : 30 + x % 7);
    }
}

static void sleep_ms(int ms)
{
    struct timespec ts;

    if (ms <= 0)
        return;
    ts.tv_sec = ms / 1000;
    ts.tv_nsec = (long)(ms % 1000) * 1000000L;
    nanosleep(&ts, NULL);
}

static int parse(int argc, char **argv, opts *o)
{
    int i;

    memset(o, 0, sizeof *o);
    o->w = 64;
    o->h = 48;
    o->fail_at = -1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        if (strcmp(a, "-q") == 0) { o->quiet = 1; continue; }
        if (v == NULL) return -1;
        if (strcmp(a, "--fb") == 0) o->fb = v;
        else if (strcmp(a, "--leds") == 0) o->leds = v;
        else if (strcmp(a, "-o") == 0) o->out = v;
        else if (strcmp(a, "-W") == 0) o->w = atoi(v);
        else if (strcmp(a, "-H") == 0) o->h = atoi(v);
        else if (strcmp(a, "--fail-at") == 0) o->fail_at = atoi(v);
        else if (strcmp(a, "--delay-ms") == 0) o->delay_ms = atoi(v);
        else if (strcmp(a, "--hold-ms") == 0) o->hold_ms = atoi(v);
        else return -1;
        i++;
    }
    return (o->w > 0 && o->h > 0 && o->w <= 4096 && o->h <= 4096) ? 0 : -1;
}

/* The render proper. Returns 0 or 1. */
static int render(const opts *o, sr_fb *fb, sr_leds *leds, FILE *ppm, unsigned char *row)
{
    int y;

    sr_leds_begin(leds);
    for (y = 0; y < o->h; y++) {
        if (y == o->fail_at) {
            fprintf(stderr, "vm_pattern: failing at row %d as asked\n", y);
            sr_leds_end(leds, 0);
            return 1;
        }
        pattern_row(o->w, o->h, y, row);
        if (fb != NULL)
            sr_fb_write_lines(fb, y, 1, row);
        if (ppm != NULL)
            fwrite(row, 3, (size_t)o->w, ppm);
        sr_leds_line(leds, y + 1);
        sleep_ms(o->delay_ms);
    }
    sr_leds_end(leds, 1);
    return 0;
}

int main(int argc, char **argv)
{
    char err[256];
    sr_leds *leds = NULL;
    sr_fb *fb = NULL;
    FILE *ppm = NULL;
    unsigned char *row;
    opts o;
    int rc;

    if (parse(argc, argv, &o) != 0) {
        fprintf(stderr, "usage: vm_pattern [--fb DEV] [--leds SPEC] [-W w] [-H h] [-o out.ppm]"
                        " [--fail-at ROW] [--delay-ms N] [--hold-ms N] [-q]\n");
        return 2;
    }
    if (o.leds != NULL) {
        rc = sr_leds_open(&leds, o.leds, err, sizeof err);
        if (rc == SR_LEDS_BADSPEC) {
            fprintf(stderr, "vm_pattern: %s\n", err);
            return 2;
        }
        if (rc == SR_LEDS_WARN)
            fprintf(stderr, "vm_pattern: warning: %s\n", err);
    }
    if (o.fb != NULL && sr_fb_open(&fb, o.fb, o.w, o.h, err, sizeof err) != 0) {
        fprintf(stderr, "vm_pattern: %s\n", err);
        sr_leds_begin(leds);
        sr_leds_end(leds, 0);
        sr_leds_close(leds);
        return 1;
    }
    if (fb != NULL && !o.quiet) {
        sr_fb_info in;
        sr_fb_get_info(fb, &in);
        fprintf(stderr, "vm_pattern: %s %dx%d %s line %d, image at %d,%d\n", o.fb,
                in.xres, in.yres, in.name, in.line_length, in.img_x, in.img_y);
    }
    if (o.out != NULL) {
        ppm = fopen(o.out, "wb");
        if (ppm == NULL) {
            perror(o.out);
            return 1;
        }
        fprintf(ppm, "P6\n%d %d\n255\n", o.w, o.h);
    }
    row = malloc((size_t)o.w * 3u);
    rc = row ? render(&o, fb, leds, ppm, row) : 1;
    sleep_ms(o.hold_ms);
    free(row);
    if (ppm != NULL && fclose(ppm) != 0)
        rc = 1;
    sr_fb_close(fb);
    sr_leds_close(leds);
    return rc;
}
