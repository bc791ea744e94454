/* sr_rv_cycles.c - the sr_cycles_* counter of port/cortex-m/sr_cm.h on
 * RISC-V: the 64-bit minstret (instructions retired, read as two halves).
 *
 * On the FE310, minstret counts instructions and mcycle clock cycles. QEMU
 * 7.2 returns its virtual time for both (with -icount shift=0, 1 ns per
 * instruction: minstret is the instruction count). sr_cycles_calibrate()
 * measures the ratio instead of assuming it.
 */
#include "sr_cm.h"
#include "sr_rv.h"

static uint64_t sr_rv_instret(void)
{
    uint32_t hi, lo, hi2;
    do {
        SR_RV_CSRR("minstreth", hi);
        SR_RV_CSRR("minstret", lo);
        SR_RV_CSRR("minstreth", hi2);
    } while (hi != hi2);
    return ((uint64_t)hi << 32) | lo;
}

void sr_cycles_init(void)
{
}

uint64_t sr_cycles_now(void)
{
    return sr_rv_instret();
}

const char *sr_cycles_source(void)
{
    return "minstret";
}

/* Declared by sr_cm.h for the Cortex-M's SysTick; nothing calls it here. */
void sr_cm_systick(void)
{
}

uint64_t sr_cycles_calibrate(uint32_t insns)
{
    uint64_t t0 = sr_rv_instret();
    uint32_t n = insns / 2;
    /* exactly 2 instructions an iteration: addi, bnez */
    __asm__ volatile("1: addi %0, %0, -1\n\tbnez %0, 1b" : "+r"(n));
    return sr_rv_instret() - t0;
}
