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
    SR_V_TEXTURE,
    SR_V_TRANSFORM,  /* #declare T = transform { }: the decl's xf */
    SR_V_COLOR_MAP,  /* pattern: a holder whose map and nmap are the declared color_map */
    SR_V_OBJECT,     /* #declare O = sphere { } / union { } ...: the decl's objs (parse_csg.c) */
    SR_V_LAYERED     /* #declare T = texture { } texture { } whose top layer is transparent:
                        read, refused where it is used (the lower layers would show) */
} sr_value_kind;

/* A transform while it is parsed, both ways: p' = m p + t, p = mi p' + ti
 * (parse_transform.c). */
typedef struct sr_xf {
    sr_real m[3][3], mi[3][3];
    sr_vec3 t, ti;
} sr_xf;

/* Small on purpose: the expression parser's recursion keeps one or two in
 * every frame, so a finish is referred to, not carried. */
typedef struct sr_value {
    sr_value_kind kind;
    sr_real v[5];            /* FLOAT: v[0]; VECTOR: v[0..2]; COLOUR, PIGMENT: v[0..4] */
    const sr_finish *finish; /* FINISH, TEXTURE: in the declaration it was read
                                from, or the #declare's own while it is parsed */
    const struct sr_pattern *pattern;   /* PIGMENT, TEXTURE: a pattern pigment (pattern.h,
                                in the block: never changed once read), or NULL;
                                OBJECT: the sr_objset (sr_value_objs), so a value
                                stays its size for scenes without objects */
} sr_value;

/* A declared object: its objects (a union's children) as a list, never
 * changed once read (object { } copies them). */
typedef struct sr_objset {
    struct sr_obj_node *head;
    int n;                   /* -1: a quadric (read, refused where it is used) */
    int group;               /* the group id of its objects' texture (parse_csg.c) */
} sr_objset;

/* An OBJECT value's objects: kept in its pattern pointer (both are 8-aligned
 * block memory: the conversion through void * gives the pointer back). */
static inline const sr_objset *sr_value_objs(const sr_value *v)
{
    return v->kind == SR_V_OBJECT ? (const sr_objset *)(const void *)v->pattern : 0;
}
static inline void sr_value_set_objs(sr_value *v, const sr_objset *o)
{
    v->kind = SR_V_OBJECT;
    v->pattern = (const struct sr_pattern *)(const void *)o;
}

struct sr_macro;

/* A declaration. A finish or texture keeps its finish apart (`finish`,
 * allocated the first time the name holds one): the others never pay for
 * one. */
typedef struct sr_decl {
    struct sr_decl *next;
    char name[SR_MAX_IDENT + 1];
    sr_value value;          /* value.finish = finish for FINISH and TEXTURE */
    sr_finish *finish;       /* its own finish, NULL until it needs one */
    struct sr_macro *macro;       /* a #macro's name: its body (parse_flow.c) */
    int scope;                    /* 0: global; n: a local of the n-th open macro call */
    struct sr_decl *scope_next;   /* the other locals of that call */
    sr_xf *xf;                    /* SR_V_TRANSFORM: its transform, NULL until it holds one */
} sr_decl;

#if SR_ENABLE_DIRECTIVES
/* #macro NAME(P1, ..., Pn): where its body starts, in which file. */
typedef struct sr_macro {
    sr_lexer body;                /* just after the parameter list's ')' */
    const char *file;
    int nparams;
    const char *param[SR_MAX_MACRO_PARAMS];   /* into the scene text */
    unsigned char param_len[SR_MAX_MACRO_PARAMS];
} sr_macro;
#endif

/* The #declare table: chained hashing, with buckets allocated once from the
 * block at the start of the parse, sized from the scene's length (a bucket
 * per SR_DECL_MIN_BYTES of text: a declaration line is about that long,
 * the shortest, "#local a=1;\n", 12, so chains average at most ~5) and
 * capped by the block's free space, so lookups stay O(1) on average for
 * any scene the block can hold. Small: on an 8 KB board the table is part
 * of the parse's peak. */
#define SR_DECL_MIN_BUCKETS 16
#define SR_DECL_MIN_BYTES 64      /* text per bucket */
#define SR_DECL_BLOCK_SHARE 16    /* buckets take at most 1/16 of the free block */

/* Objects and materials are collected in lists while parsing, then copied
 * into arrays (their count is not known until the end of the file). The
 * parser's state, the lists and the #declare table are temporary
 * allocations (arena.h): released when the parse ends. */
typedef struct sr_obj_node {
    struct sr_obj_node *next;
    sr_object obj;
    sr_material mat;
    sr_xf *xf;               /* NULL, or obj is transformed by *xf (parse_transform.c) */
    uint8_t own_pattern;     /* mat.pattern is this object's copy (its transforms move it) */
    uint8_t inverse;         /* inverse: inside out (only CSG's intersection would ask) */
    uint8_t textured;        /* a texture { } block was read: a transparent one over it is refused */
    int tex_owner;           /* whose texture it has: -1 its own, 0 none yet (a group's
                                texture goes to it), n > 0 that of group n (parse_csg.c);
                                the four fill what was own_pattern's int and padding:
                                a scene without CSG keeps its memory_used */
} sr_obj_node;

#if SR_ENABLE_DIRECTIVES
/* An open #if, #while, #for or #switch (parse_flow.c). */
enum { SR_FLOW_IF, SR_FLOW_WHILE, SR_FLOW_FOR, SR_FLOW_SWITCH, SR_FLOW_MACRO };
typedef struct sr_flow_frame {
    unsigned char kind;
    int line, col;           /* of the directive, for its errors */
    sr_lexer back;           /* WHILE: just after '#while'; FOR: just after its ')';
                                MACRO: the caller, just after the call's ')' */
    const char *file;        /* MACRO: the caller's file */
    sr_decl *locals;         /* MACRO: the caller's own locals (restored on return) */
    sr_decl *var;            /* FOR: the loop variable */
    sr_real start, end, step, current;   /* FOR; SWITCH: start is the value */
    int32_t k;               /* FOR: passes so far (current = start + k * step) */
} sr_flow_frame;
#endif

/* A file whose #include is being read: where its parent resumes. */
typedef struct sr_include_frame {
    sr_lexer lx;             /* the parent's lexer, just after the file name */
    const char *file;        /* the parent's name */
    int nflow;               /* directives open when the include began */
} sr_include_frame;
/* Lights likewise: one node each, so the context keeps exactly as many
 * sr_light as the scene has (no SR_MAX_LIGHTS-sized table). */
typedef struct sr_light_node {
    struct sr_light_node *next;
    sr_light light;
} sr_light_node;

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
    const uint16_t *noise_hash;      /* the noise patterns' hash, built at the first one */
    int noise_generator;             /* global_settings' noise_generator; 0: POV-Ray's 2 */
    sr_real clock;           /* cfg.clock's value (0 without one), and whether */
    int clock_on;            /* it was given: POV-Ray's clock and clock_on */
    sr_obj_node *obj_head, *obj_tail;
    int nobjects;
    int ngroups;             /* union/merge/object groups so far: their ids (parse_csg.c;
                                here and below in what was padding) */
    sr_include_frame *inc;   /* SR_MAX_INCLUDE_DEPTH frames, from the block at the first
                                #include: a scene without one pays nothing */
    int ninc;
    int last_group;          /* the group id of the union or object { } just read, 0 if none */
#if SR_ENABLE_DIRECTIVES
    sr_flow_frame *flow;     /* SR_MAX_FLOW_DEPTH frames, from the block at the first
                                directive that opens one (parse_flow.c) */
    int nflow;
    int flow_busy;           /* reading a directive's own parameters */
    uint32_t flow_tokens;    /* tokens read, kept or skipped: <= SR_MAX_PARSE_TOKENS */
    uint32_t flow_passes;    /* loop passes: <= SR_MAX_LOOP_PASSES */
    int scope;               /* macro calls open (0: the file's own level) */
    sr_decl *locals;         /* the innermost call's parameters and #locals */
    int name_next;           /* the next word is a name (#declare X, #ifdef (X)): no call */
#endif
    sr_light_node *light_head, *light_tail;
    /* #default { }: what a new pigment, finish and texture start from */
    int has_default;
    sr_real default_pigment[5];
    const struct sr_pattern *default_pattern;
    sr_finish default_finish;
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
/* at the end of an included file: back to its parent (1), or 0 at the end
 * of the scene itself (parse_scene.c) */
int sr_include_pop(sr_parser *p);
int sr_is_punct(const sr_parser *p, char c);
int sr_is_word(const sr_parser *p, const char *w);
int sr_expect_punct(sr_parser *p, char c);
int sr_accept_punct(sr_parser *p, char c);
int sr_enter(sr_parser *p);     /* nesting guard */
/* append n bytes of s, any unprintable byte as '?' (messages stay text) */
struct sr_strbuf;
void sr_put_printable(struct sr_strbuf *sb, const char *s, size_t n);
void sr_leave(sr_parser *p);

/* parse_func.c: the functions (their word is current; reads the arguments) */
enum {
    SR_FN_MOD, SR_FN_DIV, SR_FN_INT, SR_FN_FLOOR, SR_FN_CEIL, SR_FN_TAN, SR_FN_ATAN, SR_FN_ATAN2,
    SR_FN_ASIN, SR_FN_ACOS, SR_FN_DEGREES, SR_FN_EXP, SR_FN_LN, SR_FN_LOG,
    SR_FN_VLENGTH, SR_FN_VNORMALIZE, SR_FN_VDOT, SR_FN_VCROSS, SR_FN_VROTATE   /* vectors from here */
};
int sr_parse_function(sr_parser *p, int fn, sr_value *out);

/* parse_expr.c */
/* a word the expression grammar reads itself (pi, x, sqrt, mod, rgb, ...),
 * even where the keyword lists call it outside the subset */
int sr_is_builtin_word(const char *text, size_t len);
int sr_parse_expression(sr_parser *p, sr_value *out);
/* with comparisons, & | ! and c ? a : b: inside ( ) and directive conditions */
int sr_parse_full_expression(sr_parser *p, sr_value *out);
/* a string: "text", concat(...), str(F, L, P); into buf (cut to cap - 1).
 * It ends a directive: its last token stays current (nothing after it is read). */
int sr_parse_string(sr_parser *p, char *buf, size_t cap);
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
/* the declaration of text[0..len) (name: the same, NUL-terminated) as *v:
 * #declare's global entry, made if new; NULL if the block is full. Lookup
 * and insert share one hash (parse_decl.c). */
sr_decl *sr_decl_define(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1],
                        const sr_value *v);
void sr_decl_value(const sr_decl *d, sr_value *out);   /* *out = its value */
/* #local inside a macro call: the call's own entry (made if new, shadowing
 * any outer one); outside a call the same as sr_decl_define */
sr_decl *sr_decl_define_local(sr_parser *p, const char *text, size_t len, const char name[SR_MAX_IDENT + 1],
                              const sr_value *v);
/* a new entry not yet in the table (a macro argument being read), its value
 * (-1: the block is full), and linking it */
sr_decl *sr_decl_new(sr_parser *p, const char *text, size_t len);
int sr_decl_set(sr_parser *p, sr_decl *d, const sr_value *v);
void sr_decl_link_local(sr_parser *p, sr_decl *d);
/* a call returns: its locals leave the table */
void sr_decl_drop_locals(sr_parser *p);
int sr_decl_table_init(sr_parser *p, size_t text_len);
int sr_decl_undef(sr_parser *p, const char *name, size_t len);   /* 1 if it was declared */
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
/* pigment[5] and *pattern (NULL: a plain colour) are what the block starts
 * from and what it leaves */
int sr_parse_pigment_block(sr_parser *p, sr_real pigment[5], const struct sr_pattern **pattern);
int sr_parse_finish_block(sr_parser *p, sr_finish *f);
int sr_parse_texture_block(sr_parser *p, sr_real pigment[5], const struct sr_pattern **pattern,
                           sr_finish *f);
/* what a new pigment, finish or texture starts from: #default's, else
 * POV-Ray's (black, no pattern; sr_default_finish) */
void sr_start_pigment(const sr_parser *p, sr_real pigment[5], const struct sr_pattern **pattern);
void sr_start_finish(const sr_parser *p, sr_finish *f);
int sr_parse_default(sr_parser *p);   /* after '#default' */

/* parse_pattern.c (SR_ENABLE_PATTERNS) */
struct sr_pattern;
int sr_pattern_keyword(const sr_parser *p);          /* its sr_pattern_kind, or -1 */
int sr_parse_pattern_pigment(sr_parser *p, const struct sr_pattern **out);
int sr_parse_pattern_modifiers(sr_parser *p, struct sr_pattern *pt);
int sr_parse_pattern_transform(sr_parser *p, struct sr_pattern *pt);  /* 1: one was read */
struct sr_pattern *sr_pattern_copy(sr_parser *p, const struct sr_pattern *src);
int sr_pattern_ready(sr_parser *p, const struct sr_pattern *pt);
int sr_parse_sky_sphere(sr_parser *p);
int sr_parse_declared_color_map(sr_parser *p, sr_value *v);   /* #declare M = color_map { } */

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

/* parse_scene.c: what parse_shape.c shares with sphere, plane and box */
int sr_parse_object_modifier(sr_parser *p, sr_obj_node *n);   /* one of them */
/* n's pattern (if any) follows the object's transform item just parsed */
int sr_parse_directive(sr_parser *p);   /* #declare, #local, #include, #version at the current token */
void sr_append_object(sr_parser *p, sr_obj_node *n);
int sr_apply_translate(sr_parser *p, sr_object *o, sr_vec3 t);
int sr_apply_scale(sr_parser *p, sr_object *o, sr_real s);
int sr_parse_uniform_scale(sr_parser *p, sr_real *s);
/* x = x op y (v likewise) within the parse range, or an error at the item */
int sr_xop(sr_parser *p, sr_real *x, char op, sr_real y);
int sr_v3_op(sr_parser *p, sr_vec3 *v, char op, sr_vec3 t);

/* parse_shape.c: disc, cylinder, cone, triangle, smooth_triangle, mesh */
int sr_is_shape_word(const sr_parser *p);
int sr_parse_shape(sr_parser *p);                 /* at its keyword */
int sr_shape_translate(sr_parser *p, sr_object *o, sr_vec3 t);
int sr_shape_scale(sr_parser *p, sr_object *o, sr_real s);

/* parse_csg.c: union, merge, intersection, difference, object { } and
 * declared objects */
int sr_is_csg_word(const sr_parser *p);
int sr_parse_csg_statement(sr_parser *p);          /* at its keyword: the objects join the scene */
int sr_parse_declared_object(sr_parser *p, sr_value *v);  /* #declare N = <object>: into v */
int sr_is_object_start(const sr_parser *p);        /* the word starts an object */
/* parse_scene.c: an object's pattern moved by a transform item (SR_XI_*) */
int sr_node_move_pattern(sr_parser *p, sr_obj_node *n, int kind, sr_vec3 arg);
int sr_parse_object_at(sr_parser *p);              /* sphere, plane, box, a shape, CSG: appended */

/* parse_scene.c (statements) uses all of the above */

/* parse_transform.c: translate, scale, rotate, matrix, transform */
void sr_xf_identity(sr_xf *x);
int sr_xf_compose(sr_parser *p, sr_xf *x, const sr_xf *a, int line, int col);   /* x = a after x */
int sr_is_transform_word(const sr_parser *p);
int sr_parse_declared_transform(sr_parser *p, sr_xf *x);      /* { ... } of #declare T = transform */
/* one modifier item; what it was (SR_XI_*) and, for translate, scale and
 * rotate, its vector */
enum { SR_XI_TRANSLATE, SR_XI_SCALE, SR_XI_ROTATE, SR_XI_OTHER };
int sr_parse_object_transform(sr_parser *p, sr_obj_node *n, int *kind, sr_vec3 *arg);
int sr_parse_transform_item(sr_parser *p, sr_xf *x, int *kind, sr_vec3 *arg);   /* the item alone */
/* x applied to a point (m v + t), to a normal (mi^T n, not made unit), checked */
int sr_xf_point(sr_parser *p, const sr_xf *x, sr_vec3 v, sr_vec3 *out, int line, int col);
int sr_xf_normal(sr_parser *p, const sr_xf *x, sr_vec3 n, sr_vec3 *out, int line, int col);
int sr_finish_object_transform(sr_parser *p, sr_obj_node *n); /* at the object's '}' */
/* the transform item a (SR_XI_* kind, arg) on an object already finished */
int sr_parse_transform_item_xf(sr_parser *p, sr_xf *x, int *kind, sr_vec3 *arg);
int sr_node_transform(sr_parser *p, sr_obj_node *n, const sr_xf *a, int kind, sr_vec3 arg, int line, int col);
int sr_apply_object_xf(sr_parser *p, sr_obj_node *n, const sr_xf *a, int kind, sr_vec3 arg, int line, int col);
/* parse_scene.c: an object's own translate and uniform scale */
int sr_apply_translate(sr_parser *p, sr_object *o, sr_vec3 t);
int sr_apply_scale(sr_parser *p, sr_object *o, sr_real s);

#endif
