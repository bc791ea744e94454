/* sr_cli.h - the host command-line program's pieces. */
#ifndef SR_CLI_H
#define SR_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "scanray/scanray.h"
#include "sr_core_select.h"

/* Exit codes. */
#define SR_EXIT_OK 0
#define SR_EXIT_RENDER 1   /* I/O or render failure */
#define SR_EXIT_USAGE 2    /* bad option or bad scene */

typedef enum sr_out_format {
    SR_FMT_PPM,       /* binary P6 */
    SR_FMT_RGB565,    /* raw, big-endian: SPI panels (ST7789, ILI9341) */
    SR_FMT_RGB565LE,
    SR_FMT_GRAY8,
    SR_FMT_PNG        /* 8-bit RGB through libpng (sr_png.h) */
} sr_out_format;

typedef struct sr_options {
    const char *scene;        /* path, or "-" for stdin */
    const char *output;       /* path, "-" or NULL: stdout */
    int width, height;
    int y0, y1;               /* --lines: rows y0..y1-1 (y1 = -1: to the end) */
    unsigned gamma_milli;
    int threads;              /* -j; 0 = all cores */
    int stats, quiet;
    int fixed;                /* --math fixed */
    int dither;               /* for 565 and gray8 */
    sr_out_format format;
    int format_given;         /* --format was on the command line */
    const char *fb_dev;       /* --fb */
    const char *leds_spec;    /* --leds */
    size_t mem_bytes;         /* --mem: size of the core's block (0: automatic) */
} sr_options;

/* Returns 0 to go on, 1 when --help/--version printed, or
 * SR_EXIT_USAGE after printing the error. */
int sr_cli_parse_args(int argc, char **argv, sr_options *opt);

/* Output stream: a regular file is written beside its target and renamed
 * at the end (a failed run never clobbers an existing file); stdout, a
 * device or a FIFO is written in place. */
typedef struct sr_output {
    FILE *f;
    const char *final_path;   /* NULL for stdout */
    char *tmp_path;
    int failed;
    int broken_pipe;
    int in_place;             /* a device or FIFO, written directly */
} sr_output;

int sr_output_open(sr_output *out, const char *path, char *err, size_t errlen);
int sr_output_write(sr_output *out, const void *data, size_t n);
/* Commit (ok) or discard. Returns 0 on success. */
int sr_output_close(sr_output *out, int ok, char *err, size_t errlen);

/* Progress on stderr (when it is a terminal): lines done, rays/s, time left. */
typedef struct sr_progress {
    int enabled;
    double start;
    double last_print;
    int total;
} sr_progress;

void sr_progress_init(sr_progress *p, int enabled, int total);
void sr_progress_update(sr_progress *p, int done, uint64_t rays);
void sr_progress_finish(sr_progress *p);
double sr_now(void);

/* Multi-threaded rendering of rows y0..y1-1, delivered in order to `emit`.
 * Each worker renders whole scanlines; the bytes do not depend on the
 * thread count. Returns SR_OK, or the first error (emit returning non-zero
 * gives SR_ERR_ABORTED). */
typedef int (*sr_emit_fn)(void *user, int y, const uint8_t *rgb, uint64_t rays_so_far);
sr_status sr_render_threads(const sr_core *core, const sr_context *ctx, int width,
                            int threads, int y0, int y1,
                            sr_emit_fn emit, void *user, sr_stats *stats);

#endif
