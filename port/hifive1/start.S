/* start.S - reset and trap entry of the FE310 (RV32IMAC, machine mode).
 * The mask ROM jumps to the start of flash, 0x20400000 (fe310.ld puts
 * .text.reset first). Interrupts stay off (mstatus.MIE resets to 0). */
    .option arch, +zicsr         /* csrw: binutils 2.40 splits Zicsr out of rv32imac */
    .section .text.reset, "ax"
    .global sr_rv_reset
sr_rv_reset:
    la      sp, __stack_top
    la      t0, sr_rv_trap
    csrw    mtvec, t0            /* direct mode: the address is 4-aligned */
    call    sr_rv_start          /* startup.c: never returns */
1:  j       1b

/* Any trap (an exception: no interrupt is enabled) reports from the top of
 * the stack, whatever the faulting code did to sp. */
    .balign 4
sr_rv_trap:
    la      sp, __stack_top
    j       sr_rv_trap_report
