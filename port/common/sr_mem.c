/* sr_mem.c - memcpy, memset, memmove and memcmp for a bare-metal link (any
 * port without a libc: cortex-m, and a board copied from port/template).
 *
 * The core calls memcpy/memset (GCC emits them for struct copies and
 * zeroing even with -ffreestanding). Built with
 * -fno-tree-loop-distribute-patterns, otherwise GCC recognises these very
 * loops and turns them into calls to the functions being defined.
 * Word-sized steps when both pointers are 4-aligned, bytes otherwise.
 */
#include <stddef.h>
#include <stdint.h>

void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memmove(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);
int memcmp(const void *a, const void *b, size_t n);

#define SR_ALIGNED4(p) (((uintptr_t)(p) & 3u) == 0)

void *memcpy(void *restrict dst, const void *restrict src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    if (SR_ALIGNED4(d) && SR_ALIGNED4(s)) {
        uint32_t *dw = (uint32_t *)(void *)d;
        const uint32_t *sw = (const uint32_t *)(const void *)s;
        for (; n >= 4; n -= 4)
            *dw++ = *sw++;
        d = (unsigned char *)dw;
        s = (const unsigned char *)sw;
    }
    while (n--)
        *d++ = *s++;
    return dst;
}

void *memmove(void *dst, const void *src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    if ((uintptr_t)d < (uintptr_t)s) {
        while (n--)             /* destination below: forwards is safe */
            *d++ = *s++;
    } else {
        while (n--)             /* destination above: backwards */
            d[n] = s[n];
    }
    return dst;
}

void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = dst;
    unsigned char b = (unsigned char)c;
    if (SR_ALIGNED4(d)) {
        uint32_t w = b * 0x01010101u;
        uint32_t *dw = (uint32_t *)(void *)d;
        for (; n >= 4; n -= 4)
            *dw++ = w;
        d = (unsigned char *)dw;
    }
    while (n--)
        *d++ = b;
    return dst;
}

int memcmp(const void *a, const void *b, size_t n)
{
    const unsigned char *p = a, *q = b;
    for (; n; n--, p++, q++)
        if (*p != *q)
            return *p < *q ? -1 : 1;
    return 0;
}
