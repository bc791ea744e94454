/* sr_bm_stack.c - the stack meter of a bare-metal board (any CPU): the
 * reset code paints the unused stack with SR_CM_STACK_PAINT, main.c asks
 * how deep it was overwritten. The linker script defines __stack_bottom and
 * __stack_top (the stack grows down from the top).
 */
#include "sr_cm.h"
#include "sr_bm.h"

extern uint32_t __stack_bottom[], __stack_top[];

/* Runs on the stack it paints: stops 64 bytes under its own frame. */
void sr_bm_paint_stack(void)
{
    uint32_t *p = __stack_bottom;
    uint32_t *end = (uint32_t *)__builtin_frame_address(0) - 16;
    while (p < end)
        *p++ = SR_CM_STACK_PAINT;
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

/* .data from its load address in flash, .bss zeroed, the stack painted. */
void sr_bm_init_memory(void)
{
    extern uint32_t __data_start[], __data_end[], __data_load[];
    extern uint32_t __bss_start[], __bss_end[];
    const uint32_t *src = __data_load;
    uint32_t *dst;
    for (dst = __data_start; dst < __data_end; dst++)
        *dst = *src++;
    for (dst = __bss_start; dst < __bss_end; dst++)
        *dst = 0;
    sr_bm_paint_stack();
}
