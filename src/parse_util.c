/* parse_util.c - the parser's token cursor and error reporting. */
#include "parse.h"
#include "util.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

int (sr_fail_at)(sr_parser *p, sr_status st, int line, int col, const char *a, const char *b, const char *c)
{
    sr_strbuf sb;
    if (p->failed)
        return -1;
    p->failed = 1;
    p->status = st;
    if (p->err) {
        p->err->status = st;
        p->err->file = p->file;
        p->err->line = line;
        p->err->col = col;
        sr_sb_init(&sb, p->err->msg, sizeof p->err->msg);
#if SR_ENABLE_MESSAGES
        if (a) sr_sb_puts(&sb, a);
        if (b) sr_sb_puts(&sb, b);
        if (c) sr_sb_puts(&sb, c);
#else
        (void)a;
        (void)b;
        (void)c;
        sr_sb_message(&sb, st, 0);
#endif
    }
    return -1;
}

int (sr_fail)(sr_parser *p, sr_status st, const char *a, const char *b, const char *c)
{
#if !SR_ENABLE_MESSAGES
    (void)a;
    (void)b;
    (void)c;
#endif
    return sr_fail_at(p, st, p->tok.line, p->tok.col, a, b, c);
}

/* "expected X, found 'tok'": the token text is quoted, cut to 32 bytes and
 * kept printable whatever bytes the file holds. */
int (sr_fail_token)(sr_parser *p, const char *what)
{
    char msg[128];
    sr_strbuf sb;
    if (p->tok.kind == SR_TOK_ERROR)   /* the scanner's own words are better */
        return sr_fail_lex(p);
#if !SR_ENABLE_MESSAGES
    (void)what;
    (void)msg;
    (void)sb;
    return sr_fail(p, SR_ERR_SYNTAX, 0, 0, 0);
#endif
    sr_sb_init(&sb, msg, sizeof msg);
    sr_sb_puts(&sb, "expected ");
    sr_sb_puts(&sb, what);
    sr_sb_puts(&sb, ", found ");
    if (p->tok.kind == SR_TOK_EOF) {
        sr_sb_puts(&sb, "end of file");
    } else {
        sr_sb_puts(&sb, p->tok.kind == SR_TOK_DIRECTIVE ? "'#" : "'");
        sr_put_printable(&sb, p->tok.text, p->tok.len > 32 ? 32 : p->tok.len);
        sr_sb_puts(&sb, "'");
    }
    return sr_fail(p, SR_ERR_SYNTAX, msg, 0, 0);
}

/* The scanner's error, naming the offending byte when there is one. */
int sr_fail_lex(sr_parser *p)
{
    char msg[64];
    sr_strbuf sb;
    sr_sb_init(&sb, msg, sizeof msg);
    sr_sb_puts(&sb, p->lx.error);
    if (p->tok.len == 1) {
        unsigned char c = (unsigned char)p->tok.text[0];
        if (c >= 0x20 && c < 0x7f) {
            char q[4] = { ' ', '\'', 0, '\'' };
            sr_sb_putn(&sb, q, 2);
            sr_sb_putn(&sb, (const char *)&p->tok.text[0], 1);
            sr_sb_putn(&sb, q + 3, 1);
        } else {
            static const char hex[] = "0123456789abcdef";
            char h[6] = { ' ', '0', 'x', 0, 0, 0 };
            h[3] = hex[c >> 4];
            h[4] = hex[c & 15];
            sr_sb_puts(&sb, h);
        }
    }
    return sr_fail(p, SR_ERR_SYNTAX, msg, 0, 0);
}

int sr_is_punct(const sr_parser *p, char c)
{
    return p->tok.kind == SR_TOK_PUNCT && p->tok.text[0] == c;
}

int sr_is_word(const sr_parser *p, const char *w)
{
    return p->tok.kind == SR_TOK_WORD && sr_streq_n(p->tok.text, p->tok.len, w);
}

int sr_expect_punct(sr_parser *p, char c)
{
    char what[4];
    if (sr_is_punct(p, c)) {
        sr_next(p);
        return 0;
    }
    if (p->tok.kind == SR_TOK_ERROR)
        return sr_fail_lex(p);
    what[0] = '\'';
    what[1] = c;
    what[2] = '\'';
    what[3] = '\0';
    return sr_fail_token(p, what);
}

int sr_accept_punct(sr_parser *p, char c)
{
    if (sr_is_punct(p, c)) {
        sr_next(p);
        return 1;
    }
    return 0;
}

int sr_enter(sr_parser *p)
{
    if (++p->depth > SR_MAX_NESTING) {
        char msg[64];
        sr_strbuf sb;
        sr_sb_init(&sb, msg, sizeof msg);
        sr_sb_puts(&sb, "nested too deeply (more than ");
        sr_sb_putint(&sb, SR_MAX_NESTING);
        sr_sb_puts(&sb, " levels)");
        return sr_fail(p, SR_ERR_LIMIT, msg, 0, 0);
    }
    return 0;
}

void sr_put_printable(sr_strbuf *sb, const char *s, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        char ch[2];
        ch[0] = (s[i] >= 0x20 && s[i] < 0x7f) ? s[i] : '?';
        ch[1] = '\0';
        sr_sb_puts(sb, ch);
    }
}

void sr_leave(sr_parser *p)
{
    p->depth--;
}

int sr_is_keyword(const char *name, size_t len)
{
    return sr_is_unsupported_keyword(name, len) || sr_is_known_keyword(name, len);
}

int sr_fail_keyword(sr_parser *p, const char *unsupported_tail, const char *keyword_tail)
{
    char name[SR_MAX_IDENT + 1];
    sr_strbuf sb;
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, p->tok.text, p->tok.len);
    if (sr_is_unsupported_keyword(p->tok.text, p->tok.len))
        return sr_fail(p, SR_ERR_UNSUPPORTED, "unsupported keyword '", name, unsupported_tail);
    if (sr_is_known_keyword(p->tok.text, p->tok.len))
        return sr_fail(p, SR_ERR_SYNTAX, "keyword '", name, keyword_tail);
    return 0;
}

#else
typedef int sr_parse_util_compiled_out;   /* ISO C: no empty translation unit */
#endif
