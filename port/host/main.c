/* main.c - scanray, the host command-line renderer.
 *
 * Reads a scene, hands the core one memory block, renders rows on N threads
 * and streams them (PPM or a raw display format) to a file or stdout as
 * they finish; optionally to a framebuffer and with status LEDs.
 */
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include "sr_cli.h"
#include "sr_core_select.h"
#include "sr_pixfmt.h"
#include "sr_png.h"
#ifdef SR_HAVE_FB
#include "sr_fb.h"
#endif
#ifdef SR_HAVE_LEDS
#include "sr_leds.h"
#include "sr_leds_spec.h"
#endif

#define SR_MAX_SCENE_BYTES (64u << 20)   /* a scene file larger than this is refused */

typedef struct sr_run {
    sr_options opt;
    sr_output out;
    int streaming;            /* an output stream is open */
    uint8_t *conv;            /* a row converted to the output format */
    sr_png *png;              /* --format png: the encoder in front of out */
    sr_progress progress;
#ifdef SR_HAVE_FB
    sr_fb *fb;
#endif
#ifdef SR_HAVE_LEDS
    sr_leds *leds;
#endif
    int rows_done;
    sr_includes includes;     /* #include files, kept until the end (errors name them) */
    uint8_t *frame;           /* --order interlaced with a file: rows y0..y1-1 kept
                                 until the render ends, then streamed top-down */
} sr_run;

static char *sr_read_file(const char *path, size_t *len)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    if (!f) {
        fprintf(stderr, "scanray: %s: %s\n", path, strerror(errno));
        return NULL;
    }
    for (;;) {
        size_t got;
        if (n == cap) {
            char *nb;
            if (n > SR_MAX_SCENE_BYTES) {      /* one byte past the limit was read */
                fprintf(stderr, "scanray: %s: scene file larger than %u MiB\n", path, SR_MAX_SCENE_BYTES >> 20);
                free(buf);
                buf = NULL;
                break;
            }
            /* up to the limit plus one byte, to tell "exactly 64 MiB" from "more" */
            cap = cap ? (cap * 2 > SR_MAX_SCENE_BYTES ? SR_MAX_SCENE_BYTES + 1u : cap * 2) : 65536;
            nb = realloc(buf, cap + 1);
            if (!nb) {
                fprintf(stderr, "scanray: %s: out of memory\n", path);
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) {
                fprintf(stderr, "scanray: %s: %s\n", path, strerror(errno));
                free(buf);
                buf = NULL;
            }
            break;
        }
    }
    if (f != stdin)
        fclose(f);
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

static size_t sr_row_bytes(const sr_options *o)
{
    switch (o->format) {
    case SR_FMT_RGB565:
    case SR_FMT_RGB565LE: return (size_t)o->width * 2u;
    case SR_FMT_GRAY8: return (size_t)o->width;
    case SR_FMT_GRAY4: return sr_pixfmt_gray4_bytes(o->width);
    default: return (size_t)o->width * 3u;
    }
}

/* One row of the file, in top-down order: convert and write it. */
static int sr_stream_row(sr_run *run, int y, const uint8_t *rgb)
{
    const sr_options *o = &run->opt;
    sr_dither d = o->dither ? SR_DITHER_BAYER4 : SR_DITHER_NONE;
    {
        const void *row = rgb;
        if (o->format == SR_FMT_RGB565) {
            sr_pixfmt_rgb565be(rgb, o->width, y, d, run->conv);
            row = run->conv;
        } else if (o->format == SR_FMT_RGB565LE) {
            sr_pixfmt_rgb565le(rgb, o->width, y, d, run->conv);
            row = run->conv;
        } else if (o->format == SR_FMT_GRAY8) {
            sr_pixfmt_gray8(rgb, o->width, y, d, run->conv);
            row = run->conv;
        } else if (o->format == SR_FMT_GRAY4) {
            sr_pixfmt_gray4(rgb, o->width, y, d, run->conv);
            row = run->conv;
        }
        if (o->format == SR_FMT_PNG) {
            if (sr_png_row(run->png, rgb) != 0)
                return -1;
        } else if (sr_output_write(&run->out, row, sr_row_bytes(o)) != 0)
            return -1;
    }
    return 0;
}

/* One finished row, in the render order: stream (or keep it for the file),
 * show (on the framebuffer, standing for the `span` rows from y that later
 * passes of an interlaced order draw), blink. */
static int sr_emit_row(void *user, int y, int span, const uint8_t *rgb, uint64_t rays)
{
    sr_run *run = user;
    const sr_options *o = &run->opt;
    if (run->frame)
        memcpy(run->frame + (size_t)(y - o->y0) * (size_t)o->width * 3u, rgb, (size_t)o->width * 3u);
    else if (run->streaming && sr_stream_row(run, y, rgb) != 0)
        return -1;
#ifdef SR_HAVE_FB
    if (run->fb) {
        int k;
        for (k = 0; k < span; k++)
            sr_fb_write_lines(run->fb, y + k, 1, rgb);
    }
#else
    (void)span;
#endif
    run->rows_done++;
#ifdef SR_HAVE_LEDS
    sr_leds_line(run->leds, run->rows_done);
#endif
    sr_progress_update(&run->progress, run->rows_done, rays);
    return 0;
}

static int sr_png_to_output(void *user, const void *data, size_t n)
{
    return sr_output_write(user, data, n);
}

static int sr_open_leds(sr_run *run)
{
    if (!run->opt.leds_spec)
        return 0;
#ifdef SR_HAVE_LEDS
    {
        char err[256];
        int rc = sr_leds_open(&run->leds, run->opt.leds_spec, err, sizeof err);
        if (rc == SR_LEDS_BADSPEC) {
            fprintf(stderr, "scanray: --leds: %s\n", err);
            return SR_EXIT_USAGE;
        }
        if (rc == SR_LEDS_WARN)
            fprintf(stderr, "scanray: warning: --leds: %s (rendering without LEDs)\n", err);
    }
    return 0;
#else
    fprintf(stderr, "scanray: --leds: LED support was not built into this scanray\n");
    return SR_EXIT_USAGE;
#endif
}

static void sr_print_stats(const sr_context *ctx, const sr_stats *st, const sr_core *core,
                           double seconds, int threads, size_t block_size, const sr_config *cfg)
{
    sr_plan plan;
    core->get_plan(ctx, &plan);
    fprintf(stderr,
            "pixels=%llu\nprimary_rays=%llu\nshadow_rays=%llu\nreflection_rays=%llu\n"
            "occluder_cache_hits=%llu\nlights=%d\narea_lights=%d\nshadow_lights=%d\n"
            "blur_samples=%d\nreflective_objects=%d\nobjects=%d\nmemory_used=%zu\nmemory_block=%zu\n"
            "math=%s\nthreads=%d\nseconds=%.3f\ntransmitted_rays=%llu\n",
            (unsigned long long)st->pixels, (unsigned long long)st->primary_rays,
            (unsigned long long)st->shadow_rays, (unsigned long long)st->reflection_rays,
            (unsigned long long)st->occluder_cache_hits, plan.lights, plan.area_lights,
            plan.shadow_lights, plan.blur_samples, plan.reflective_objects, plan.objects,
            core->memory_used(ctx), block_size, core->name, threads, seconds,
            (unsigned long long)st->transmitted_rays);
    /* the worst case the plan promised (whole image, every row) and what
     * the budget chose */
    fprintf(stderr,
            "worst_rays=%llu\nworst_rays_per_pixel=%llu\nworst_primary_per_pixel=%llu\n"
            "worst_shadow_per_pixel=%llu\nworst_reflection_per_pixel=%llu\nleast_rays=%llu\n"
            "max_rays=%llu\nbudget_rays=%llu\nbudget_reduced=%d\nbudget_grid=%dx%d\n"
            "budget_lights_reduced=%d\nbudget_blur=%d\nbudget_depth=%d\nworst_transmitted_per_pixel=%llu\n",
            (unsigned long long)plan.worst_rays, (unsigned long long)plan.worst_rays_per_pixel,
            (unsigned long long)plan.worst_primary_per_pixel, (unsigned long long)plan.worst_shadow_per_pixel,
            (unsigned long long)plan.worst_reflection_per_pixel, (unsigned long long)plan.least_rays,
            (unsigned long long)cfg->max_rays, (unsigned long long)cfg->budget_rays, plan.budget_reduced,
            plan.budget_grid_n1, plan.budget_grid_n2, plan.budget_lights_reduced, plan.budget_blur,
            plan.budget_depth, (unsigned long long)plan.worst_transmitted_per_pixel);
}

static int sr_discard_row(void *user, int y, int span, const uint8_t *rgb, uint64_t rays)
{
    (void)user;
    (void)y;
    (void)span;
    (void)rgb;
    (void)rays;
    return 0;
}

static int sr_thread_count(const sr_options *o)
{
    int threads = o->threads;
    if (threads <= 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        threads = n > 0 ? (int)(n > 256 ? 256 : n) : 1;
    }
    return threads;
}

/* --budget-ms: the pre-pass. The scene itself at a quarter of the size
 * each way (1/16 of the pixels), rendered on the same threads: first under
 * a SR_CALIBRATION_RAYS budget, then under 1/16 of the frame budget that
 * gave (the same settings the frame will get: the worst case scales with
 * the pixels), so the second pass times the settings the frame renders
 * with. Its worst-case rays per second turn the milliseconds into the
 * frame's ray budget (never below the least the frame can take). Only the
 * budget depends on the machine: the frame renders deterministically with
 * it, and --budget-rays with the printed value gives the same bytes.
 * Returns 0, or an SR_EXIT_* code. */
#define SR_CALIBRATION_RAYS 2000000u
static int sr_prepass(const sr_core *core, const sr_options *o, const sr_config *cfg, const char *text,
                      size_t len, sr_plan *plan, double *seconds)
{
    sr_context *ctx;
    sr_stats stats;
    sr_error err;
    void *block;
    size_t block_size;
    double t0;
    sr_status st = sr_create_in_block(core, &ctx, &block, o->mem_bytes, cfg, text, len, o->scene, &err,
                                      &block_size);
    if (st != SR_OK)
        return 1;                         /* the frame's create reports it */
    core->get_plan(ctx, plan);
    t0 = sr_now();
    {
        int threads = sr_thread_count(o);
        if (threads > cfg->height)
            threads = cfg->height;
        if (cfg->workers > 0 && threads > cfg->workers)
            threads = cfg->workers;       /* each thread needs its worker area */
        st = sr_render_threads(core, ctx, cfg->width, threads, 0, cfg->height, SR_ORDER_TOP_DOWN,
                               sr_discard_row, NULL, &stats);
    }
    *seconds = sr_now() - t0;
    free(block);
    if (st != SR_OK) {
        fprintf(stderr, "scanray: --budget-ms: the calibration pre-pass failed: %s\n", sr_strerror(st));
        return -1;
    }
    return 0;
}

static int sr_calibrate(const sr_core *core, const sr_options *o, const sr_config *frame, const char *text,
                        size_t len, uint64_t *budget)
{
    sr_config cfg = *frame;
    sr_plan plan;
    double dt = 0, rate = 0, want;
    uint64_t least = 0, px, qpx;
    int pass, rc;
    cfg.width = frame->width / 4 > 0 ? frame->width / 4 : 1;
    cfg.height = frame->height / 4 > 0 ? frame->height / 4 : 1;
    cfg.max_rays = UINT64_MAX;
    cfg.warn = NULL;                      /* the frame's own create gives them */
    px = (uint64_t)frame->width * (uint64_t)frame->height;
    qpx = (uint64_t)cfg.width * (uint64_t)cfg.height;
    cfg.budget_rays = SR_CALIBRATION_RAYS;
    for (pass = 0; pass < 2; pass++) {
        if ((rc = sr_prepass(core, o, &cfg, text, len, &plan, &dt)) != 0)
            return rc < 0 ? SR_EXIT_RENDER : 0;
        /* the least scales with the pixels: (1 + shadowed lights) a pixel */
        least = plan.least_rays / qpx * px;
        rate = (double)plan.worst_rays / (dt > 1e-6 ? dt : 1e-6);   /* worst-case rays a second */
        want = (double)o->budget_ms * 1e-3 * rate;
        *budget = want >= 9e18 ? (uint64_t)9e18 : (uint64_t)want;
        if (*budget < least)
            *budget = least;
        /* the frame's settings at a sixteenth of the pixels */
        cfg.budget_rays = (uint64_t)((double)*budget * (double)qpx / (double)px);
        if (cfg.budget_rays < plan.least_rays)
            cfg.budget_rays = plan.least_rays;
    }
    fprintf(stderr, "scanray: --budget-ms %llu: %.3g worst-case rays a second (a %llu-ray pre-pass at %dx%d "
            "in %.3f s): --budget-rays %llu%s\n", (unsigned long long)o->budget_ms, rate,
            (unsigned long long)plan.worst_rays, cfg.width, cfg.height, dt, (unsigned long long)*budget,
            *budget == least ? " (the least this frame can take)" : "");
    return 0;
}

/* sr_config.warn: the core's warnings, as "scanray: FILE:LINE:COL: warning: TEXT" */
static void sr_print_warning(void *user, const sr_error *w)
{
    (void)user;
    if (w->line > 0)
        fprintf(stderr, "scanray: %s:%d:%d: warning: %s\n", w->file, w->line, w->col, w->msg);
    else
        fprintf(stderr, "scanray: %s: warning: %s\n", w->file, w->msg);
}

static int sr_finish(sr_run *run, int code)
{
#ifdef SR_HAVE_LEDS
    sr_leds_end(run->leds, code == SR_EXIT_OK);
    sr_leds_close(run->leds);
#endif
#ifdef SR_HAVE_FB
    sr_fb_close(run->fb);
#endif
    sr_output_close(&run->out, 0, NULL, 0);   /* discards a temporary; no-op once closed */
    free(run->conv);
    free(run->frame);
    sr_includes_free(&run->includes);
    return code;
}

/* Two names for one existing file (device and inode). The null device may
 * be named any number of times. */
static int sr_same_file(const struct stat *a, const struct stat *b)
{
    if (a->st_dev != b->st_dev || a->st_ino != b->st_ino)
        return 0;
    return !(S_ISCHR(a->st_mode) && major(a->st_rdev) == 1 && minor(a->st_rdev) == 3);
}

/* The scene's identity: the file, or stdin for "-". */
static int sr_scene_identity(const char *scene, struct stat *st)
{
    return strcmp(scene, "-") ? stat(scene, st) : fstat(STDIN_FILENO, st);
}

/* -o naming the scene would put the image over the scene (a socket that is
 * both stdin and stdout, as inetd hands over, is fine). */
static int sr_check_output_not_scene(const sr_run *run)
{
    struct stat so, ss;
    if (sr_output_identity(&run->out, &so) == 0 && S_ISREG(so.st_mode) &&
        sr_scene_identity(run->opt.scene, &ss) == 0 && sr_same_file(&so, &ss)) {
        fprintf(stderr, "scanray: %s: is the scene file %s: refusing to write the image over it\n",
                run->out.name, run->opt.scene);
        return SR_EXIT_USAGE;
    }
    return 0;
}

/* --leds sim:FILE naming the scene or the output: refused before anything
 * is opened for writing (the log would be truncated, or interleaved with
 * the image). */
static int sr_check_led_log(const sr_run *run)
{
#ifdef SR_HAVE_LEDS
    sr_leds_spec spec;
    char err[256], *log = NULL;
    struct stat sl, so, ss;
    int magic, clash = 0;
    if (!run->opt.leds_spec || sr_leds_spec_parse(run->opt.leds_spec, &spec, err, sizeof err) != 0 ||
        spec.kind != SR_LEDS_KIND_SIM || !spec.path[0])
        return 0;                         /* bad specs are reported when the LEDs open */
    if (stat(spec.path, &sl) == 0) {
        if (sr_scene_identity(run->opt.scene, &ss) == 0 && sr_same_file(&sl, &ss))
            clash = 1;
        else if (run->streaming && sr_output_identity(&run->out, &so) == 0 && sr_same_file(&sl, &so))
            clash = 2;
    } else if (run->streaming && run->out.kind == SR_OUT_REPLACE && !run->out.exists &&
               sr_path_resolve(spec.path, &log, &magic) == 0 && !strcmp(log, run->out.target)) {
        clash = 2;                        /* neither exists yet, same place */
    }
    free(log);
    if (clash) {
        fprintf(stderr, "scanray: --leds: the LED log %s is the %s %s: refusing to write both to it\n",
                spec.path, clash == 1 ? "scene file" : "output", clash == 1 ? run->opt.scene : run->out.name);
        return SR_EXIT_USAGE;
    }
#else
    (void)run;
#endif
    return 0;
}

int main(int argc, char **argv)
{
    sr_run run;
    sr_config cfg;
    sr_error err;
    sr_stats stats;
    const sr_core *core;
    sr_context *ctx = NULL;
    void *block;
    char *text;
    size_t len = 0, block_size;
    char msg[512];
    int rc, threads;
    double t0;
    sr_status st;

    /* before anything is opened: a closed 0, 1 or 2 gets /dev/null */
    if (sr_stdfds_ensure_open() != 0) {
        fprintf(stderr, "scanray: descriptor 0, 1 or 2 is closed and /dev/null cannot be opened: %s\n",
                strerror(errno));         /* lost if it is 2 that is closed */
        return SR_EXIT_RENDER;
    }
    memset(&run, 0, sizeof run);
    run.out.fd = -1;
    signal(SIGPIPE, SIG_IGN);          /* a closed pipe shows up as EPIPE */
    sr_tmp_guard_install();
    rc = sr_cli_parse_args(argc, argv, &run.opt);
    if (rc)
        return rc == 1 ? SR_EXIT_OK : rc;
    core = sr_core_select(run.opt.fixed);
    if (!core) {
        fprintf(stderr, "scanray: --math fixed: this scanray was built without the fixed-point core\n");
        return SR_EXIT_USAGE;
    }
    if (!strcmp(run.opt.scene, "-") && sr_stdfd_was_closed(STDIN_FILENO)) {
        fprintf(stderr, "scanray: -: standard input was closed when scanray started (no scene to read)\n");
        return SR_EXIT_RENDER;
    }
    /* with --fb and no -o, the framebuffer is the only output */
    run.streaming = !(run.opt.fb_dev && !run.opt.output);
    if (run.streaming) {
        rc = sr_output_plan(&run.out, run.opt.output, run.opt.force, msg, sizeof msg);
        if (rc == 0)
            rc = sr_check_output_not_scene(&run);
        else
            fprintf(stderr, "scanray: %s\n", msg);
    }
    if (rc == 0)
        rc = sr_check_led_log(&run);
    if (rc != 0) {
        sr_output_close(&run.out, 0, msg, sizeof msg);
        return rc;
    }
    if ((rc = sr_open_leds(&run)) != 0) {
        sr_output_close(&run.out, 0, msg, sizeof msg);
        return rc;
    }
#ifdef SR_HAVE_LEDS
    sr_leds_begin(run.leds);
#endif
    text = sr_read_file(run.opt.scene, &len);
    if (!text)
        return sr_finish(&run, SR_EXIT_RENDER);
    if (run.opt.compile) {            /* --compile: the blob instead of an image */
        rc = sr_compile_scene(&run.opt, &run.out, text, len);
        free(text);
        return sr_finish(&run, rc);
    }

    memset(&cfg, 0, sizeof cfg);
    cfg.width = run.opt.width;
    cfg.height = run.opt.height;
    cfg.gamma_milli = run.opt.gamma_milli;
    cfg.clock = run.opt.clock;
    cfg.warn = sr_print_warning;
    cfg.warn_user = NULL;
    threads = sr_thread_count(&run.opt);
    if (threads > run.opt.y1 - run.opt.y0)
        threads = run.opt.y1 - run.opt.y0;
    cfg.workers = threads;        /* one worker area in the block per thread */
    run.includes.scene = run.opt.scene;
    run.includes.dirs = run.opt.include_dirs;
    run.includes.ndirs = run.opt.ninclude_dirs;
    cfg.include = sr_include_read;
    cfg.include_user = &run.includes;
    cfg.max_rays = run.opt.max_rays;
    cfg.budget_rays = run.opt.budget_rays;
    if (run.opt.budget_ms && (rc = sr_calibrate(core, &run.opt, &cfg, text, len, &cfg.budget_rays)) != 0) {
        free(text);
        return sr_finish(&run, rc);
    }
    st = sr_create_in_block(core, &ctx, &block, run.opt.mem_bytes, &cfg, text, len, run.opt.scene,
                            &err, &block_size);
    free(text);
    if (st != SR_OK) {
        const char *where = err.file ? err.file : run.opt.scene;   /* an #include file's own name */
        if (err.line > 0)
            fprintf(stderr, "scanray: %s:%d:%d: %s\n", where, err.line, err.col, err.msg);
        else
            fprintf(stderr, "scanray: %s: %s\n", where, err.msg[0] ? err.msg : sr_strerror(st));
        return sr_finish(&run, st == SR_ERR_NOMEM ? SR_EXIT_RENDER : SR_EXIT_USAGE);
    }

#ifdef SR_HAVE_FB
    if (run.opt.fb_dev && sr_fb_open(&run.fb, run.opt.fb_dev, cfg.width, cfg.height, msg, sizeof msg) != 0) {
        fprintf(stderr, "scanray: %s\n", msg);
        free(block);
        return sr_finish(&run, SR_EXIT_RENDER);
    }
    if (run.fb)
        sr_fb_set_dither(run.fb, run.opt.dither ? SR_DITHER_BAYER4 : SR_DITHER_NONE);
#else
    if (run.opt.fb_dev) {
        fprintf(stderr, "scanray: --fb: framebuffer support was not built into this scanray\n");
        free(block);
        return sr_finish(&run, SR_EXIT_USAGE);
    }
#endif
    if (run.streaming) {
        if ((rc = sr_output_open(&run.out, msg, sizeof msg)) != 0) {
            fprintf(stderr, "scanray: %s\n", msg);
            free(block);
            return sr_finish(&run, rc);
        }
        run.conv = malloc(sr_row_bytes(&run.opt));
        if (run.opt.format == SR_FMT_PPM && run.opt.y0 == 0) {
            /* the header goes out before the first row is rendered */
            char hdr[64];
            int n = snprintf(hdr, sizeof hdr, "P6\n%d %d\n255\n", cfg.width, cfg.height);
            sr_output_write(&run.out, hdr, (size_t)n);
        }
        if (run.opt.format == SR_FMT_PNG &&
            !(run.png = sr_png_open(cfg.width, cfg.height, cfg.gamma_milli, sr_png_to_output, &run.out,
                                    msg, sizeof msg))) {
            fprintf(stderr, "scanray: %s: %s\n", run.opt.output ? run.opt.output : "standard output", msg);
            sr_output_close(&run.out, 0, msg, sizeof msg);
            free(block);
            return sr_finish(&run, SR_EXIT_RENDER);
        }
    }

    sr_progress_init(&run.progress, !run.opt.quiet && isatty(STDERR_FILENO), run.opt.y1 - run.opt.y0);
    t0 = sr_now();
    if (run.streaming && run.opt.order != SR_ORDER_TOP_DOWN &&
        !(run.frame = malloc((size_t)(run.opt.y1 - run.opt.y0) * (size_t)cfg.width * 3u))) {
        fprintf(stderr, "scanray: --order %s: no memory to hold the frame for the file (%d rows)\n",
                "interlaced", run.opt.y1 - run.opt.y0);
        free(block);
        return sr_finish(&run, SR_EXIT_RENDER);
    }
    st = sr_render_threads(core, ctx, cfg.width, threads, run.opt.y0, run.opt.y1, run.opt.order,
                           sr_emit_row, &run, &stats);
    if (run.frame && st == SR_OK) {       /* the file gets its rows top-down */
        int y;
        for (y = run.opt.y0; y < run.opt.y1 && st == SR_OK; y++)
            if (sr_stream_row(&run, y, run.frame + (size_t)(y - run.opt.y0) * (size_t)cfg.width * 3u) != 0)
                st = SR_ERR_ABORTED;
    }
    sr_progress_finish(&run.progress);
    if (run.opt.stats)
        sr_print_stats(ctx, &stats, core, sr_now() - t0, threads, block_size, &cfg);
    free(block);

    if (run.streaming) {
        if (sr_png_close(run.png, st == SR_OK) != 0 && st == SR_OK)
            st = SR_ERR_ABORTED;          /* the last bytes did not go out */
        int broken = run.out.broken_pipe;
        int ok = st == SR_OK;
        int write_errno = errno;
        if (sr_output_close(&run.out, ok, msg, sizeof msg) != 0 && !broken) {
            fprintf(stderr, "scanray: %s\n", msg);
            return sr_finish(&run, SR_EXIT_RENDER);
        }
        if (broken)                       /* the reader went away: end quietly */
            return sr_finish(&run, SR_EXIT_OK);
        if (!ok && st == SR_ERR_ABORTED) {
            fprintf(stderr, "scanray: %s: write failed: %s\n", run.out.name, strerror(write_errno));
            return sr_finish(&run, SR_EXIT_RENDER);
        }
    }
    if (st == SR_ERR_NOMEM) {             /* the host's row ring or threads, not the block */
        fprintf(stderr, "scanray: render failed: out of memory for the row buffers or threads\n");
        return sr_finish(&run, SR_EXIT_RENDER);
    }
    if (st != SR_OK) {
        fprintf(stderr, "scanray: render failed: %s\n", sr_strerror(st));
        return sr_finish(&run, SR_EXIT_RENDER);
    }
    return sr_finish(&run, SR_EXIT_OK);
}
