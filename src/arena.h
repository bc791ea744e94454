/* arena.h - bump allocator over the caller's memory block (cf. FreeRTOS
 * heap_1): allocations only, no free; sealed once sr_create() returns. */
#ifndef SR_ARENA_H
#define SR_ARENA_H

#include <stddef.h>
#include <stdint.h>

typedef struct sr_arena {
    unsigned char *base;
    size_t size, used;
    size_t failed_request;  /* size of the first request that did not fit, 0 if none */
    int sealed;
} sr_arena;

void sr_arena_init(sr_arena *a, void *mem, size_t size);
/* size bytes aligned to 8, zeroed; NULL when the block is exhausted or sealed. */
void *sr_arena_alloc(sr_arena *a, size_t size);

#endif
