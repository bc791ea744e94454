/* sr_cm.h - the Cortex-M port's own interfaces: System Control Space
 * registers it touches, the stack meter and the cycle counter. */
#ifndef SR_CM_H
#define SR_CM_H

#include <stdint.h>

#define SR_CM_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* System Control Block (ARMv7-M ARM, B3.2) */
#define SR_SCB_ICSR   SR_CM_REG(0xE000ED04u)
#define SR_SCB_CCR    SR_CM_REG(0xE000ED14u)
#define SR_SCB_CFSR   SR_CM_REG(0xE000ED28u)
#define SR_SCB_HFSR   SR_CM_REG(0xE000ED2Cu)
#define SR_SCB_MMFAR  SR_CM_REG(0xE000ED34u)
#define SR_SCB_BFAR   SR_CM_REG(0xE000ED38u)
#define SR_SCB_CPACR  SR_CM_REG(0xE000ED88u)
#define SR_ICSR_PENDSTSET (1u << 26)
#define SR_ICSR_PENDSTCLR (1u << 25)

/* SysTick (B3.3) */
#define SR_SYST_CSR   SR_CM_REG(0xE000E010u)
#define SR_SYST_RVR   SR_CM_REG(0xE000E014u)
#define SR_SYST_CVR   SR_CM_REG(0xE000E018u)

/* DWT cycle counter (C1.8) and its enable in DEMCR */
#define SR_DWT_CTRL   SR_CM_REG(0xE0001000u)
#define SR_DWT_CYCCNT SR_CM_REG(0xE0001004u)
#define SR_DEMCR      SR_CM_REG(0xE000EDFCu)
#define SR_DEMCR_TRCENA (1u << 24)

/* Stack meter: the reset code paints the unused stack with this word;
 * the high-water mark is how far down the paint has been overwritten. */
#define SR_CM_STACK_PAINT 0x5AC4B00Bu
uint32_t sr_cm_stack_size(void);
uint32_t sr_cm_stack_high_water(void);   /* bytes; == size: overflowed */

/* Cycle counter: the DWT CYCCNT when the core has one that counts, else
 * SysTick on the processor clock, extended to 64 bits by its wrap
 * interrupt. sr_cycles_init() picks one and starts it. */
void sr_cycles_init(void);
uint64_t sr_cycles_now(void);
const char *sr_cycles_source(void);      /* "dwt" or "systick" */
/* Counts `insns` instructions (a two-instruction loop) and returns the
 * counter ticks they took: with QEMU's -icount, instructions per tick. */
uint64_t sr_cycles_calibrate(uint32_t insns);
void sr_cm_systick(void);                /* the SysTick exception handler */

/* The fault path: stacked frame of the faulting code (r0-r3, r12, lr, pc,
 * xpsr), reported through semihosting; exits with status 3. */
void sr_cm_fault_report(const uint32_t *frame, uint32_t exc_return) __attribute__((noreturn));

int main(void);

#endif
