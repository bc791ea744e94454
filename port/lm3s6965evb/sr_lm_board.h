/* sr_lm_board.h - the LM3S6965EVB's pins, SSI0 and status LED. */
#ifndef SR_LM_BOARD_H
#define SR_LM_BOARD_H

#include <stddef.h>
#include <stdint.h>

/* Clock the peripherals (SSI0, GPIO A, C, D, F), mux PA2/PA3/PA5 to SSI0,
 * make PC7 (OLED D/C), PD0 (SD chip select, driven high: deselected) and
 * PF0 (LED, off) outputs, and start SSI0 as an SPI master: mode 2 (clock
 * idles high, data taken on the first edge), 8-bit frames, system clock / 8
 * (1.5 MHz from the 12 MHz internal oscillator the chip runs on after
 * reset; the SSD0323 takes up to 4 MHz). */
void sr_lm_board_init(void);

/* The status LED (PF0): 1 on, 0 off. */
void sr_lm_led(int on);

/* Send n bytes over SSI0, command (dc 0) or data (dc 1) as the OLED's D/C
 * line says. Returns when the last frame has left the shift register, so
 * D/C may change after it. Bytes clocked back in are discarded. */
void sr_lm_ssi_send(int dc, const uint8_t *bytes, size_t n);

#endif
