/* sr_cli.h - the host command-line program's pieces. */
#ifndef SR_CLI_H
#define SR_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>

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
    SR_FMT_GRAY4,     /* 4-bit grey, 2 pixels a byte, left in the high nibble (SSD0323) */
    SR_FMT_PNG        /* 8-bit RGB through libpng (sr_png.h) */
} sr_out_format;

#define SR_CLI_MAX_INCLUDE_DIRS 16

typedef struct sr_options {
    const char *scene;        /* path, or "-" for stdin */
    const char *output;       /* path, "-" or NULL: stdout */
    int width, height;
    int y0, y1;               /* --lines: rows y0..y1-1 (y1 = -1: to the end) */
    unsigned gamma_milli;
    const char *clock;        /* --clock F (NULL: none): the core's cfg.clock */
    int threads;              /* -j; 0 = all cores */
    int stats, quiet;
    int fixed;                /* --math fixed */
    int dither;               /* for 565, gray8 and gray4 */
    sr_out_format format;
    int format_given;         /* --format was on the command line */
    const char *fb_dev;       /* --fb */
    const char *leds_spec;    /* --leds */
    size_t mem_bytes;         /* --mem: size of the core's block (0: automatic) */
    int force;                /* --force: replace a read-only output file */
    sr_order order;           /* --order: the rows' render order (files keep theirs) */
    const char *include_dirs[SR_CLI_MAX_INCLUDE_DIRS];   /* -L DIR, in order */
    int ninclude_dirs;
    int math_given;           /* --math was on the command line */
    int compile;              /* --compile: write the compiled scene, no image */
    int compile_format;       /* SR_COMPILE_* */
    const char *features_out; /* --features FILE.h: the scene's SR_ENABLE_* switches */
    uint64_t max_rays;        /* --max-rays: refuse a frame whose worst case is larger */
    uint64_t budget_rays;     /* --budget-rays (0: none) */
    uint64_t budget_ms;       /* --budget-ms (0: none) */
} sr_options;

/* The host's default --max-rays: about a minute of rendering on this
 * 2-core machine (README, "Budgets"). */
#define SR_HOST_MAX_RAYS 1000000000ull

/* --compile's output: a C header, or the blob's bytes */
enum { SR_COMPILE_AUTO, SR_COMPILE_BIN, SR_COMPILE_HEADER };

/* #include through sr_config.include (sr_include.c): the including file's
 * folder, the scene's, -L DIRs, POV-Ray's include folder; files read once,
 * kept until freed. */
struct sr_inc_file;
typedef struct sr_includes {
    const char *scene;        /* the scene's path ("-": stdin) */
    const char *const *dirs;
    int ndirs;
    struct sr_inc_file *files;
} sr_includes;
int sr_include_read(void *user, const char *name, const char *from, const char **text, size_t *len,
                    const char **path, char *msg, size_t msg_size);
void sr_includes_free(sr_includes *inc);

/* Returns 0 to go on, 1 when --help/--version printed, or
 * SR_EXIT_USAGE after printing the error. */
int sr_cli_parse_args(int argc, char **argv, sr_options *opt);

/* Output stream (sr_output.c). sr_output_plan() resolves the target and
 * refuses what must not be written (a terminal, a directory, a read-only
 * file unless force, a stdout closed at start) before anything is opened
 * for writing; sr_output_open() opens it. A regular file is written beside
 * the file the path leads to (through symlinks) and renamed over it at the
 * end, so a failed run never clobbers it; stdout, a descriptor, a device or
 * a FIFO is written in place. plan and open return 0 or an SR_EXIT_* code
 * with the message in err. */
typedef enum sr_out_kind {
    SR_OUT_STREAM,            /* stdout or a descriptor of ours */
    SR_OUT_IN_PLACE,          /* a character device, FIFO or foreign descriptor */
    SR_OUT_REPLACE            /* a regular or new file: temporary + rename */
} sr_out_kind;

typedef struct sr_output {
    FILE *f;
    sr_out_kind kind;
    const char *name;         /* for messages: the path as given, or "standard output" */
    char *target;             /* the resolved path (IN_PLACE, REPLACE) */
    char *tmp_path;           /* REPLACE: the file being written */
    int fd;                   /* STREAM: a dup of the descriptor, -1 for stdout */
    int exists;               /* the target existed at plan time, with status st */
    struct stat st;
    int owner_errno;          /* REPLACE: why the old owner could not be kept */
    int failed;
    int broken_pipe;
} sr_output;

int sr_output_plan(sr_output *out, const char *path, int force, char *err, size_t errlen);
int sr_output_open(sr_output *out, char *err, size_t errlen);
int sr_output_write(sr_output *out, const void *data, size_t n);
/* Commit (ok) or discard; also frees a planned output never opened.
 * Returns 0 on success. */
int sr_output_close(sr_output *out, int ok, char *err, size_t errlen);
/* The file the output is (its status), or -1 for a file not yet created. */
int sr_output_identity(const sr_output *out, struct stat *st);

/* Follow path's symlinks as open() would (sr_path.c): *resolved (malloc'd)
 * is the absolute path of what they lead to, existing or not; *magic is
 * set when the chain ends at a /proc link to a descriptor, resolved is
 * then that link. Returns 0, or -1 with errno (ELOOP, ENOENT, EISDIR...). */
int sr_path_resolve(const char *path, char **resolved, int *magic);

/* Removing the temporary output file on a terminating signal
 * (sr_tmp_guard.c). */
void sr_tmp_guard_install(void);
void sr_tmp_guard_block(sigset_t *old);
void sr_tmp_guard_unblock(const sigset_t *old);
int sr_tmp_guard_arm(const char *path);
void sr_tmp_guard_disarm(void);

/* Descriptors 0..2 open on /dev/null if they were closed (sr_stdfds.c). */
int sr_stdfds_ensure_open(void);
int sr_stdfd_was_closed(int fd);

/* The core's memory block (sr_block.c): size bytes if size is non-zero,
 * else grown from a small start until the scene fits or the cap is hit.
 * Returns the core's status; *block is the block to free (or NULL). */
sr_status sr_create_in_block(const sr_core *core, sr_context **ctx, void **block,
                             size_t size, const sr_config *cfg, const char *text, size_t len,
                             const char *file, sr_error *err, size_t *block_size);

/* --compile (sr_compile.c): text[0..len) compiled (both maths unless
 * --math named one) and written to out (planned, not yet opened) as a
 * binary blob or a C header. Returns an SR_EXIT_* code, the message
 * printed. */
int sr_compile_scene(const sr_options *opt, sr_output *out, const char *text, size_t len);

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

/* Multi-threaded rendering of rows y0..y1-1, delivered to `emit` in the
 * row order `order` (sr_order_row); span is sr_order_span, the rows a
 * display may fill with this one until later passes draw them. Each worker
 * renders whole scanlines; the bytes do not depend on the thread count or
 * the order. Returns SR_OK, or the first error (emit returning non-zero
 * gives SR_ERR_ABORTED). */
typedef int (*sr_emit_fn)(void *user, int y, int span, const uint8_t *rgb, uint64_t rays_so_far);
sr_status sr_render_threads(const sr_core *core, const sr_context *ctx, int width,
                            int threads, int y0, int y1, sr_order order,
                            sr_emit_fn emit, void *user, sr_stats *stats);

#endif
