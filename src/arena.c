/* arena.c - bump allocator over the caller's memory block, from both ends. */
#include "arena.h"
#include "util.h"

#define SR_ARENA_ALIGN 8u

void sr_arena_init(sr_arena *a, void *mem, size_t size)
{
    uintptr_t p = (uintptr_t)mem;
    size_t skip = (size_t)((SR_ARENA_ALIGN - (p % SR_ARENA_ALIGN)) % SR_ARENA_ALIGN);
    a->base = (unsigned char *)mem;
    a->used = size < skip ? size : skip;   /* align the first allocation */
    /* the end, so that both ends keep 8-byte alignment */
    a->size = a->used + ((size - a->used) & ~(size_t)(SR_ARENA_ALIGN - 1u));
    a->top = a->size;
    a->peak = a->used;
    a->failed_request = 0;
    a->failed_in_use = 0;
    a->sealed = 0;
}

size_t sr_arena_free_bytes(const sr_arena *a)
{
    return a->top - a->used;
}

/* size rounded up to 8, or 0 if it cannot fit (or the arena is sealed) */
static size_t sr_arena_fit(sr_arena *a, size_t size)
{
    size_t rounded;
    if (a->sealed || size > a->size)
        goto fail;
    rounded = (size + SR_ARENA_ALIGN - 1u) & ~(size_t)(SR_ARENA_ALIGN - 1u);
    if (rounded > a->top - a->used)
        goto fail;
    return rounded;
fail:
    if (!a->failed_request) {
        a->failed_request = size ? size : 1;
        a->failed_in_use = a->used + (a->size - a->top);
    }
    return 0;
}

static void *sr_arena_took(sr_arena *a, unsigned char *p, size_t rounded)
{
    size_t in_use = a->used + (a->size - a->top);
    if (in_use > a->peak)
        a->peak = in_use;
    sr_memzero(p, rounded);
    return p;
}

void *sr_arena_alloc(sr_arena *a, size_t size)
{
    size_t rounded = sr_arena_fit(a, size);
    unsigned char *p;
    if (!rounded)
        return NULL;
    p = a->base + a->used;
    a->used += rounded;
    return sr_arena_took(a, p, rounded);
}

void *sr_arena_alloc_temp(sr_arena *a, size_t size)
{
    size_t rounded = sr_arena_fit(a, size);
    if (!rounded)
        return NULL;
    a->top -= rounded;
    return sr_arena_took(a, a->base + a->top, rounded);
}

void sr_arena_release_temp(sr_arena *a)
{
    a->top = a->size;
}
