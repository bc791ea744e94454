/* parse_decl.c - the #declare table: one hash for lookup and insert,
 * buckets sized from the scene so lookups stay O(1) on average. */
#include "parse.h"
#include "util.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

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
    return k == SR_V_FINISH || k == SR_V_TEXTURE || k == SR_V_LAYERED;
}

void sr_decl_value(const sr_decl *d, sr_value *out)
{
    *out = d->value;
}

/* Parse-time memory from the block's top end: released when the parse
 * ends (arena.c). Chains hold a name's entries innermost first: a macro
 * call's locals at the head, globals after them. */
static sr_decl *sr_decl_alloc(sr_parser *p, const char *text, size_t len)
{
    sr_decl *d = (sr_decl *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *d);
    sr_strbuf sb;
    if (!d)
        return 0;
    sr_memzero(d, sizeof *d);
    sr_sb_init(&sb, d->name, sizeof d->name);
    sr_sb_putn(&sb, text, len);
    return d;
}

/* d's value is *v; a finish or texture keeps its finish in d's own
 * storage, allocated the first time d needs one. */
int sr_decl_set(sr_parser *p, sr_decl *d, const sr_value *v)
{
    int finish = sr_kind_has_finish(v->kind);
    if (finish && !d->finish) {
        d->finish = (sr_finish *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *d->finish);
        if (!d->finish)
            return -1;
    }
    d->value = *v;
    if (finish) {
        if (v->finish != d->finish)      /* #declare F = F: already there */
            *d->finish = *v->finish;
        d->value.finish = d->finish;
    } else {
        d->value.finish = 0;
    }
    return 0;
}

/* #declare: the global entry (inside a macro call too, as POV-Ray). */
static sr_decl *sr_decl_global(sr_parser *p, const char *text, size_t len)
{
    sr_decl **link = sr_decl_bucket(p, text, len), *d;
    for (; *link; link = &(*link)->next)
        if ((*link)->scope == 0 && sr_streq_n(text, len, (*link)->name))
            return *link;
    d = sr_decl_alloc(p, text, len);
    if (!d)
        return 0;
    *link = d;                    /* after any locals of the same name */
    return d;
}

sr_decl *sr_decl_define(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1],
                        const sr_value *v)
{
    sr_decl *d = sr_decl_global(p, text, len);
    (void)name;
    if (!d || sr_decl_set(p, d, v) < 0)
        return 0;
    return d;
}

#if SR_ENABLE_DIRECTIVES
sr_decl *sr_decl_new(sr_parser *p, const char *text, size_t len)
{
    sr_decl *d = sr_decl_alloc(p, text, len);
    if (d)
        d->scope = p->scope;
    return d;
}

void sr_decl_link_local(sr_parser *p, sr_decl *d)
{
    sr_decl **bucket = sr_decl_bucket(p, d->name, sr_strlen(d->name));
    d->next = *bucket;
    *bucket = d;
    d->scope_next = p->locals;
    p->locals = d;
}

sr_decl *sr_decl_define_local(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1],
                              const sr_value *v)
{
    sr_decl *d;
    if (p->scope == 0)
        return sr_decl_define(p, text, len, name, v);
    for (d = *sr_decl_bucket(p, text, len); d; d = d->next)
        if (d->scope == p->scope && sr_streq_n(text, len, d->name))
            break;
    if (!d) {
        d = sr_decl_new(p, text, len);
        if (!d)
            return 0;
        sr_decl_link_local(p, d);
    }
    return sr_decl_set(p, d, v) < 0 ? 0 : d;
}

void sr_decl_drop_locals(sr_parser *p)
{
    sr_decl *d;
    for (d = p->locals; d; d = d->scope_next) {
        sr_decl **link = sr_decl_bucket(p, d->name, sr_strlen(d->name));
        for (; *link; link = &(*link)->next)
            if (*link == d) {
                *link = d->next;
                break;
            }
    }
    p->locals = 0;
}
#else
sr_decl *sr_decl_define_local(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1],
                              const sr_value *v)
{
    return sr_decl_define(p, text, len, name, v);
}
#endif

int sr_decl_undef(sr_parser *p, const char *name, size_t len)
{
    sr_decl **link;
    for (link = sr_decl_bucket(p, name, len); *link; link = &(*link)->next)
        if (sr_streq_n(name, len, (*link)->name)) {
            *link = (*link)->next;     /* its bytes stay in the block until the parse ends */
            return 1;
        }
    return 0;
}

#else
typedef int sr_parse_decl_compiled_out;   /* ISO C: no empty translation unit */
#endif
