/* lex.c - the scanner: comments, numbers, words, strings, punctuation. */
#include "lex.h"
#include "scanray/sr_config.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

void sr_lex_init(sr_lexer *lx, const char *src, size_t len)
{
    lx->src = src;
    lx->len = len;
    lx->pos = 0;
    lx->line = 1;
    lx->col = 1;
    lx->error = 0;
}

static int sr_peek(const sr_lexer *lx, size_t ahead)
{
    size_t p = lx->pos + ahead;
    return p < lx->len ? (unsigned char)lx->src[p] : -1;
}

static void sr_advance(sr_lexer *lx)
{
    if (lx->pos >= lx->len)
        return;
    if (lx->src[lx->pos] == '\n') {
        lx->line++;
        lx->col = 1;
    } else {
        lx->col++;
    }
    lx->pos++;
}

static int sr_is_digit(int c) { return c >= '0' && c <= '9'; }
static int sr_is_word_start(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
static int sr_is_word(int c) { return sr_is_word_start(c) || sr_is_digit(c); }

/* Skips white space and comments. Returns 0, or -1 for an unterminated
 * block comment (POV-Ray nests block comments: so do we). */
static int sr_skip_space(sr_lexer *lx)
{
    for (;;) {
        int c = sr_peek(lx, 0);
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
            sr_advance(lx);
        } else if (c == '/' && sr_peek(lx, 1) == '/') {
            while (sr_peek(lx, 0) != -1 && sr_peek(lx, 0) != '\n')
                sr_advance(lx);
        } else if (c == '/' && sr_peek(lx, 1) == '*') {
            unsigned long depth = 1;
            sr_advance(lx);
            sr_advance(lx);
            while (depth) {
                c = sr_peek(lx, 0);
                if (c == -1)
                    return -1;
                if (c == '*' && sr_peek(lx, 1) == '/') {
                    depth--;
                    sr_advance(lx);
                } else if (c == '/' && sr_peek(lx, 1) == '*') {
                    depth++;
                    sr_advance(lx);
                }
                sr_advance(lx);
            }
        } else {
            return 0;
        }
    }
}

/* Accumulate a decimal digit into the mantissa; past 19 significant
 * digits the digit is dropped and only the scale is kept. */
static void sr_add_digit(sr_token *t, int d, int after_point, int *dropped)
{
    if (t->mant < 1000000000000000000ull) {   /* 10^18: room for one more digit */
        t->mant = t->mant * 10u + (uint64_t)d;
        if (after_point)
            t->exp10--;
    } else {
        if (!after_point)
            t->exp10++;
        if (d)
            *dropped = 1;
    }
}

static void sr_lex_number(sr_lexer *lx, sr_token *t)
{
    int dropped = 0;
    int c;
    t->kind = SR_TOK_NUMBER;
    t->mant = 0;
    t->exp10 = 0;
    while (sr_is_digit(c = sr_peek(lx, 0))) {
        sr_add_digit(t, c - '0', 0, &dropped);
        sr_advance(lx);
    }
    if (c == '.' && sr_is_digit(sr_peek(lx, 1))) {
        sr_advance(lx);
        while (sr_is_digit(c = sr_peek(lx, 0))) {
            sr_add_digit(t, c - '0', 1, &dropped);
            sr_advance(lx);
        }
    } else if (c == '.') {
        sr_advance(lx);   /* "1." is a number in POV-Ray */
    }
    c = sr_peek(lx, 0);
    if ((c == 'e' || c == 'E') &&
        (sr_is_digit(sr_peek(lx, 1)) ||
         ((sr_peek(lx, 1) == '+' || sr_peek(lx, 1) == '-') && sr_is_digit(sr_peek(lx, 2))))) {
        int neg = 0;
        long e = 0;
        sr_advance(lx);
        if (sr_peek(lx, 0) == '+' || sr_peek(lx, 0) == '-') {
            neg = sr_peek(lx, 0) == '-';
            sr_advance(lx);
        }
        while (sr_is_digit(c = sr_peek(lx, 0))) {
            if (e < 100000)
                e = e * 10 + (c - '0');
            sr_advance(lx);
        }
        if (e >= 100000)
            t->overflow = 1;
        t->exp10 += (int32_t)(neg ? -e : e);
    }
    (void)dropped;
}

void sr_lex_next(sr_lexer *lx, sr_token *t)
{
    int c;
    t->mant = 0;
    t->exp10 = 0;
    t->overflow = 0;
    if (sr_skip_space(lx) < 0) {
        t->kind = SR_TOK_ERROR;
        t->text = lx->src + lx->pos;
        t->len = 0;
        t->line = lx->line;
        t->col = lx->col;
        lx->error = "unterminated /* comment";
        return;
    }
    t->text = lx->src + lx->pos;
    t->line = lx->line;
    t->col = lx->col;
    c = sr_peek(lx, 0);
    if (c == -1) {
        t->kind = SR_TOK_EOF;
        t->len = 0;
        return;
    }
    if (sr_is_digit(c) || (c == '.' && sr_is_digit(sr_peek(lx, 1)))) {
        sr_lex_number(lx, t);
    } else if (sr_is_word_start(c)) {
        t->kind = SR_TOK_WORD;
        while (sr_is_word(sr_peek(lx, 0)))
            sr_advance(lx);
    } else if (c == '#') {
        sr_advance(lx);
        while (sr_peek(lx, 0) == ' ' || sr_peek(lx, 0) == '\t')
            sr_advance(lx);
        t->text = lx->src + lx->pos;
        t->kind = SR_TOK_DIRECTIVE;
        while (sr_is_word(sr_peek(lx, 0)))
            sr_advance(lx);
    } else if (c == '"') {
        sr_advance(lx);
        t->text = lx->src + lx->pos;
        while ((c = sr_peek(lx, 0)) != '"') {
            if (c == -1 || c == '\n') {
                t->kind = SR_TOK_ERROR;
                t->len = 0;
                lx->error = "unterminated string";
                return;
            }
            sr_advance(lx);
        }
        t->kind = SR_TOK_STRING;
        t->len = (size_t)(lx->src + lx->pos - t->text);
        sr_advance(lx);
        return;
    } else if (c == '{' || c == '}' || c == '<' || c == '>' || c == '(' || c == ')' ||
               c == ',' || c == ';' || c == '+' || c == '-' || c == '*' || c == '/' || c == '=' ||
               c == '!' || c == '&' || c == '|' || c == '?' || c == ':' || c == '.' || c == '[' || c == ']') {
        t->kind = SR_TOK_PUNCT;
        sr_advance(lx);
    } else {
        t->kind = SR_TOK_ERROR;
        sr_advance(lx);
        t->len = 1;
        lx->error = "unexpected character";
        return;
    }
    t->len = (size_t)(lx->src + lx->pos - t->text);
}

#else
typedef int sr_lex_compiled_out;   /* ISO C: no empty translation unit */
#endif
