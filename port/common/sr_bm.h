/* sr_bm.h - what a bare-metal board's startup shares (port/common/
 * sr_bm_stack.c): memory set-up at reset and the stack paint. The stack
 * meter and the cycle counter main.c uses are declared in
 * port/cortex-m/sr_cm.h (sr_cm_stack_*, sr_cycles_*). */
#ifndef SR_BM_H
#define SR_BM_H

/* Copy .data, zero .bss, paint the stack below the caller's frame. Call it
 * first thing from the reset code (it touches no .data or .bss itself). */
void sr_bm_init_memory(void);
void sr_bm_paint_stack(void);

#endif
