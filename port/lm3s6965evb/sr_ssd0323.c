/* sr_ssd0323.c - SSD0323 commands over SSI0 (SSD0323 datasheet; values as
 * the vendor's EVB driver sets them for this panel, OSRAM app note AN018).
 *
 * Each command goes out with D/C low, its parameters too; a NOP (0xE3)
 * follows each one, as the vendor's sequence does. QEMU's model
 * (hw/display/ssd0323.c) implements the window (0x15, 0x75) and the address
 * increment of the remap (0xA0 bit 2), and accepts and ignores the rest.
 */
#include "sr_ssd0323.h"
#include "sr_lm_board.h"

#define SR_SSD_SET_COLUMNS  0x15   /* first, last column (byte pair) */
#define SR_SSD_SET_ROWS     0x75   /* first, last row */
#define SR_SSD_CONTRAST     0x81
#define SR_SSD_HALF_CURRENT 0x85
#define SR_SSD_REMAP        0xA0
#define SR_SSD_START_LINE   0xA1
#define SR_SSD_OFFSET       0xA2
#define SR_SSD_MODE_NORMAL  0xA4
#define SR_SSD_MULTIPLEX    0xA8
#define SR_SSD_DCDC         0xAD
#define SR_SSD_DISPLAY_OFF  0xAE
#define SR_SSD_DISPLAY_ON   0xAF
#define SR_SSD_PHASE        0xB1
#define SR_SSD_ROW_PERIOD   0xB2
#define SR_SSD_CLOCK        0xB3
#define SR_SSD_GREY_TABLE   0xB8
#define SR_SSD_PRECHARGE    0xBC
#define SR_SSD_VCOMH        0xBE
#define SR_SSD_VSL          0xBF
#define SR_SSD_NOP          0xE3

/* Remap 0x52: COM split odd/even (bit 6) and COM remap (bit 4), as the panel
 * is wired; nibble remap (bit 1) so the high nibble is the left pixel;
 * horizontal address increment (bit 2 clear): a data byte advances the
 * column, then the row, inside the window. */
#define SR_SSD_REMAP_EVB    0x52
#define SR_SSD_OFFSET_EVB   0x4C   /* RAM row 0 at the panel's top line */

/* Length-prefixed commands, each ending in a NOP. */
static const uint8_t sr_ssd_init_seq[] = {
    2, SR_SSD_DISPLAY_OFF, SR_SSD_NOP,
    4, SR_SSD_SET_COLUMNS, 0, 63, SR_SSD_NOP,
    4, SR_SSD_SET_ROWS, 0, 79, SR_SSD_NOP,
    3, SR_SSD_CONTRAST, 50, SR_SSD_NOP,
    2, SR_SSD_HALF_CURRENT, SR_SSD_NOP,
    3, SR_SSD_REMAP, SR_SSD_REMAP_EVB, SR_SSD_NOP,
    3, SR_SSD_START_LINE, 0, SR_SSD_NOP,
    3, SR_SSD_OFFSET, SR_SSD_OFFSET_EVB, SR_SSD_NOP,
    2, SR_SSD_MODE_NORMAL, SR_SSD_NOP,
    3, SR_SSD_MULTIPLEX, 63, SR_SSD_NOP,          /* 64 lines */
    3, SR_SSD_PHASE, 0x22, SR_SSD_NOP,
    3, SR_SSD_ROW_PERIOD, 70, SR_SSD_NOP,
    3, SR_SSD_CLOCK, 0xF1, SR_SSD_NOP,
    3, SR_SSD_VSL, 0x0D, SR_SSD_NOP,
    3, SR_SSD_VCOMH, 0x02, SR_SSD_NOP,
    3, SR_SSD_PRECHARGE, 0x10, SR_SSD_NOP,
    /* pulse widths of grey levels 1..15, two 4-bit steps a byte */
    10, SR_SSD_GREY_TABLE, 0x01, 0x11, 0x22, 0x32, 0x43, 0x54, 0x65, 0x76, SR_SSD_NOP,
    3, SR_SSD_DCDC, 0x03, SR_SSD_NOP,             /* DC-DC converter on */
};

static void sr_ssd_command(const uint8_t *bytes, int n)
{
    sr_lm_ssi_send(0, bytes, (size_t)n);
}

void sr_ssd0323_init(void)
{
    static const uint8_t zeros[16] = { 0 };
    static const uint8_t on[] = { SR_SSD_DISPLAY_ON, SR_SSD_NOP };
    unsigned i;
    int b;

    for (i = 0; i < sizeof sr_ssd_init_seq; i += 1u + sr_ssd_init_seq[i])
        sr_ssd_command(sr_ssd_init_seq + i + 1, sr_ssd_init_seq[i]);
    /* the window is the whole RAM (64 x 80 bytes): clear it, then light up */
    for (b = 0; b < 64 * 80; b += (int)sizeof zeros)
        sr_lm_ssi_send(1, zeros, sizeof zeros);
    sr_ssd_command(on, (int)sizeof on);
}

void sr_ssd0323_row(int x, int y, const uint8_t *gray4, int nbytes)
{
    uint8_t win[8];
    win[0] = SR_SSD_SET_COLUMNS;
    win[1] = (uint8_t)(x / 2);
    win[2] = (uint8_t)(x / 2 + nbytes - 1);
    win[3] = SR_SSD_NOP;
    win[4] = SR_SSD_SET_ROWS;
    win[5] = (uint8_t)y;
    win[6] = (uint8_t)y;
    win[7] = SR_SSD_NOP;
    sr_ssd_command(win, (int)sizeof win);
    sr_lm_ssi_send(1, gray4, (size_t)nbytes);
}
