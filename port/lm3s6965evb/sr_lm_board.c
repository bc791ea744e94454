/* sr_lm_board.c - pins, SSI0 and the LED of the LM3S6965EVB, polled. */
#include "sr_lm_board.h"
#include "sr_lm3s.h"

void sr_lm_board_init(void)
{
    volatile uint32_t settle;

    SR_SYSCTL_RCGC1 |= SR_RCGC1_SSI0;
    SR_SYSCTL_RCGC2 |= SR_RCGC2_GPIO(0) | SR_RCGC2_GPIO(2) | SR_RCGC2_GPIO(3) | SR_RCGC2_GPIO(5);
    /* three clocks before the gated blocks answer (datasheet, RCGCn) */
    settle = SR_SYSCTL_RCGC2;
    settle = SR_SYSCTL_RCGC2;
    (void)settle;

    /* SSI0's pins: peripheral function, 8 mA, pulled up as the vendor's
     * OLED driver does (the clock idles high) */
    SR_GPIO_AFSEL(SR_GPIO_A) |= SR_PIN_SSI0_CLK | SR_PIN_SSI0_FSS | SR_PIN_SSI0_TX;
    SR_GPIO_DR8R(SR_GPIO_A) |= SR_PIN_SSI0_CLK | SR_PIN_SSI0_FSS | SR_PIN_SSI0_TX;
    SR_GPIO_PUR(SR_GPIO_A) |= SR_PIN_SSI0_CLK | SR_PIN_SSI0_FSS | SR_PIN_SSI0_TX;
    SR_GPIO_DEN(SR_GPIO_A) |= SR_PIN_SSI0_CLK | SR_PIN_SSI0_FSS | SR_PIN_SSI0_TX;

    /* outputs: the direction first (a DATA write only reaches output pins) */
    SR_GPIO_DIR(SR_GPIO_C) |= SR_PIN_OLED_DC;
    SR_GPIO_DEN(SR_GPIO_C) |= SR_PIN_OLED_DC;
    SR_GPIO_DIR(SR_GPIO_D) |= SR_PIN_SD_CS;
    SR_GPIO_DEN(SR_GPIO_D) |= SR_PIN_SD_CS;
    SR_GPIO_DATA(SR_GPIO_D, SR_PIN_SD_CS) = SR_PIN_SD_CS;
    SR_GPIO_DIR(SR_GPIO_F) |= SR_PIN_LED;
    SR_GPIO_DR8R(SR_GPIO_F) |= SR_PIN_LED;
    SR_GPIO_DEN(SR_GPIO_F) |= SR_PIN_LED;
    SR_GPIO_DATA(SR_GPIO_F, SR_PIN_LED) = 0;

    /* SSI0: disabled while configured; SSIClk = SysClk / (CPSDVSR * (1 + SCR))
     * = 12 MHz / (2 * 4) = 1.5 MHz on the internal oscillator the chip runs
     * on out of reset (this port leaves the clock as reset sets it) */
    SR_SSI0_CR1 = 0;
    SR_SSI0_CPSR = 2;
    SR_SSI0_CR0 = SR_SSI_CR0_SCR(3) | SR_SSI_CR0_SPO | SR_SSI_CR0_DSS8;
    SR_SSI0_CR1 = SR_SSI_CR1_SSE;
    while (SR_SSI0_SR & SR_SSI_SR_RNE)   /* whatever a previous run left */
        (void)SR_SSI0_DR;
}

void sr_lm_led(int on)
{
    SR_GPIO_DATA(SR_GPIO_F, SR_PIN_LED) = on ? SR_PIN_LED : 0u;
}

void sr_lm_ssi_send(int dc, const uint8_t *bytes, size_t n)
{
    size_t sent = 0;

    /* every earlier frame has left (sr_lm_ssi_send returns only then), so
     * D/C changes between bytes, never under one */
    SR_GPIO_DATA(SR_GPIO_C, SR_PIN_OLED_DC) = dc ? SR_PIN_OLED_DC : 0u;
    /* Keep the 8-frame transmit FIFO fed and the receive FIFO drained: a
     * full receive FIFO stalls the PL022 (it shifts a frame only when there
     * is room for the reply). */
    while (sent < n) {
        uint32_t sr = SR_SSI0_SR;
        if (sr & SR_SSI_SR_RNE)
            (void)SR_SSI0_DR;
        if (sr & SR_SSI_SR_TNF)
            SR_SSI0_DR = bytes[sent++];
    }
    while ((SR_SSI0_SR & (SR_SSI_SR_TFE | SR_SSI_SR_BSY)) != SR_SSI_SR_TFE) {
        if (SR_SSI0_SR & SR_SSI_SR_RNE)
            (void)SR_SSI0_DR;
    }
    while (SR_SSI0_SR & SR_SSI_SR_RNE)
        (void)SR_SSI0_DR;
}
