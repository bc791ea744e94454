/* main.c - the template port: render the embedded scene to a display, band
 * by band, as firmware does. Freestanding: it needs the core, port/common's
 * band sink and pixel formats, and the four functions of sr_board.h.
 *
 * The scene text is linked in (scene.S) and parsed at boot into a static
 * block; the core's rows are converted to RGB565 into one of two band
 * buffers while the other one is being sent (sr_band.h). The report on the
 * console is one name=value a line. Returns 0 on success, 1 on failure.
 */
#include "scanray/scanray.h"
#include "sr_band.h"
#include "sr_board.h"

/* Image size, the core's block (size it from the memory_used= report) and
 * the bands: SR_TPL_BAND_ROWS rows each, SR_TPL_BUFFERS (1 or 2) buffers. */
#ifndef SR_TPL_WIDTH
#define SR_TPL_WIDTH 160
#endif
#ifndef SR_TPL_HEIGHT
#define SR_TPL_HEIGHT 120
#endif
#ifndef SR_TPL_BLOCK_SIZE
#define SR_TPL_BLOCK_SIZE 32768
#endif
#ifndef SR_TPL_BAND_ROWS
#define SR_TPL_BAND_ROWS 8
#endif
#ifndef SR_TPL_BUFFERS
#define SR_TPL_BUFFERS 2
#endif
#ifndef SR_TPL_SCENE_NAME
#define SR_TPL_SCENE_NAME "scene.pov"
#endif
#define SR_TPL_BPP 2                     /* RGB565 */
#if SR_TPL_BUFFERS != 1 && SR_TPL_BUFFERS != 2
#error "SR_TPL_BUFFERS must be 1 or 2"
#endif

extern const char sr_scene_text[], sr_scene_end[];

static unsigned char sr_tpl_block[SR_TPL_BLOCK_SIZE] __attribute__((aligned(8)));
static uint8_t sr_tpl_band[SR_TPL_BUFFERS][SR_TPL_BAND_ROWS * SR_TPL_WIDTH * SR_TPL_BPP];
/* the row the core renders into (RGB888) before the band sink converts it,
 * and the render's worker (counters, caches; about 4.3 KB by default) */
static uint8_t sr_tpl_row[SR_TPL_WIDTH * 3];
static sr_worker worker;

static int sr_tpl_flush(void *user, int y, int rows, const uint8_t *band)
{
    (void)user;
    return sr_board_display_start(y, rows, band, (size_t)rows * SR_TPL_WIDTH * SR_TPL_BPP);
}

static void sr_tpl_wait(void *user, const uint8_t *band)
{
    (void)user;
    sr_board_display_wait(band);
}

/* "key=value\n" on the console, without printf */
static void sr_tpl_put_kv(const char *key, unsigned long v)
{
    char buf[64];
    char digits[24];
    int n = 0, k = 0;
    while (*key && n < 32)
        buf[n++] = *key++;
    buf[n++] = '=';
    do {
        digits[k++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v);
    while (k)
        buf[n++] = digits[--k];
    buf[n++] = '\n';
    buf[n] = '\0';
    sr_board_puts(buf);
}

static void sr_tpl_report_error(const sr_error *err)
{
    sr_board_puts("scanray: " SR_TPL_SCENE_NAME ": ");
    sr_board_puts(sr_strerror(err->status));
    sr_board_puts(": ");
    sr_board_puts(err->msg);
    sr_board_puts("\n");
    sr_tpl_put_kv("error_line", (unsigned long)(err->line > 0 ? err->line : 0));
    sr_tpl_put_kv("error_col", (unsigned long)(err->col > 0 ? err->col : 0));
}

int main(void)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    sr_status st;
    sr_sink sink;
    /* the display's side of the band contract (sr_band.h) */
    sr_band_sink band = {
        .buf = { sr_tpl_band[0], SR_TPL_BUFFERS == 2 ? sr_tpl_band[SR_TPL_BUFFERS - 1] : 0 },
        .buf_size = sizeof sr_tpl_band[0],
        .rows_per_band = SR_TPL_BAND_ROWS,
        .bytes_per_pixel = SR_TPL_BPP,
        .convert = sr_pixfmt_rgb565be,     /* what the panel takes */
        .dither = SR_DITHER_BAYER4,        /* as the host CLI's --format rgb565 */
        .flush = sr_tpl_flush,
        .wait = sr_tpl_wait,
    };

    if (sr_board_init() != 0) {
        sr_board_puts("scanray: board init failed\n");
        return 1;
    }
    cfg.width = SR_TPL_WIDTH;
    cfg.height = SR_TPL_HEIGHT;
    st = sr_create(&ctx, sr_tpl_block, sizeof sr_tpl_block, &cfg, sr_scene_text,
                   (size_t)(sr_scene_end - sr_scene_text), SR_TPL_SCENE_NAME, &err);
    if (st != SR_OK) {
        sr_tpl_report_error(&err);
        return 1;
    }
    sr_tpl_put_kv("math_fixed", SR_FIXED);
    sr_tpl_put_kv("block_size", sizeof sr_tpl_block);
    sr_tpl_put_kv("memory_used", sr_memory_used(ctx));
    sr_tpl_put_kv("band_rows", SR_TPL_BAND_ROWS);
    sr_tpl_put_kv("band_buffers", SR_TPL_BUFFERS);
    sr_tpl_put_kv("band_bytes", sizeof sr_tpl_band[0]);

    sr_band_sink_bind(&band, &sink);
    st = sr_worker_init(&worker);   /* refuses a worker built with other SR_* flags */
    if (st == SR_OK)
        st = sr_render(ctx, &worker, sr_tpl_row, &sink, 0, cfg.height);
    sr_tpl_put_kv("bands", (unsigned long)band.bands);
    if (st != SR_OK || band.failed) {
        sr_board_puts("scanray: render failed: ");
        sr_board_puts(band.failed ? "the display refused a band" : sr_strerror(st));
        sr_board_puts("\n");
        return 1;
    }
    return 0;
}
