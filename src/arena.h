/* arena.h - bump allocator over the caller's memory block (cf. FreeRTOS
 * heap_1): allocations only, no free; sealed once sr_create() returns.
 *
 * Two ends: what the context keeps is allocated from the bottom; what only
 * the parse needs (the parser's state, its #declare table, the lists it
 * collects) from the top, and all of it is released at once when the parse
 * ends, so what sr_create allocates after the parse reuses that room. The
 * block a scene needs is the most ever in use at once (`peak`). */
#ifndef SR_ARENA_H
#define SR_ARENA_H

#include <stddef.h>
#include <stdint.h>

typedef struct sr_arena {
    unsigned char *base;
    size_t size;            /* usable: the block's end, rounded down to 8 bytes from the first allocation */
    size_t used;            /* the bottom: [0, used) is kept */
    size_t top;             /* the top: [top, size) is temporary */
    size_t peak;            /* most bytes in use at once: max of used + (size - top) */
    size_t failed_request;  /* size of the first request that did not fit, 0 if none */
    size_t failed_in_use;   /* bytes in use (both ends) when it did not */
    int sealed;
} sr_arena;

void sr_arena_init(sr_arena *a, void *mem, size_t size);
/* size bytes aligned to 8, zeroed; NULL when the block is exhausted or sealed. */
void *sr_arena_alloc(sr_arena *a, size_t size);
/* the same from the top, until sr_arena_release_temp */
void *sr_arena_alloc_temp(sr_arena *a, size_t size);
/* give back every temporary allocation */
void sr_arena_release_temp(sr_arena *a);
/* bytes neither end has taken */
size_t sr_arena_free_bytes(const sr_arena *a);

#endif
