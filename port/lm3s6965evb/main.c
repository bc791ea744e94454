/* main.c - render the embedded scene onto the LM3S6965EVB's OLED.
 *
 * The scene text is linked in (port/cortex-m/scene.S) and parsed at boot
 * into a static block; sr_render hands each RGB row, as soon as it is
 * rendered, to a sink that converts it to 4-bit grey (port/common's
 * sr_pixfmt_gray4, the host's --format gray4) and sends it to the SSD0323
 * over SSI0. The status LED (PF0) says busy (it blinks, toggling every
 * SR_LM_LED_EVERY rows), done (on) or error (off).
 *
 * With SR_LM_SEMIHOST=1 (the QEMU build) a name=value report goes to the
 * debugger's console through semihosting, ending in "status=N" once the
 * frame is on the panel; then the program idles, so the test can capture
 * the panel. A board without a debugger builds with SR_LM_SEMIHOST=0 (a
 * semihosting call without one faults): the LED and the panel only.
 */
#include "scanray/scanray.h"
#include "sr_cm.h"
#include "sr_lm_board.h"
#include "sr_pixfmt.h"
#include "sr_semihost.h"
#include "sr_ssd0323.h"

#ifndef SR_LM_WIDTH
#define SR_LM_WIDTH SR_SSD0323_WIDTH
#endif
#ifndef SR_LM_HEIGHT
#define SR_LM_HEIGHT SR_SSD0323_HEIGHT
#endif
#ifndef SR_LM_BLOCK_SIZE
#define SR_LM_BLOCK_SIZE 8192
#endif
#ifndef SR_LM_SCENE_NAME
#define SR_LM_SCENE_NAME "scene.pov"
#endif
#ifndef SR_LM_LED_EVERY
#define SR_LM_LED_EVERY 8
#endif
#ifndef SR_LM_SEMIHOST
#define SR_LM_SEMIHOST 1
#endif
#define SR_LM_CALIB_INSNS 2000000u

#if SR_LM_WIDTH < 2 || SR_LM_WIDTH > SR_SSD0323_WIDTH || (SR_LM_WIDTH & 1) || \
    SR_LM_HEIGHT < 1 || SR_LM_HEIGHT > SR_SSD0323_HEIGHT
#error "SR_LM_WIDTH must be even, 2..128, and SR_LM_HEIGHT 1..64 (the panel)"
#endif

extern const char sr_scene_text[], sr_scene_end[];

static unsigned char sr_lm_block[SR_LM_BLOCK_SIZE] __attribute__((aligned(8)));
static uint8_t sr_lm_rgb[SR_LM_WIDTH * 3];     /* the row sr_render hands over */

static void sr_lm_puts(const char *s)
{
#if SR_LM_SEMIHOST
    sr_semi_puts(s);
#else
    (void)s;
#endif
}

static void sr_lm_kv(const char *key, uint64_t v)
{
#if SR_LM_SEMIHOST
    sr_semi_put_kv(key, v);
#else
    (void)key;
    (void)v;
#endif
}

/* The sink: each row to the panel at its own y (any row order works: the
 * window is set per row). */
typedef struct sr_lm_oled {
    int rows_done;
    uint8_t gray4[SR_LM_WIDTH / 2];
} sr_lm_oled;

static int sr_lm_oled_begin(void *user, int width, int height, int y0, int y1)
{
    (void)user;
    (void)y0;
    (void)y1;
    return width == SR_LM_WIDTH && height == SR_LM_HEIGHT ? 0 : 1;
}

static int sr_lm_oled_lines(void *user, int y, int count, const uint8_t *rgb)
{
    sr_lm_oled *o = user;
    int r;
    for (r = 0; r < count; r++, y++, rgb += SR_LM_WIDTH * 3) {
        /* the same conversion, dither and layout as scanray --format gray4 */
        sr_pixfmt_gray4(rgb, SR_LM_WIDTH, y, SR_DITHER_BAYER4, o->gray4);
        sr_ssd0323_row(0, y, o->gray4, SR_LM_WIDTH / 2);
        o->rows_done++;
        /* busy: on while (rows / every) is even, as port/gpiod's heartbeat */
        sr_lm_led(((o->rows_done / SR_LM_LED_EVERY) & 1) == 0);
    }
    return 0;
}

static void sr_lm_oled_end(void *user, sr_status status)
{
    (void)user;
    (void)status;
}

static void sr_lm_report_error(const sr_error *err)
{
    sr_lm_puts("scanray: ");
    sr_lm_puts(err->file ? err->file : SR_LM_SCENE_NAME);
    sr_lm_puts(":");
#if SR_LM_SEMIHOST
    sr_semi_put_u64((uint64_t)(err->line > 0 ? err->line : 0));
    sr_lm_puts(":");
    sr_semi_put_u64((uint64_t)(err->col > 0 ? err->col : 0));
#endif
    sr_lm_puts(": ");
    sr_lm_puts(sr_strerror(err->status));
    sr_lm_puts(": ");
    sr_lm_puts(err->msg);
    sr_lm_puts("\n");
}

/* The frame is on the panel (or failed): LED done (on) or error (off), the
 * last report line, then idle. The test captures the panel now. */
static void sr_lm_finish(int status) __attribute__((noreturn));
static void sr_lm_finish(int status)
{
    sr_lm_led(0);                       /* busy off */
    if (status == 0)
        sr_lm_led(1);                   /* done */
    sr_lm_kv("status", (uint64_t)status);
    for (;;)
        __asm__ volatile("wfi");
}

static int sr_lm_run(void)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    sr_worker worker;   /* on the stack, as port/cortex-m measures it */
    sr_status st;
    sr_lm_oled oled = { 0, { 0 } };
    sr_sink sink = { 0, sr_lm_oled_begin, sr_lm_oled_lines, sr_lm_oled_end, 0 };
    uint64_t t0, t1, calib;

    sink.user = &oled;
    cfg.width = SR_LM_WIDTH;
    cfg.height = SR_LM_HEIGHT;
    sr_lm_kv("math_fixed", SR_FIXED);
    sr_lm_kv("sizeof_sr_worker", sizeof(sr_worker));
    sr_lm_kv("block_size", sizeof sr_lm_block);
    sr_lm_kv("stack_size", sr_cm_stack_size());

    st = sr_create(&ctx, sr_lm_block, sizeof sr_lm_block, &cfg, sr_scene_text,
                   (size_t)(sr_scene_end - sr_scene_text), SR_LM_SCENE_NAME, &err);
    if (st != SR_OK) {
        sr_lm_report_error(&err);
        if (st == SR_ERR_NOMEM)
            sr_lm_puts("scanray: raise SR_LM_BLOCK (port.mk)\n");
        return 1;
    }
    sr_lm_kv("memory_used", sr_memory_used(ctx));
    if (sr_worker_init(&worker) != SR_OK) {
        sr_lm_puts("scanray: sr_worker does not match the core's (build both with the same SR_* flags)\n");
        return 1;
    }
    sr_cycles_init();
    calib = sr_cycles_calibrate(SR_LM_CALIB_INSNS);
    t0 = sr_cycles_now();
    st = sr_render(ctx, &worker, sr_lm_rgb, &sink, 0, cfg.height);
    t1 = sr_cycles_now();

    sr_lm_puts("timer=");
    sr_lm_puts(sr_cycles_source());
    sr_lm_puts("\n");
    sr_lm_kv("calib_insns", SR_LM_CALIB_INSNS);
    sr_lm_kv("calib_ticks", calib);
    sr_lm_kv("render_ticks", t1 - t0);
    sr_lm_kv("pixels", worker.stats.pixels);
    sr_lm_kv("primary_rays", worker.stats.primary_rays);
    sr_lm_kv("shadow_rays", worker.stats.shadow_rays);
    sr_lm_kv("reflection_rays", worker.stats.reflection_rays);
    sr_lm_kv("rows_sent", (uint64_t)oled.rows_done);
    sr_lm_kv("led_every", SR_LM_LED_EVERY);
    sr_lm_kv("stack_high_water", sr_cm_stack_high_water());
    if (st != SR_OK) {
        sr_lm_puts("scanray: render failed: ");
        sr_lm_puts(sr_strerror(st));
        sr_lm_puts("\n");
        return 1;
    }
    if (sr_cm_stack_high_water() >= sr_cm_stack_size()) {
        sr_lm_puts("scanray: the stack overflowed (raise SR_LM_STACK)\n");
        return 1;
    }
    return 0;
}

int main(void)
{
    sr_lm_board_init();
    sr_lm_led(1);                       /* busy from boot: the parse is work too */
    sr_ssd0323_init();
    sr_lm_finish(sr_lm_run());
}
