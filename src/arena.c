/* arena.c - bump allocator over the caller's memory block. */
#include "arena.h"
#include "util.h"

#define SR_ARENA_ALIGN 8u

void sr_arena_init(sr_arena *a, void *mem, size_t size)
{
    uintptr_t p = (uintptr_t)mem;
    size_t skip = (size_t)((SR_ARENA_ALIGN - (p % SR_ARENA_ALIGN)) % SR_ARENA_ALIGN);
    a->base = (unsigned char *)mem;
    a->size = size;
    a->used = size < skip ? size : skip;   /* align the first allocation */
    a->failed_request = 0;
    a->sealed = 0;
}

void *sr_arena_alloc(sr_arena *a, size_t size)
{
    size_t rounded;
    void *p;
    if (a->sealed || size > a->size)
        goto fail;
    rounded = (size + SR_ARENA_ALIGN - 1u) & ~(size_t)(SR_ARENA_ALIGN - 1u);
    if (rounded > a->size - a->used)
        goto fail;
    p = a->base + a->used;
    a->used += rounded;
    sr_memzero(p, rounded);
    return p;
fail:
    if (!a->failed_request)
        a->failed_request = size ? size : 1;
    return NULL;
}
