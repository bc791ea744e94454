/* parse.h - the parser's state and its helpers, shared by the parse_*.c files. */
#ifndef SR_PARSE_H
#define SR_PARSE_H

#include "camera.h"
#include "lex.h"
#include "real.h"
#include "scene.h"
#include "util.h"

#define SR_PARSE_STR_(x) #x
#define SR_PARSE_STR(x) SR_PARSE_STR_(x)

/* Largest |value| a scene may hold. Float: beyond it squares and sums of
 * coordinates lose all meaning. Fixed point: half the Q16.16 range, so a
 * sum or difference of two values never overflows; the scene is then
 * scaled to about 16 units before rendering (normalize.c). */
#if SR_FIXED
#define SR_PARSE_VALUE_MAX SR_R(SR_FX_SCENE_MAX)
#define SR_PARSE_RANGE_TEXT " (fixed point holds |x| <= " SR_PARSE_STR(SR_FX_SCENE_MAX) ")"
#else
#define SR_PARSE_VALUE_MAX SR_R(1.0e15)
#define SR_PARSE_RANGE_TEXT ""
#endif

/* Largest |n| of an integer argument (blur_samples, max_trace_level, ...),
 * in both maths: the fixed-point scene range, kept in float too so that a
 * scene's integer limits (and SR_MAX_BLUR_SAMPLES, sr_config.h) do not
 * depend on the build. Values themselves are bounded by SR_PARSE_VALUE_MAX. */
#define SR_PARSE_INT_MAX 16383

/* The value of an expression or a #declare. */
typedef enum sr_value_kind {
    SR_V_FLOAT,
    SR_V_VECTOR,     /* 3 components */
    SR_V_COLOUR,     /* 5 components: r g b filter transmit */
    SR_V_PIGMENT,
    SR_V_FINISH,
    SR_V_TEXTURE
} sr_value_kind;

typedef struct sr_value {
    sr_value_kind kind;
    sr_real v[5];            /* FLOAT: v[0]; VECTOR: v[0..2]; COLOUR, PIGMENT: v[0..4] */
    sr_finish finish;        /* FINISH, TEXTURE */
} sr_value;

typedef struct sr_decl {
    struct sr_decl *next;
    char name[SR_MAX_IDENT + 1];
    sr_value value;
} sr_decl;

/* The #declare table: chained hashing, with buckets allocated once from the
 * block at the start of the parse, sized from the scene's length (a declare
 * takes at least SR_DECL_MIN_BYTES of text) and capped by the block's free
 * space, so lookups stay O(1) on average for any scene the block can hold. */
#define SR_DECL_MIN_BUCKETS 64
#define SR_DECL_MIN_BYTES 16      /* text per bucket: "#local a=1;\n" is 12 */
#define SR_DECL_BLOCK_SHARE 16    /* buckets take at most 1/16 of the free block */

/* Objects and materials are collected in lists while parsing, then copied
 * into arrays (their count is not known until the end of the file). */
typedef struct sr_obj_node {
    struct sr_obj_node *next;
    sr_object obj;
    sr_material mat;
} sr_obj_node;

typedef struct sr_parser {
    sr_context *ctx;
    sr_lexer lx;
    sr_token tok;            /* the current token */
    sr_error *err;
    const char *file;
    int depth;               /* nesting of braces and parentheses */
    int item_line, item_col; /* the modifier being applied, for its errors */
    int failed;
    sr_status status;        /* of the first error */
    int colors_included;
    int numeric_only;        /* inside rgb's expression: no colour keywords */
    int have_camera;
    sr_camera_items cam;     /* recorded; camera.c builds the basis */
    sr_decl **decls;          /* ndecl_buckets chains (a power of two) */
    uint32_t ndecl_buckets;
    /* #version: POV-Ray's language version x 100; what it changes in the
     * subset is applied as the file is read (parse_version.c) */
    int version;              /* of the last #version, 0 if none yet */
    int version_line, version_col;   /* the statement that set it */
    int first_version_line, first_version_col;
    int statements_before_version;   /* a statement preceded the first #version */
    int has_assumed_gamma;
    sr_obj_node *obj_head, *obj_tail;
    int nobjects;
} sr_parser;

/* Error reporting: the first error wins; every parse function returns -1
 * after one, and callers pass it up with SR_TRY. */
int sr_fail_at(sr_parser *p, sr_status st, int line, int col, const char *a, const char *b, const char *c);
int sr_fail(sr_parser *p, sr_status st, const char *a, const char *b, const char *c);
int sr_fail_token(sr_parser *p, const char *what);   /* "expected X, found 'tok'" */
int sr_fail_lex(sr_parser *p);                       /* the scanner's error */
#if !SR_ENABLE_MESSAGES
/* The words compiled out: the strings vanish with the arguments that carry
 * them, the status and line:col stay (sr_config.h). */
#define sr_fail_at(p, st, line, col, a, b, c) (sr_fail_at)(p, st, line, col, SR_MSG(a), SR_MSG(b), SR_MSG(c))
#define sr_fail(p, st, a, b, c) \
    (sr_fail_at)(p, st, (p)->tok.line, (p)->tok.col, SR_MSG(a), SR_MSG(b), SR_MSG(c))
#define sr_fail_token(p, what) (sr_fail_token)(p, SR_MSG(what))
#endif
#define SR_TRY(expr) do { if ((expr) < 0) return -1; } while (0)

void sr_next(sr_parser *p);
int sr_is_punct(const sr_parser *p, char c);
int sr_is_word(const sr_parser *p, const char *w);
int sr_expect_punct(sr_parser *p, char c);
int sr_accept_punct(sr_parser *p, char c);
int sr_enter(sr_parser *p);     /* nesting guard */
/* append n bytes of s, any unprintable byte as '?' (messages stay text) */
struct sr_strbuf;
void sr_put_printable(struct sr_strbuf *sb, const char *s, size_t n);
void sr_leave(sr_parser *p);

/* parse_expr.c */
int sr_parse_expression(sr_parser *p, sr_value *out);
int sr_parse_float(sr_parser *p, sr_real *out);
int sr_parse_int(sr_parser *p, int lo, int hi, const char *what, int *out);
#if !SR_ENABLE_MESSAGES
#define sr_parse_int(p, lo, hi, what, out) (sr_parse_int)(p, lo, hi, SR_MSG(what), out)
#endif
int sr_parse_vector(sr_parser *p, sr_vec3 *out);
/* a op b ('+', '-', '*', '/'), -1 if it leaves the parse range */
int sr_parse_arith(char op, sr_real a, sr_real b, sr_real *out);
int sr_parse_colour(sr_parser *p, sr_value *out);        /* after 'color' or in its place */
int sr_parse_bool_opt(sr_parser *p, int *out);           /* optional on/off/true/false/number */
const sr_decl *sr_lookup(const sr_parser *p, const char *name, size_t len);
/* the declaration of text[0..len) (name: the same, NUL-terminated), made
 * if new (its value is the caller's to set); NULL if the block is full.
 * Lookup and insert share one hash (parse_decl.c). */
sr_decl *sr_decl_define(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1]);
int sr_decl_table_init(sr_parser *p, size_t text_len);
int sr_lookup_builtin_colour(const sr_parser *p, const char *name, size_t len, sr_value *out);
int sr_is_known_keyword(const char *name, size_t len);
int sr_is_unsupported_keyword(const char *name, size_t len);
int sr_is_keyword(const char *name, size_t len);     /* either of the two */
/* The word at the current token, if it is a keyword, refused: "unsupported
 * keyword 'w" + unsupported_tail (a POV-Ray keyword scanray lacks) or
 * "keyword 'w" + keyword_tail (one that does not belong here); -1 then.
 * 0 (and no error) for any other name: the caller says what is wrong. */
int sr_fail_keyword(sr_parser *p, const char *unsupported_tail, const char *keyword_tail);

/* parse_material.c */
void sr_default_finish(sr_finish *f);
int sr_parse_pigment_block(sr_parser *p, sr_real pigment[5]);
int sr_parse_finish_block(sr_parser *p, sr_finish *f);
int sr_parse_texture_block(sr_parser *p, sr_real pigment[5], sr_finish *f);

/* parse_version.c: #version and the rules that depend on it */
#define SR_POV_VERSION 370        /* the language version POV-Ray 3.7 reads by default */
int sr_parse_version(sr_parser *p);              /* after '#version' */
void sr_version_before_statement(sr_parser *p);  /* every other statement */
void sr_version_colors_inc(sr_parser *p, int line, int col);  /* #include "colors.inc" */
int sr_language_version(const sr_parser *p);     /* in effect now */
void sr_version_finish(sr_parser *p);            /* end of file: gamma, warnings */
/* ';' after #declare of a number, vector or colour: an error from 3.5 on,
 * a warning before (as POV-Ray) */
int sr_declare_semicolon(sr_parser *p);

/* parse_scene.c (statements) uses all of the above */

#endif
