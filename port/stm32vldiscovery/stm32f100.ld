/* stm32f100.ld - memory map of the STM32F100RB on the STM32VLDISCOVERY, as
 * QEMU's stm32vldiscovery models it (hw/arm/stm32f100_soc.c):
 *
 *   0x08000000 .. 0x0801ffff  flash, 128 KB (aliased at 0x00000000: the
 *                             core fetches the vector table there)
 *   0x20000000 .. 0x20001fff  SRAM, 8 KB: stack, .data, .bss
 *
 * The image is linked at 0x08000000, where a real board's flash is; the
 * alias at 0 is what the processor boots from (VTOR = 0).
 *
 * The stack comes first in RAM and grows down toward 0x20000000, below
 * which nothing is mapped: an overflow faults instead of running into
 * .data/.bss. __stack_size: pass -Wl,--defsym,__stack_size=N before -T
 * (port.mk does, from SR_VL_STACK). The link fails if stack + .data + .bss
 * do not fit in the 8 KB.
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 128K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 8K
}

ENTRY(sr_cm_reset)

__stack_size = DEFINED(__stack_size) ? __stack_size : 3K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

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

ASSERT(__bss_end <= ORIGIN(RAM) + LENGTH(RAM), "stack + .data + .bss exceed the STM32F100's 8 KB of SRAM: lower SR_VL_STACK or SR_VL_BLOCK")
