/* parse_util.c - the parser's token cursor and error reporting. */
#include "parse.h"
#include "util.h"

int sr_fail_at(sr_parser *p, sr_status st, int line, int col, const char *a, const char *b, const char *c)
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
        if (a) sr_sb_puts(&sb, a);
        if (b) sr_sb_puts(&sb, b);
        if (c) sr_sb_puts(&sb, c);
    }
    return -1;
}

int sr_fail(sr_parser *p, sr_status st, const char *a, const char *b, const char *c)
{
    return sr_fail_at(p, st, p->tok.line, p->tok.col, a, b, c);
}

/* "expected X, found 'tok'": the token text is quoted, cut to 32 bytes and
 * kept printable whatever bytes the file holds. */
int sr_fail_token(sr_parser *p, const char *what)
{
    char msg[128];
    sr_strbuf sb;
    sr_sb_init(&sb, msg, sizeof msg);
    sr_sb_puts(&sb, "expected ");
    sr_sb_puts(&sb, what);
    sr_sb_puts(&sb, ", found ");
    if (p->tok.kind == SR_TOK_EOF) {
        sr_sb_puts(&sb, "end of file");
    } else {
        size_t n = p->tok.len > 32 ? 32 : p->tok.len;
        size_t i;
        sr_sb_puts(&sb, p->tok.kind == SR_TOK_DIRECTIVE ? "'#" : "'");
        for (i = 0; i < n; i++) {
            char ch[2];
            ch[0] = (p->tok.text[i] >= 0x20 && p->tok.text[i] < 0x7f) ? p->tok.text[i] : '?';
            ch[1] = '\0';
            sr_sb_puts(&sb, ch);
        }
        sr_sb_puts(&sb, "'");
    }
    return sr_fail(p, SR_ERR_SYNTAX, msg, 0, 0);
}

void sr_next(sr_parser *p)
{
    sr_lex_next(&p->lx, &p->tok);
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
        return sr_fail(p, SR_ERR_SYNTAX, p->lx.error, "", "");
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
    if (++p->depth > SR_MAX_NESTING)
        return sr_fail(p, SR_ERR_LIMIT, "nested too deeply (more than SR_MAX_NESTING levels)", "", "");
    return 0;
}

void sr_leave(sr_parser *p)
{
    p->depth--;
}
