/* sr_lm3s.h - the LM3S6965 registers this port touches (Stellaris LM3S6965
 * datasheet; the same map QEMU's lm3s6965evb models in hw/arm/stellaris.c,
 * hw/gpio/pl061.c and hw/ssi/pl022.c), and the EVB's wiring:
 *
 *   SSI0 (PA2 clock, PA3 frame select, PA5 TX)  the OLED's serial input
 *   PC7   OLED D/C#: low = command bytes, high = display data
 *   PD0   microSD card chip select, active low: held high (deselected) so
 *         only the OLED listens (QEMU ties the OLED's select to it, active
 *         high, so the same level selects the panel there)
 *   PF0   the green status LED, active high
 */
#ifndef SR_LM3S_H
#define SR_LM3S_H

#include <stdint.h>

#define SR_LM_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* System control: run-mode clock gating. A peripheral's registers may only
 * be touched a few clocks after its RCGC bit is set. */
#define SR_SYSCTL_BASE  0x400FE000u
#define SR_SYSCTL_RCGC1 SR_LM_REG(SR_SYSCTL_BASE + 0x104u)
#define SR_SYSCTL_RCGC2 SR_LM_REG(SR_SYSCTL_BASE + 0x108u)
#define SR_RCGC1_SSI0   (1u << 4)
#define SR_RCGC2_GPIO(port) (1u << (port))   /* port 0 = A .. 6 = G */

/* GPIO ports (APB aperture). DATA is address-masked: bits 9:2 of the offset
 * select which pins a read or write affects, so writing pin mask m goes to
 * base + (m << 2) and leaves the other pins alone. */
#define SR_GPIO_A 0x40004000u
#define SR_GPIO_C 0x40006000u
#define SR_GPIO_D 0x40007000u
#define SR_GPIO_F 0x40025000u
#define SR_GPIO_DATA(base, mask) SR_LM_REG((base) + ((uint32_t)(mask) << 2))
#define SR_GPIO_DIR(base)   SR_LM_REG((base) + 0x400u)   /* 1 = output */
#define SR_GPIO_AFSEL(base) SR_LM_REG((base) + 0x420u)   /* 1 = peripheral */
#define SR_GPIO_DR8R(base)  SR_LM_REG((base) + 0x508u)   /* 8 mA drive */
#define SR_GPIO_PUR(base)   SR_LM_REG((base) + 0x510u)   /* weak pull-up */
#define SR_GPIO_DEN(base)   SR_LM_REG((base) + 0x51Cu)   /* digital enable */

#define SR_PIN_SSI0_CLK (1u << 2)   /* PA2 */
#define SR_PIN_SSI0_FSS (1u << 3)   /* PA3 */
#define SR_PIN_SSI0_TX  (1u << 5)   /* PA5 */
#define SR_PIN_OLED_DC  (1u << 7)   /* PC7 */
#define SR_PIN_SD_CS    (1u << 0)   /* PD0 */
#define SR_PIN_LED      (1u << 0)   /* PF0 */

/* SSI0, an ARM PrimeCell PL022 */
#define SR_SSI0_BASE  0x40008000u
#define SR_SSI0_CR0   SR_LM_REG(SR_SSI0_BASE + 0x000u)
#define SR_SSI0_CR1   SR_LM_REG(SR_SSI0_BASE + 0x004u)
#define SR_SSI0_DR    SR_LM_REG(SR_SSI0_BASE + 0x008u)
#define SR_SSI0_SR    SR_LM_REG(SR_SSI0_BASE + 0x00Cu)
#define SR_SSI0_CPSR  SR_LM_REG(SR_SSI0_BASE + 0x010u)
/* CR0: serial clock rate (bits 15:8), SPH (7), SPO (6), frame format
 * (5:4, 0 = Freescale SPI), data size - 1 (3:0) */
#define SR_SSI_CR0_SCR(n) ((uint32_t)(n) << 8)
#define SR_SSI_CR0_SPO    (1u << 6)
#define SR_SSI_CR0_DSS8   7u
#define SR_SSI_CR1_SSE    (1u << 1)   /* enable; MS (bit 2) = 0: master */
#define SR_SSI_SR_TFE     (1u << 0)   /* transmit FIFO empty */
#define SR_SSI_SR_TNF     (1u << 1)   /* transmit FIFO not full */
#define SR_SSI_SR_RNE     (1u << 2)   /* receive FIFO not empty */
#define SR_SSI_SR_BSY     (1u << 4)   /* a frame is being shifted */

#endif
