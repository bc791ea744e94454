/* startup.c - reset and exception vectors for the nRF51822's Cortex-M0
 * (ARMv6-M: no CFSR/HFSR, no IT blocks, Thumb-1 only).
 *
 * Reset: .data copy, .bss zero, stack paint (port/common/sr_bm_stack.c),
 * main() (port/cortex-m/main.c), its status to semihosting's exit. A
 * HardFault (every fault on v6-M) reports the stacked PC and LR and exits 3.
 */
#include "sr_bm.h"
#include "sr_cm.h"
#include "sr_semihost.h"

extern uint32_t __stack_top[];

typedef void (*sr_mb_handler)(void);

void sr_mb_reset(void) __attribute__((noreturn));
void sr_mb_hardfault(void);
void sr_mb_fault_report(const uint32_t *frame, uint32_t exc_return) __attribute__((noreturn));
void sr_mb_unexpected(void);

/* ARMv6-M ARM B1.5.2: the initial SP, then exceptions 1..15. No external
 * interrupt is enabled, so none is listed. */
__attribute__((section(".vectors"), used))
static const struct {
    void *initial_sp;
    sr_mb_handler handler[15];
} sr_mb_vectors = {
    __stack_top,
    {
        sr_mb_reset,        /*  1 Reset */
        sr_mb_unexpected,   /*  2 NMI */
        sr_mb_hardfault,    /*  3 HardFault */
        0, 0, 0, 0, 0, 0, 0,/*  4-10 reserved on v6-M */
        sr_mb_unexpected,   /* 11 SVCall */
        0, 0,               /* 12-13 reserved */
        sr_mb_unexpected,   /* 14 PendSV */
        sr_cm_systick,      /* 15 SysTick (port/cortex-m/sr_cycles.c) */
    }
};

void sr_mb_reset(void)
{
    sr_bm_init_memory();
    sr_semi_exit(main());
}

/* The frame went to MSP or PSP (EXC_RETURN bit 2). A frame below the stack
 * means it overflowed: report from the top of the stack. Thumb-1 only. */
__attribute__((naked)) void sr_mb_hardfault(void)
{
    __asm__ volatile(
        "movs  r0, #4\n\t"
        "mov   r1, lr\n\t"
        "tst   r0, r1\n\t"
        "bne   1f\n\t"
        "mrs   r0, msp\n\t"
        "b     2f\n"
        "1:\n\t"
        "mrs   r0, psp\n"
        "2:\n\t"
        "ldr   r2, =__stack_bottom\n\t"
        "cmp   r0, r2\n\t"
        "bhs   3f\n\t"
        "ldr   r2, =__stack_top\n\t"
        "mov   sp, r2\n"
        "3:\n\t"
        "ldr   r2, =sr_mb_fault_report\n\t"
        "bx    r2\n\t"
        ".ltorg\n\t");
}

void sr_mb_fault_report(const uint32_t *frame, uint32_t exc_return)
{
    extern uint32_t __stack_bottom[];
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    sr_semi_puts("scanray: fault: exception ");
    sr_semi_put_u64(ipsr & 0x3fu);
    /* a frame below the stack is below RAM: reading it would fault again
     * (a lockup on v6-M), so its PC and LR are not shown */
    if (frame >= __stack_bottom) {
        sr_semi_puts(" pc=");
        sr_semi_put_hex(frame[6]);
        sr_semi_puts(" lr=");
        sr_semi_put_hex(frame[5]);
    }
    sr_semi_puts(" sp=");
    sr_semi_put_hex((uint32_t)(uintptr_t)frame);
    sr_semi_puts(" exc_return=");
    sr_semi_put_hex(exc_return);
    sr_semi_puts("\n");
    if (frame < __stack_bottom || sr_cm_stack_high_water() >= sr_cm_stack_size())
        sr_semi_puts("scanray: fault: the stack overflowed (raise SR_MB_STACK)\n");
    sr_semi_exit(3);
}

void sr_mb_unexpected(void)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    sr_semi_puts("scanray: unexpected exception ");
    sr_semi_put_u64(ipsr & 0x3fu);
    sr_semi_puts("\n");
    sr_semi_exit(3);
}
