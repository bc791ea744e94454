/* order.c - the order in which rows are rendered and handed to a sink.
 *
 * Top-down is the stream order of a PPM file. Interlaced order serves a
 * slow board driving a display: it renders every 8th row first, then the
 * rows halfway between, then the quarters, then the odd rows (the row
 * passes of PNG's Adam7), so the whole picture is on the screen, coarsely,
 * after the first eighth of the frame's rows. Each row is rendered exactly
 * once, and its bytes are those of a top-down render: the order changes
 * when a row arrives, never what it holds.
 *
 * Pass  first row  step  rows it stands for until a later pass draws them
 *   0      0        8     8
 *   1      4        8     4
 *   2      2        4     2
 *   3      1        2     1
 * Rows are counted from y0, so a band (--lines) is interlaced on its own.
 * Only shifts and adds: no division on a Cortex-M0.
 */
#include "scene.h"

static const unsigned char sr_pass_first[4] = { 0, 4, 2, 1 };
static const unsigned char sr_pass_shift[4] = { 3, 3, 2, 1 };   /* step = 1 << shift */

/* Rows of a band of n rows that pass p draws: ceil((n - first) / step). */
static int sr_pass_rows(int n, int p)
{
    int first = sr_pass_first[p];
    if (n <= first)
        return 0;
    return ((n - first - 1) >> sr_pass_shift[p]) + 1;
}

/* The i-th row's pass and its offset from y0; -1 outside 0..n-1. */
static int sr_order_locate(sr_order order, int n, int i, int *pass)
{
    int p;
    if (n <= 0 || i < 0 || i >= n)
        return -1;
    if (order != SR_ORDER_INTERLACED) {
        *pass = 3;
        return i;
    }
    for (p = 0; p < 4; p++) {
        int rows = sr_pass_rows(n, p);
        if (i < rows) {
            *pass = p;
            return sr_pass_first[p] + (i << sr_pass_shift[p]);
        }
        i -= rows;
    }
    return -1;   /* not reached: the passes cover the band */
}

int sr_order_row(sr_order order, int y0, int y1, int i)
{
    int pass, r = sr_order_locate(order, y1 - y0, i, &pass);
    return r < 0 ? -1 : y0 + r;
}

int sr_order_span(sr_order order, int y0, int y1, int i)
{
    int pass, n = y1 - y0, r = sr_order_locate(order, n, i, &pass), span;
    if (r < 0)
        return 0;
    span = order == SR_ORDER_INTERLACED ? 8 >> pass : 1;
    return r + span > n ? n - r : span;
}

sr_status sr_render_ordered(const sr_context *ctx, sr_worker *w, uint8_t *row, const sr_sink *sink,
                            int y0, int y1, sr_order order)
{
    sr_status st = SR_OK;
    int i;
    if (order == SR_ORDER_TOP_DOWN)
        return sr_render(ctx, w, row, sink, y0, y1);
    if (!ctx || !w || w->layout != SR_WORKER_LAYOUT || !row || !sink ||
        order != SR_ORDER_INTERLACED || y0 < 0 || y1 > ctx->cfg.height || y0 > y1)
        return SR_ERR_ARG;
    if (sink->begin && sink->begin(sink->user, ctx->cfg.width, ctx->cfg.height, y0, y1))
        st = SR_ERR_ABORTED;
    for (i = 0; st == SR_OK && i < y1 - y0; i++) {
        int y = sr_order_row(order, y0, y1, i);
        st = sr_render_line(ctx, w, y, row);
        if (st == SR_OK && sink->lines && sink->lines(sink->user, y, 1, row))
            st = SR_ERR_ABORTED;
        if (st == SR_OK && sink->progress)
            sink->progress(sink->user, i + 1, y1 - y0);
    }
    if (sink->end)
        sink->end(sink->user, st);
    return st;
}
