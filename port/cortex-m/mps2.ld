/* mps2.ld - memory map of QEMU's mps2-an385 / mps2-an386 (same FPGA layout,
 * hw/arm/mps2.c):
 *
 *   0x00000000 .. 0x003fffff  ZBT SSRAM1, 4 MB    code + read-only data ("flash")
 *   0x20000000 .. 0x203fffff  ZBT SSRAM2&3, 4 MB  stack, .data, .bss
 *
 * The vector table sits at 0x0 (VTOR resets to 0): QEMU loads the initial SP
 * and the reset PC from there. .data is loaded into SSRAM1 and copied to RAM
 * at reset, as it would be from a real flash.
 *
 * The stack comes first in RAM and grows down toward 0x20000000, so an
 * overflow runs off the bottom of RAM instead of into .data/.bss; its size is
 * __stack_size: pass -Wl,--defsym,__stack_size=N *before* -T (port.mk does,
 * from SR_CM_STACK), else the default below wins.
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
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
