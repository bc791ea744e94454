/* util.h - small freestanding helpers shared by the core. */
#ifndef SR_UTIL_H
#define SR_UTIL_H

#include <stddef.h>
#include <stdint.h>

#include "scanray/sr_config.h"
#include "scanray/sr_status.h"

/* The compiler turns these into inline code or calls to memset/memcpy, the
 * only library symbols the core may need (a bare-metal port supplies them:
 * port/common/sr_mem.c). */
#define sr_memzero(p, n) __builtin_memset((p), 0, (n))
#define sr_memcopy(d, s, n) __builtin_memcpy((d), (s), (n))

/* A bounded string builder into a fixed buffer: always terminated,
 * silently truncated. Replaces printf in the freestanding core. */
typedef struct sr_strbuf {
    char *buf;
    size_t cap, len;
} sr_strbuf;

void sr_sb_init(sr_strbuf *sb, char *buf, size_t cap);
void sr_sb_puts(sr_strbuf *sb, const char *s);
void sr_sb_putn(sr_strbuf *sb, const char *s, size_t n);
void sr_sb_putint(sr_strbuf *sb, long v);

/* A message's words; with SR_ENABLE_MESSAGES=0 (sr_config.h) a null pointer
 * instead, and the argument, though it counts as used, is never evaluated,
 * so its string is not in the image. */
#if SR_ENABLE_MESSAGES
#define SR_MSG(s) (s)
#else
#define SR_MSG(s) ((void)sizeof(s), (const char *)0)
#endif
/* What follows the status's text when the words are compiled out. */
#define SR_MESSAGES_OUT " (message compiled out, SR_ENABLE_MESSAGES=0: scanray on the host prints it)"
/* msg, or for a null msg st's text and SR_MESSAGES_OUT */
void sr_sb_message(sr_strbuf *sb, sr_status st, const char *msg);

int sr_streq_n(const char *a, size_t alen, const char *b); /* a[0..alen) == NUL-terminated b */


size_t sr_strlen(const char *s);
/* strcmp of a[0..alen) against NUL-terminated b */
int sr_strcmp_n(const char *a, size_t alen, const char *b);
/* Binary search of name[0..len) in a table of n entries sorted by the
 * string at the start of each entry (stride bytes apart): its index or -1. */
int sr_sorted_find(const void *table, size_t n, size_t stride, const char *name, size_t len);
#endif
