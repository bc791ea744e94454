/* util.c - string building without libc. */
#include "util.h"

void sr_sb_init(sr_strbuf *sb, char *buf, size_t cap)
{
    sb->buf = buf;
    sb->cap = cap;
    sb->len = 0;
    if (cap)
        buf[0] = '\0';
}

void sr_sb_putn(sr_strbuf *sb, const char *s, size_t n)
{
    size_t i;
    for (i = 0; i < n && s[i] && sb->len + 1 < sb->cap; i++)
        sb->buf[sb->len++] = s[i];
    if (sb->cap)
        sb->buf[sb->len] = '\0';
}

void sr_sb_puts(sr_strbuf *sb, const char *s)
{
    sr_sb_putn(sb, s, (size_t)-1);
}

void sr_sb_putint(sr_strbuf *sb, long v)
{
    char tmp[24];
    int n = 0;
    unsigned long u = v < 0 ? 0ul - (unsigned long)v : (unsigned long)v;
    do {
        tmp[n++] = (char)('0' + (int)(u % 10u));
        u /= 10u;
    } while (u && n < 22);
    if (v < 0)
        tmp[n++] = '-';
    while (n > 0) {
        char c[2];
        c[0] = tmp[--n];
        c[1] = '\0';
        sr_sb_puts(sb, c);
    }
}

void sr_sb_message(sr_strbuf *sb, sr_status st, const char *msg)
{
    if (msg) {
        sr_sb_puts(sb, msg);
    } else {
        sr_sb_puts(sb, sr_strerror(st));
        sr_sb_puts(sb, SR_MESSAGES_OUT);
    }
}

int sr_streq_n(const char *a, size_t alen, const char *b)
{
    size_t i;
    for (i = 0; i < alen; i++)
        if (b[i] != a[i] || b[i] == '\0')
            return 0;
    return b[alen] == '\0';
}

size_t sr_strlen(const char *s)
{
    size_t n = 0;
    while (s[n])
        n++;
    return n;
}

int sr_strcmp_n(const char *a, size_t alen, const char *b)
{
    size_t i;
    for (i = 0;; i++) {
        int ca = i < alen ? (unsigned char)a[i] : 0;
        int cb = (unsigned char)b[i];
        if (ca != cb || ca == 0)
            return ca - cb;
    }
}

int sr_sorted_find(const void *table, size_t n, size_t stride, const char *name, size_t len)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        const char *key = *(const char *const *)(const void *)((const char *)table + mid * stride);
        int cmp = sr_strcmp_n(name, len, key);
        if (cmp == 0)
            return (int)mid;
        if (cmp < 0)
            hi = mid;
        else
            lo = mid + 1;
    }
    return -1;
}
