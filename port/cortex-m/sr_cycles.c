/* sr_cycles.c - a 64-bit cycle count from the DWT or from SysTick.
 *
 * DWT CYCCNT is the natural choice, but it is optional in the architecture
 * and QEMU (7.2) does not model the DWT at all: 0xE0001000 is an unassigned
 * PPB area and DEMCR an unknown NVIC offset (reads give 0, writes are
 * dropped, both logged by -d unimp,guest_errors; no fault). So the counter
 * is tried and kept only if it advances. Otherwise SysTick runs from the processor
 * clock (CLKSOURCE=1) over its full 24-bit range, and its wrap interrupt
 * counts the periods.
 *
 * Under QEMU the processor clock is a fixed 25 MHz of virtual time, and with
 * -icount shift=0 an instruction takes 1 ns of it: a tick is 40
 * instructions. sr_cycles_calibrate() measures that instead of assuming it.
 */
#include "sr_cm.h"

#define SR_SYST_RELOAD 0x00FFFFFFu   /* 24 bits: a period of 2^24 ticks */

enum { SR_CYC_NONE, SR_CYC_DWT, SR_CYC_SYSTICK };

/* Written by the SysTick handler, read by the render loop's timer calls. */
static volatile uint32_t sr_cyc_wraps;
static volatile uint32_t sr_cyc_dwt_hi, sr_cyc_dwt_last;
static int sr_cyc_source;

void sr_cm_systick(void)
{
    sr_cyc_wraps++;
}

static void sr_cyc_spin(uint32_t n)
{
    /* exactly 2 instructions an iteration: subs, bne */
#if defined(__ARM_ARCH_6M__)
    /* GCC passes Thumb-1 inline assembly in divided syntax */
    __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n\tbne 1b\n\t.syntax divided" : "+r"(n) :: "cc");
#else
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) :: "cc");
#endif
}

/* Is there a DWT with a cycle counter, and does it count? */
static int sr_cyc_dwt_works(void)
{
    uint32_t a, b;
    SR_DEMCR |= SR_DEMCR_TRCENA;
    if (SR_DWT_CTRL & (1u << 25))          /* NOCYCCNT */
        return 0;
    SR_DWT_CYCCNT = 0;
    SR_DWT_CTRL |= 1u;                      /* CYCCNTENA */
    a = SR_DWT_CYCCNT;
    sr_cyc_spin(1000);
    b = SR_DWT_CYCCNT;
    return b != a;
}

void sr_cycles_init(void)
{
    if (sr_cyc_dwt_works()) {
        sr_cyc_source = SR_CYC_DWT;
        return;
    }
    sr_cyc_source = SR_CYC_SYSTICK;
    sr_cyc_wraps = 0;
    SR_SYST_RVR = SR_SYST_RELOAD;
    SR_SYST_CVR = 0;                        /* any write clears it: reloads now */
    SR_SYST_CSR = 7u;                       /* CLKSOURCE=cpu, TICKINT, ENABLE */
    /* The cleared counter reads 0 until the next tick reloads it; 0 would
     * mean "end of a period" below. Start counting from the reload. */
    while (SR_SYST_CVR == 0)
        ;
    SR_SCB_ICSR = SR_ICSR_PENDSTCLR;
    sr_cyc_wraps = 0;
}

static uint64_t sr_cyc_systick_now(void)
{
    uint32_t w, v, pending;
    do {
        w = sr_cyc_wraps;
        v = SR_SYST_CVR;
        pending = SR_SCB_ICSR & SR_ICSR_PENDSTSET;
    } while (w != sr_cyc_wraps);
    /* The counter reloaded but its interrupt has not run yet: v is from the
     * new period (near the top, as it counts down) and w from the old one. */
    if (pending && v > SR_SYST_RELOAD / 2)
        w++;
    return ((uint64_t)w << 24) + (SR_SYST_RELOAD - v);
}

/* The DWT counter is 32 bits: extend it on each read (reads must come at
 * least once per 2^32 cycles, which a render's start/stop pair does not
 * guarantee on a fast core; fine for the measurements made here). */
static uint64_t sr_cyc_dwt_now(void)
{
    uint32_t c = SR_DWT_CYCCNT;
    if (c < sr_cyc_dwt_last)
        sr_cyc_dwt_hi++;
    sr_cyc_dwt_last = c;
    return ((uint64_t)sr_cyc_dwt_hi << 32) | c;
}

uint64_t sr_cycles_now(void)
{
    if (sr_cyc_source == SR_CYC_DWT)
        return sr_cyc_dwt_now();
    if (sr_cyc_source == SR_CYC_SYSTICK)
        return sr_cyc_systick_now();
    return 0;
}

const char *sr_cycles_source(void)
{
    return sr_cyc_source == SR_CYC_DWT ? "dwt" : sr_cyc_source == SR_CYC_SYSTICK ? "systick" : "none";
}

uint64_t sr_cycles_calibrate(uint32_t insns)
{
    uint64_t t0 = sr_cycles_now();
    sr_cyc_spin(insns / 2);
    return sr_cycles_now() - t0;
}
