/* sr_ssd0323.h - the EVB's OSRAM Pictiva 128x64 OLED, a Solomon SSD0323
 * controller on SSI0: 16 grey levels, two pixels a byte (the left one in
 * the high nibble), RAM of 64 columns (byte pairs) by 80 rows of which the
 * panel shows 64. */
#ifndef SR_SSD0323_H
#define SR_SSD0323_H

#include <stdint.h>

#define SR_SSD0323_WIDTH  128
#define SR_SSD0323_HEIGHT 64

/* The controller's init sequence (display off, geometry, drive settings,
 * grey-scale table, display on) and the whole RAM cleared to black.
 * sr_lm_board_init() first. */
void sr_ssd0323_init(void);

/* Write one row of pixels x .. x+2*nbytes-1 (x even) at row y: the window
 * is set to that row, then the bytes go out as display data. */
void sr_ssd0323_row(int x, int y, const uint8_t *gray4, int nbytes);

#endif
