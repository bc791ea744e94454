/* parse_decl.c - the #declare table: one hash for lookup and insert,
 * buckets sized from the scene so lookups stay O(1) on average. */
#include "parse.h"
#include "util.h"

/* FNV-1a over the name's bytes */
static uint32_t sr_name_hash(const char *s, size_t n)
{
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

/* Buckets: a power of two near text_len / SR_DECL_MIN_BYTES (no more
 * declares than that fit in the text), at least SR_DECL_MIN_BUCKETS, at most
 * 1/SR_DECL_BLOCK_SHARE of the block's free space. */
int sr_decl_table_init(sr_parser *p, size_t text_len)
{
    sr_arena *a = &p->ctx->arena;
    size_t free_bytes = sr_arena_free_bytes(a);
    size_t want = text_len / SR_DECL_MIN_BYTES;
    size_t cap = free_bytes / SR_DECL_BLOCK_SHARE / sizeof(sr_decl *);
    uint32_t n = SR_DECL_MIN_BUCKETS;
    if (want > cap)
        want = cap;
    while (n < want && n < (1u << 30))
        n <<= 1;
    if (n > want && n > SR_DECL_MIN_BUCKETS)
        n >>= 1;       /* round down: never more than the share allows */
    p->decls = (sr_decl **)sr_arena_alloc_temp(a, sizeof(sr_decl *) * (size_t)n);
    if (!p->decls)
        return -1;
    p->ndecl_buckets = n;
    return 0;
}

static sr_decl **sr_decl_bucket(const sr_parser *p, const char *name, size_t len)
{
    return &p->decls[sr_name_hash(name, len) & (p->ndecl_buckets - 1)];
}

const sr_decl *sr_lookup(const sr_parser *p, const char *name, size_t len)
{
    const sr_decl *d;
    for (d = *sr_decl_bucket(p, name, len); d; d = d->next)
        if (sr_streq_n(name, len, d->name))
            return d;
    return 0;
}

static int sr_kind_has_finish(sr_value_kind k)
{
    return k == SR_V_FINISH || k == SR_V_TEXTURE;
}

void sr_decl_value(const sr_decl *d, sr_value *out)
{
    *out = d->value;
}

sr_decl *sr_decl_define(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1],
                        const sr_value *v)
{
    sr_decl *d = (sr_decl *)sr_lookup(p, text, len);
    int finish = sr_kind_has_finish(v->kind);
    if (!d) {
        sr_decl **bucket = sr_decl_bucket(p, text, len);
        d = (sr_decl *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *d);
        if (!d)
            return 0;
        sr_memcopy(d->name, name, sizeof d->name);
        d->next = *bucket;
        *bucket = d;
    }
    if (finish && !d->finish) {
        d->finish = (sr_finish *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *d->finish);
        if (!d->finish)
            return 0;
    }
    d->value = *v;
    if (finish) {
        if (v->finish != d->finish)      /* #declare F = F: already there */
            *d->finish = *v->finish;
        d->value.finish = d->finish;
    } else {
        d->value.finish = 0;
    }
    return d;
}
