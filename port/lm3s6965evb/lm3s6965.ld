/* lm3s6965.ld - memory map of the LM3S6965 (and QEMU's lm3s6965evb, which
 * sizes both from the chip's DC0 register):
 *
 *   0x00000000 .. 0x0003ffff  flash, 256 KB   vectors, code, read-only data
 *   0x20000000 .. 0x2000ffff  SRAM, 64 KB     stack, .data, .bss
 *
 * The vector table sits at 0x0: the chip (and QEMU) load the initial SP and
 * the reset PC from there. .data is copied from flash at reset.
 *
 * As in port/cortex-m/mps2.ld, the stack comes first in SRAM and grows down
 * toward 0x20000000, so an overflow runs off the bottom of SRAM (a bus
 * fault) instead of into .data/.bss; its size is __stack_size: pass
 * -Wl,--defsym,__stack_size=N *before* -T (port.mk does, from SR_LM_STACK).
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}

ENTRY(sr_cm_reset)

__stack_size = DEFINED(__stack_size) ? __stack_size : 16K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    /* unwind tables libgcc's helpers may carry; nothing here unwinds */
    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        __stack_bottom = .;
        . += __stack_size;
        . = ALIGN(8);
        __stack_top = .;
    } > RAM

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
}
