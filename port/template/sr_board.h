/* sr_board.h - what a board gives port/template/main.c. A new board
 * implements these four functions (sr_board_host.c is the host's version:
 * the "display" is standard output, the console standard error). */
#ifndef SR_BOARD_H
#define SR_BOARD_H

#include <stddef.h>
#include <stdint.h>

/* Clocks, pins, the display controller's init sequence. 0 on success. */
int sr_board_init(void);

/* One line of text for whoever is watching (UART, semihosting, RTT). */
void sr_board_puts(const char *s);

/* Start sending image rows y .. y+rows-1 (len bytes, RGB565 big-endian) to
 * the display: set the controller's window, start the DMA or SPI transfer.
 * May return before the transfer ends; main.c does not touch data again
 * before sr_board_display_wait(data). Non-zero: the transfer cannot start
 * (the render is aborted). */
int sr_board_display_start(int y, int rows, const uint8_t *data, size_t len);

/* Block until the transfer started from data has ended (DMA complete). */
void sr_board_display_wait(const uint8_t *data);

#endif
