/* main.c - render the embedded scene to scanray.ppm through semihosting.
 *
 * The scene text is linked in (scene.S); sr_create parses it into a static
 * block (or, with SR_CM_COMPILED, sr_create_from_blob loads the scene the
 * host compiled); sr_render hands RGB rows to a sink that writes a binary PPM in the
 * directory the debugger or QEMU runs in. On stderr, one name=value a line:
 * memory and stack use, the effect counters and the render's cycle count.
 * Exit status 0 on success, 1 on any failure (with a message).
 */
#include "scanray/scanray.h"
#include "sr_cm.h"
#include "sr_semihost.h"

#ifndef SR_CM_WIDTH
#define SR_CM_WIDTH 160
#endif
#ifndef SR_CM_HEIGHT
#define SR_CM_HEIGHT 120
#endif
/* The core's memory block, sized from the memory_used= this program prints
 * (soft_2x2.pov needs 3480 bytes in fixed point, 3968 in float, on a 32-bit
 * target). port.mk's SR_CM_BLOCK (default 4096) sets it; sr_create fails
 * with SR_ERR_NOMEM, naming the bytes it needs, if it is short. */
#ifndef SR_CM_BLOCK_SIZE
#define SR_CM_BLOCK_SIZE 4096
#endif
#ifndef SR_CM_BLOCK_KNOB
#define SR_CM_BLOCK_KNOB "SR_CM_BLOCK"   /* the make variable that sets the block */
#endif
#ifndef SR_CM_SCENE_NAME
#define SR_CM_SCENE_NAME "scene.pov"
#endif
#ifndef SR_CM_FAULT_TEST
#define SR_CM_FAULT_TEST 0           /* 1: fault on purpose (make check's fault test) */
#endif
#ifndef SR_CM_COMPILED
#define SR_CM_COMPILED 0             /* 1: the embedded file is a compiled scene */
#endif
#define SR_CM_OUTPUT "scanray.ppm"
#define SR_CM_CALIB_INSNS 2000000u   /* instructions of the timer calibration loop */

extern const char sr_scene_text[], sr_scene_end[];

static unsigned char sr_cm_block[SR_CM_BLOCK_SIZE] __attribute__((aligned(8)));
static uint8_t sr_cm_row[SR_CM_WIDTH * 3];   /* the row sr_render hands to the sink */

/* The sink: a PPM file on the host. */
typedef struct sr_cm_ppm {
    int fd;
    int row_bytes;
    int failed;
} sr_cm_ppm;

/* "P6\n<w> <h>\n255\n" */
static int sr_cm_ppm_header(char *buf, int w, int h)
{
    int n = 0, i, v, k;
    int dims[2];
    char tmp[12];
    dims[0] = w;
    dims[1] = h;
    buf[n++] = 'P';
    buf[n++] = '6';
    buf[n++] = '\n';
    for (i = 0; i < 2; i++) {
        v = dims[i];
        k = 0;
        do {
            tmp[k++] = (char)('0' + v % 10);
            v /= 10;
        } while (v);
        while (k)
            buf[n++] = tmp[--k];
        buf[n++] = i == 0 ? ' ' : '\n';
    }
    buf[n++] = '2';
    buf[n++] = '5';
    buf[n++] = '5';
    buf[n++] = '\n';
    return n;
}

static int sr_cm_ppm_begin(void *user, int width, int height, int y0, int y1)
{
    sr_cm_ppm *p = user;
    char hdr[32];
    int n;
    (void)y0;
    (void)y1;
    p->fd = sr_semi_open(SR_CM_OUTPUT, SR_SEMI_MODE_WB);
    if (p->fd < 0) {
        sr_semi_puts("scanray: cannot open " SR_CM_OUTPUT " on the host\n");
        p->failed = 1;
        return 1;
    }
    p->row_bytes = width * 3;
    n = sr_cm_ppm_header(hdr, width, height);
    if (sr_semi_write(p->fd, hdr, (size_t)n) != 0) {
        p->failed = 1;
        return 1;
    }
    return 0;
}

static int sr_cm_ppm_lines(void *user, int y, int count, const uint8_t *rgb)
{
    sr_cm_ppm *p = user;
    (void)y;
    if (sr_semi_write(p->fd, rgb, (size_t)p->row_bytes * (size_t)count) != 0) {
        sr_semi_puts("scanray: write to " SR_CM_OUTPUT " failed\n");
        p->failed = 1;
        return 1;
    }
    return 0;
}

static void sr_cm_ppm_end(void *user, sr_status status)
{
    sr_cm_ppm *p = user;
    (void)status;
    if (p->fd >= 0 && sr_semi_close(p->fd) != 0)
        p->failed = 1;
    p->fd = -1;
}

static void sr_cm_report_error(const sr_error *err)
{
    sr_semi_puts("scanray: ");
    sr_semi_puts(err->file ? err->file : SR_CM_SCENE_NAME);
    sr_semi_puts(":");
    sr_semi_put_u64((uint64_t)(err->line > 0 ? err->line : 0));
    sr_semi_puts(":");
    sr_semi_put_u64((uint64_t)(err->col > 0 ? err->col : 0));
    sr_semi_puts(": ");
    sr_semi_puts(sr_strerror(err->status));
    sr_semi_puts(": ");
    sr_semi_puts(err->msg);
    sr_semi_puts("\n");
}

static void sr_cm_report_static(void)
{
    sr_semi_put_kv("math_fixed", SR_FIXED);
    sr_semi_put_kv("sizeof_sr_worker", sizeof(sr_worker));
    sr_semi_put_kv("block_size", sizeof sr_cm_block);
    sr_semi_put_kv("stack_size", sr_cm_stack_size());
}

int main(void)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    sr_worker worker;   /* on the stack: counters; its render state is in the block */
    sr_status st;
    sr_cm_ppm ppm = { -1, 0, 0 };
    sr_sink sink = { 0, sr_cm_ppm_begin, sr_cm_ppm_lines, sr_cm_ppm_end, 0 };
    uint64_t t0, t1, calib;

#if SR_CM_FAULT_TEST
    /* checks the fault path: an undefined instruction (UsageFault,
     * escalated to HardFault) */
    __asm__ volatile("udf #0");
#endif
    sink.user = &ppm;
    cfg.width = SR_CM_WIDTH;
    cfg.height = SR_CM_HEIGHT;
    sr_cm_report_static();

#if SR_CM_COMPILED
    /* a scene compiled by the host (scanray --compile): no parser here */
    st = sr_create_from_blob(&ctx, sr_cm_block, sizeof sr_cm_block, &cfg, sr_scene_text,
                             (size_t)(sr_scene_end - sr_scene_text), SR_CM_SCENE_NAME, &err);
#else
    st = sr_create(&ctx, sr_cm_block, sizeof sr_cm_block, &cfg, sr_scene_text,
                   (size_t)(sr_scene_end - sr_scene_text), SR_CM_SCENE_NAME, &err);
#endif
    if (st != SR_OK) {
        sr_cm_report_error(&err);
        if (st == SR_ERR_NOMEM)
            sr_semi_puts("scanray: raise " SR_CM_BLOCK_KNOB " (port.mk)\n");
        return 1;
    }
    sr_semi_put_kv("memory_used", sr_memory_used(ctx));
    sr_semi_put_kv("worker_bytes", sr_worker_bytes(ctx));
    sr_semi_put_kv("stack_high_water_create", sr_cm_stack_high_water());

    if (sr_worker_init(&worker) != SR_OK) {
        sr_semi_puts("scanray: sr_worker does not match the core's (build both with the same SR_* flags)\n");
        return 1;
    }
    sr_cycles_init();
    calib = sr_cycles_calibrate(SR_CM_CALIB_INSNS);
    t0 = sr_cycles_now();
    st = sr_render(ctx, &worker, sr_cm_row, &sink, 0, cfg.height);
    t1 = sr_cycles_now();

    sr_semi_puts("timer=");
    sr_semi_puts(sr_cycles_source());
    sr_semi_puts("\n");
    sr_semi_put_kv("calib_insns", SR_CM_CALIB_INSNS);
    sr_semi_put_kv("calib_ticks", calib);
    sr_semi_put_kv("render_ticks", t1 - t0);
    sr_semi_put_kv("pixels", worker.stats.pixels);
    sr_semi_put_kv("primary_rays", worker.stats.primary_rays);
    sr_semi_put_kv("shadow_rays", worker.stats.shadow_rays);
    sr_semi_put_kv("reflection_rays", worker.stats.reflection_rays);
    sr_semi_put_kv("stack_high_water", sr_cm_stack_high_water());

    if (st != SR_OK || ppm.failed) {
        sr_semi_puts("scanray: render failed: ");
        sr_semi_puts(sr_strerror(st));
        sr_semi_puts("\n");
        return 1;
    }
    if (sr_cm_stack_high_water() >= sr_cm_stack_size()) {
        sr_semi_puts("scanray: the stack overflowed (raise SR_CM_STACK)\n");
        return 1;
    }
    return 0;
}
