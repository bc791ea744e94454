/* startup.c - reset and exception vectors for the Cortex-M3/M4 on MPS2.
 *
 * Reset: enable the FPU (M4F builds: before any floating-point
 * instruction), copy .data from its load address, zero .bss, paint the
 * unused stack, run main() and hand its status to semihosting's exit.
 * Faults report the stacked PC and the fault status registers and exit 3.
 */
#include "sr_cm.h"
#include "sr_semihost.h"

/* Linker-script symbols (mps2.ld); only their addresses mean anything. */
extern uint32_t __stack_bottom[], __stack_top[];
extern uint32_t __data_start[], __data_end[], __data_load[];
extern uint32_t __bss_start[], __bss_end[];

typedef void (*sr_cm_handler)(void);

void sr_cm_reset(void) __attribute__((noreturn));
void sr_cm_hardfault(void);
void sr_cm_unexpected(void);
static void sr_cm_start(void) __attribute__((noreturn, noinline));

/* The vector table (ARMv7-M ARM B1.5.3): the initial stack pointer, then
 * the handlers of exceptions 1..15. External interrupts are not enabled, so
 * none is listed. MemManage, BusFault and UsageFault stay disabled in SHCSR
 * and escalate to HardFault. */
__attribute__((section(".vectors"), used))
static const struct {
    void *initial_sp;
    sr_cm_handler handler[15];
} sr_cm_vectors = {
    __stack_top,
    {
        sr_cm_reset,        /*  1 Reset */
        sr_cm_unexpected,   /*  2 NMI */
        sr_cm_hardfault,    /*  3 HardFault */
        sr_cm_hardfault,    /*  4 MemManage */
        sr_cm_hardfault,    /*  5 BusFault */
        sr_cm_hardfault,    /*  6 UsageFault */
        0, 0, 0, 0,         /*  7-10 reserved */
        sr_cm_unexpected,   /* 11 SVCall */
        sr_cm_unexpected,   /* 12 DebugMonitor */
        0,                  /* 13 reserved */
        sr_cm_unexpected,   /* 14 PendSV */
        sr_cm_systick,      /* 15 SysTick */
    }
};

void sr_cm_reset(void)
{
#if defined(__ARM_FP)
    /* CP10 and CP11 full access (CPACR bits 20-23); the barriers make the
     * next instruction see it. Nothing before this line touches the FPU. */
    SR_SCB_CPACR |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    sr_cm_start();
}

/* Fill the stack below the current frame with the paint word. Runs on the
 * stack it paints: it stops 64 bytes under its own stack pointer. */
static void sr_cm_paint_stack(void)
{
    uint32_t *p = __stack_bottom;
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    sp -= 16;
    while (p < sp)
        *p++ = SR_CM_STACK_PAINT;
}

static void sr_cm_start(void)
{
    const uint32_t *src = __data_load;
    uint32_t *dst;
    for (dst = __data_start; dst < __data_end; dst++)
        *dst = *src++;
    for (dst = __bss_start; dst < __bss_end; dst++)
        *dst = 0;
    sr_cm_paint_stack();
    sr_semi_exit(main());
}

uint32_t sr_cm_stack_size(void)
{
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_bottom);
}

uint32_t sr_cm_stack_high_water(void)
{
    const uint32_t *p = __stack_bottom;
    while (p < __stack_top && *p == SR_CM_STACK_PAINT)
        p++;
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)p);
}

/* Which stack the exception frame went to is in EXC_RETURN bit 2; the C
 * part gets the frame pointer in r0 and EXC_RETURN in r1. A frame below
 * the stack means it overflowed: on QEMU's MPS2 the addresses under RAM are
 * unimplemented (writes vanish, reads give 0), so the report moves to the
 * top of the stack, or its own calls would fault again and lock up. */
__attribute__((naked)) void sr_cm_hardfault(void)
{
#if defined(__ARM_ARCH_6M__)
    /* ARMv6-M (the Cortex-M0 build): no IT blocks, tst of registers only,
     * and b reaches +-2 KB */
    __asm__ volatile(
        "movs  r0, #4\n\t"
        "mov   r1, lr\n\t"
        "tst   r0, r1\n\t"
        "bne   2f\n\t"
        "mrs   r0, msp\n\t"
        "b     3f\n"
        "2:\n\t"
        "mrs   r0, psp\n"
        "3:\n\t"
        "ldr   r2, =__stack_bottom\n\t"
        "cmp   r0, r2\n\t"
        "bhs   1f\n\t"
        "ldr   r2, =__stack_top\n\t"
        "mov   sp, r2\n"
        "1:\n\t"
        "ldr   r2, =sr_cm_fault_report\n\t"
        "bx    r2\n\t"
        ".ltorg\n\t");
#else
    __asm__ volatile(
        "tst   lr, #4\n\t"
        "ite   eq\n\t"
        "mrseq r0, msp\n\t"
        "mrsne r0, psp\n\t"
        "mov   r1, lr\n\t"
        "ldr   r2, =__stack_bottom\n\t"
        "cmp   r0, r2\n\t"
        "bhs   1f\n\t"
        "ldr   r2, =__stack_top\n\t"
        "mov   sp, r2\n"
        "1:\n\t"
        "b     sr_cm_fault_report\n\t"
        ".ltorg\n\t");
#endif
}

void sr_cm_fault_report(const uint32_t *frame, uint32_t exc_return)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    sr_semi_puts("scanray: fault: exception ");
    sr_semi_put_u64(ipsr & 0x1ffu);
    sr_semi_puts(" pc=");
    sr_semi_put_hex(frame[6]);
    sr_semi_puts(" lr=");
    sr_semi_put_hex(frame[5]);
    sr_semi_puts(" sp=");
    sr_semi_put_hex((uint32_t)(uintptr_t)frame);
    sr_semi_puts(" exc_return=");
    sr_semi_put_hex(exc_return);
    sr_semi_puts("\nscanray: fault: cfsr=");
    sr_semi_put_hex(SR_SCB_CFSR);
    sr_semi_puts(" hfsr=");
    sr_semi_put_hex(SR_SCB_HFSR);
    sr_semi_puts(" mmfar=");
    sr_semi_put_hex(SR_SCB_MMFAR);
    sr_semi_puts(" bfar=");
    sr_semi_put_hex(SR_SCB_BFAR);
    sr_semi_puts("\n");
    if (sr_cm_stack_high_water() >= sr_cm_stack_size())
        sr_semi_puts("scanray: fault: the stack overflowed (raise SR_CM_STACK)\n");
    sr_semi_exit(3);
}

void sr_cm_unexpected(void)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    sr_semi_puts("scanray: unexpected exception ");
    sr_semi_put_u64(ipsr & 0x1ffu);
    sr_semi_puts("\n");
    sr_semi_exit(3);
}
