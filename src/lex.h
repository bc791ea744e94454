/* lex.h - tokens of the POV-Ray scene language, each with its line:col. */
#ifndef SR_LEX_H
#define SR_LEX_H

#include <stddef.h>
#include <stdint.h>

typedef enum sr_tok_kind {
    SR_TOK_EOF = 0,
    SR_TOK_NUMBER,      /* 12, 1.5, .5, 2e-3 */
    SR_TOK_WORD,        /* keyword or identifier */
    SR_TOK_DIRECTIVE,   /* #declare, #include, ... (text without '#') */
    SR_TOK_STRING,      /* "colors.inc" (text without quotes) */
    SR_TOK_PUNCT,       /* one of { } < > ( ) [ ] , ; + - * / = ! & | ? : . ('.' not before a digit) */
    SR_TOK_ERROR        /* a character the language does not have */
} sr_tok_kind;

typedef struct sr_token {
    sr_tok_kind kind;
    const char *text;   /* into the scene text; not NUL-terminated */
    size_t len;
    int line, col;
    /* SR_TOK_NUMBER: the decimal value as mantissa * 10^exp10, exactly as
     * written (digits beyond 19 significant ones are dropped). */
    uint64_t mant;
    int32_t exp10;
    int overflow;       /* exponent beyond any representable range */
} sr_token;

typedef struct sr_lexer {
    const char *src;
    size_t len, pos;
    int line, col;
    const char *error;  /* set with SR_TOK_ERROR: what was wrong */
} sr_lexer;

void sr_lex_init(sr_lexer *lx, const char *src, size_t len);
void sr_lex_next(sr_lexer *lx, sr_token *tok);

#endif
