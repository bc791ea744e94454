/* sr_board_host.c - sr_board.h on a POSIX host, so the template runs (and
 * is tested) without a board: the display is standard output, the console
 * standard error.
 *
 * The transfer behaves like a DMA channel: start only records the band and
 * the bytes are read at wait, so a band overwritten before its wait, or a
 * second start while one is running, shows up in the output or fails the
 * run. Replace this file with your board's (see README.md).
 */
#include "sr_board.h"

#include <stdio.h>

static const uint8_t *sr_host_dma_data;   /* the transfer "running", or NULL */
static size_t sr_host_dma_len;

int sr_board_init(void)
{
    return 0;
}

void sr_board_puts(const char *s)
{
    fputs(s, stderr);
}

int sr_board_display_start(int y, int rows, const uint8_t *data, size_t len)
{
    (void)y;
    (void)rows;
    if (sr_host_dma_data) {
        fputs("scanray: display: a transfer was started while one was running\n", stderr);
        return 1;
    }
    sr_host_dma_data = data;
    sr_host_dma_len = len;
    return 0;
}

void sr_board_display_wait(const uint8_t *data)
{
    if (!sr_host_dma_data || sr_host_dma_data != data)
        return;                           /* that buffer's transfer is over */
    if (fwrite(data, 1, sr_host_dma_len, stdout) != sr_host_dma_len)
        fputs("scanray: display: write to standard output failed\n", stderr);
    sr_host_dma_data = NULL;
}
