/* startup.c - the C half of the FE310's reset and trap (start.S): memory
 * set-up (port/common/sr_bm_stack.c), main() (port/cortex-m/main.c), its
 * status to semihosting's exit; a trap reports mcause/mepc/mtval and exits 3.
 */
#include "sr_bm.h"
#include "sr_cm.h"
#include "sr_rv.h"
#include "sr_semihost.h"

void sr_rv_start(void) __attribute__((noreturn));
void sr_rv_trap_report(void) __attribute__((noreturn));

void sr_rv_start(void)
{
    sr_bm_init_memory();
    sr_semi_exit(main());
}

void sr_rv_trap_report(void)
{
    extern uint32_t __stack_bottom[];
    uint32_t cause, epc, tval;
    SR_RV_CSRR("mcause", cause);
    SR_RV_CSRR("mepc", epc);
    SR_RV_CSRR("mtval", tval);
    sr_semi_puts("scanray: fault: mcause=");
    sr_semi_put_hex(cause);
    sr_semi_puts(" pc=");
    sr_semi_put_hex(epc);
    sr_semi_puts(" mtval=");
    sr_semi_put_hex(tval);
    sr_semi_puts("\n");
    /* a load or store access fault (mcause 5, 7) just under the stack,
     * which starts at the bottom of RAM: the stack overflowed */
    if (((cause == 5u || cause == 7u) && tval < (uint32_t)(uintptr_t)__stack_bottom &&
         (uint32_t)(uintptr_t)__stack_bottom - tval <= 4096u) ||
        sr_cm_stack_high_water() >= sr_cm_stack_size())
        sr_semi_puts("scanray: fault: the stack overflowed (raise SR_HF_STACK)\n");
    sr_semi_exit(3);
}
