/* parse_expr.c - numeric, vector and colour expressions.
 *
 *   full    := logical ['?' full ':' full]              (SR_ENABLE_DIRECTIVES)
 *   logical := rel (('&' | '|') rel)*
 *   rel     := expr (('<' | '<=' | '=' | '!=' | '>=' | '>') expr)*
 *   expr    := term  (('+' | '-') term)*
 *   term    := unary (('*' | '/') unary)*
 *   unary   := ('-' | '+' | '!') unary | primary
 *   primary := (number | '(' full ')' | '<' expr (',' expr){1,4} '>'
 *            | x | y | z | pi | image_width | image_height | true | false | on | off
 *            | sqrt '(' expr ')' | abs | sin | cos | radians | pow '(' expr ',' expr ')'
 *            | min/max '(' expr ',' expr ')' | mod div int floor ceil tan atan atan2
 *            | asin acos degrees exp ln log vlength vnormalize vdot vcross vrotate (parse_func.c)
 *            | rgb expr | rgbf expr | rgbt expr | rgbft expr | color colour-body
 *            | identifier) ('.' component)*        (V.x, C.red, ...)
 *
 * A float combined with a vector or colour is promoted to all components,
 * as POV-Ray does. Recursion is bounded by the nesting guard. As in
 * POV-Ray, comparisons need parentheses (or a directive's condition): in
 * <a, b > c> the '>' closes the vector.
 */
#include "parse.h"
#include "colors_inc.h"
#include "util.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

static int sr_parse_unary(sr_parser *p, sr_value *out);

static int sr_ncomp(sr_value_kind k)
{
    return k == SR_V_FLOAT ? 1 : (k == SR_V_VECTOR ? 3 : 5);
}

static void sr_value_float(sr_value *v, sr_real x)
{
    sr_memzero(v, sizeof *v);
    v->kind = SR_V_FLOAT;
    v->v[0] = x;
}

/* Promote a to the kind of b (float -> vector -> colour). */
static void sr_promote(sr_value *a, sr_value_kind to)
{
    int i;
    if (a->kind == to || sr_ncomp(a->kind) >= sr_ncomp(to))
        return;
    if (a->kind == SR_V_FLOAT) {
        for (i = 1; i < 5; i++)
            a->v[i] = (to == SR_V_COLOUR && i >= 3) ? a->v[0] : (i < 3 ? a->v[0] : 0);
    } else {           /* vector to colour: filter and transmit 0 */
        a->v[3] = 0;
        a->v[4] = 0;
    }
    a->kind = to;
}

static int sr_check_numeric(sr_parser *p, const sr_value *v, int line, int col)
{
    if (v->kind > SR_V_COLOUR)   /* a pigment, finish, texture, transform, color_map, object */
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col,
                          "a pigment, finish, texture, color_map or object cannot be used in arithmetic", "", "");
    return 0;
}

static int sr_check_range(sr_parser *p, const sr_value *v, int line, int col)
{
    int i, n = sr_ncomp(v->kind);
    for (i = 0; i < n; i++)
        if (!(v->v[i] <= SR_PARSE_VALUE_MAX && v->v[i] >= -SR_PARSE_VALUE_MAX))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "value out of range", SR_PARSE_RANGE_TEXT, "");
    return 0;
}

/* a op b, or -1 if the result leaves the parse range (the scalar layer
 * checks it: real.h) */
int sr_parse_arith(char op, sr_real a, sr_real b, sr_real *out)
{
    return sr_real_op_within(op, a, b, SR_PARSE_VALUE_MAX, out);
}

static int sr_binary(sr_parser *p, sr_value *a, sr_value *b, char op, int line, int col)
{
    int i, n;
    SR_TRY(sr_check_numeric(p, a, line, col));
    SR_TRY(sr_check_numeric(p, b, line, col));
    if (sr_ncomp(a->kind) < sr_ncomp(b->kind))
        sr_promote(a, b->kind);
    else
        sr_promote(b, a->kind);
    n = sr_ncomp(a->kind);
    for (i = 0; i < n; i++) {
        if (op == '/' && b->v[i] == 0) {
            /* POV-Ray leaves a 0/0 filter or transmit component alone */
            if (a->v[i] == 0 && i >= 3)
                continue;
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "division by zero", "", "");
        }
        if (!p->ctx->lossy_line && sr_real_op_lossy(op, a->v[i], b->v[i])) {
            p->ctx->lossy_line = line;    /* judged at load (normalize.c) */
            p->ctx->lossy_col = col;
        }
        if (sr_parse_arith(op, a->v[i], b->v[i], &a->v[i]) < 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "value out of range", SR_PARSE_RANGE_TEXT, "");
    }
    return 0;
}

/* One precedence level: operand (op operand)*, with ops a or b. */
static int sr_parse_level(sr_parser *p, sr_value *out, char a, char b,
                          int (*operand)(sr_parser *, sr_value *))
{
    SR_TRY(operand(p, out));
    while (sr_is_punct(p, a) || sr_is_punct(p, b)) {
        sr_value rhs;
        char op = p->tok.text[0];
        int line = p->tok.line, col = p->tok.col;
        sr_next(p);
        SR_TRY(operand(p, &rhs));
        SR_TRY(sr_binary(p, out, &rhs, op, line, col));
    }
    return 0;
}

static int sr_parse_term(sr_parser *p, sr_value *out)
{
    return sr_parse_level(p, out, '*', '/', sr_parse_unary);
}

int sr_parse_expression(sr_parser *p, sr_value *out)
{
    return sr_parse_level(p, out, '+', '-', sr_parse_term);
}

/* '(' expr ')' as a function argument list of n floats */
static int sr_parse_args(sr_parser *p, sr_real *args, int n)
{
    int i;
    SR_TRY(sr_expect_punct(p, '('));
    for (i = 0; i < n; i++) {
        if (i)
            SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_float(p, &args[i]));
    }
    return sr_expect_punct(p, ')');
}

static int sr_parse_vector_literal(sr_parser *p, sr_value *out)
{
    int n = 0;
    int line = p->tok.line, col = p->tok.col;
    sr_next(p);   /* '<' */
    sr_memzero(out, sizeof *out);
    for (;;) {
        sr_value c;
        SR_TRY(sr_parse_expression(p, &c));
        if (c.kind != SR_V_FLOAT)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "vector components must be numbers", "", "");
        if (n == 5)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "a vector has at most 5 components", "", "");
        out->v[n++] = c.v[0];
        if (sr_accept_punct(p, ','))
            continue;
        break;
    }
    SR_TRY(sr_expect_punct(p, '>'));
    if (n == 2)
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "2-component vectors are not supported", "", "");
    out->kind = n == 1 ? SR_V_FLOAT : (n == 3 ? SR_V_VECTOR : SR_V_COLOUR);
    return 0;
}

/* rgb / rgbf / rgbt / rgbft: an expression spread over the named channels. */
static int sr_parse_rgb_form(sr_parser *p, sr_value *out, int filter, int transmit)
{
    sr_value e;
    int line = p->tok.line, col = p->tok.col;
    int want = 3 + filter + transmit;
    int rc;
    sr_next(p);
    /* POV-Ray: rgb takes the whole numeric expression after it, so
     * rgb <a,b,c> + 0.1 adds 0.1 to the three channels (opaque) and
     * rgb 0.5 * 0.5 + 0.1 is rgb 0.35 (measured); a colour keyword inside
     * that expression is an error there */
    p->numeric_only++;
    rc = sr_parse_expression(p, &e);
    p->numeric_only--;
    SR_TRY(rc);
    SR_TRY(sr_check_numeric(p, &e, line, col));
    sr_memzero(out, sizeof *out);
    out->kind = SR_V_COLOUR;
    if (e.kind == SR_V_FLOAT) {
        int i;
        for (i = 0; i < want; i++)
            out->v[i] = e.v[0];
    } else {
        int have = e.kind == SR_V_VECTOR ? 3 : 5;
        int i;
        for (i = 0; i < 3; i++)
            out->v[i] = e.v[i];
        if (want > 3 && have <= 3)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "this colour form needs more components", "", "");
        if (filter)
            out->v[3] = e.v[3];
        if (transmit)
            out->v[4] = filter ? e.v[4] : e.v[3];
    }
    return 0;
}

/* The body after 'color': a colour expression and/or channel keywords. */
int sr_parse_colour(sr_parser *p, sr_value *out)
{
    int started = 0;
    sr_memzero(out, sizeof *out);
    out->kind = SR_V_COLOUR;
    for (;;) {
        int ch = -1;
        if (sr_is_word(p, "red")) ch = 0;
        else if (sr_is_word(p, "green")) ch = 1;
        else if (sr_is_word(p, "blue")) ch = 2;
        else if (sr_is_word(p, "filter")) ch = 3;
        else if (sr_is_word(p, "transmit")) ch = 4;
        else if (sr_is_word(p, "gray") || sr_is_word(p, "grey"))
            /* not a colour channel in POV-Ray 3.7: 'color gray 0.7' is its parse error */
            return sr_fail(p, SR_ERR_SYNTAX, sr_is_word(p, "gray") ? "'gray'" : "'grey'",
                           " is not a colour keyword in POV-Ray 3.7 (write rgb 0.7 for a grey)", "");
        if (ch >= 0) {
            sr_real x;
            sr_next(p);
            SR_TRY(sr_parse_float(p, &x));
            out->v[ch] = x;
            started = 1;
            continue;
        }
        if (started)
            return 0;
        {
            sr_value e;
            int line = p->tok.line, col = p->tok.col;
            SR_TRY(sr_parse_expression(p, &e));
            SR_TRY(sr_check_numeric(p, &e, line, col));
            sr_promote(&e, SR_V_COLOUR);
            *out = e;
            started = 1;
        }
    }
}

int sr_lookup_builtin_colour(const sr_parser *p, const char *name, size_t len, sr_value *out)
{
#if SR_ENABLE_COLORS_INC
    sr_real rgbf[4];
    int i;
    if (!p->colors_included || !sr_colors_inc_find(name, len, rgbf))
        return 0;
    sr_memzero(out, sizeof *out);
    out->kind = SR_V_COLOUR;
    for (i = 0; i < 4; i++)
        out->v[i] = rgbf[i];
    return 1;
#else
    (void)p; (void)name; (void)len; (void)out;
    return 0;                    /* #include "colors.inc" was refused */
#endif
}

static int sr_parse_identifier(sr_parser *p, sr_value *out)
{
    const sr_decl *d = sr_lookup(p, p->tok.text, p->tok.len);
    char name[SR_MAX_IDENT + 1];
    sr_strbuf sb;
    if (d) {
        sr_decl_value(d, out);
        sr_next(p);
        return 0;
    }
    if (sr_lookup_builtin_colour(p, p->tok.text, p->tok.len, out)) {
        sr_next(p);
        return 0;
    }
    SR_TRY(sr_fail_keyword(p, "'", "' cannot start an expression"));
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, p->tok.text, p->tok.len);
    return sr_fail(p, SR_ERR_SYNTAX, "undeclared identifier '", name, "'");
}

static int sr_parse_primary_inner(sr_parser *p, sr_value *out);

/* The words that start a primary other than a number, bracket or
 * identifier, with what they are (the argument: the axis, the bool's
 * value, the function, the rgb form's channels). */
typedef enum sr_builtin {
    SR_BI_NONE, SR_BI_AXIS, SR_BI_VERSION, SR_BI_PI, SR_BI_IMAGE_SIZE, SR_BI_BOOL,
    SR_BI_FUNC1, SR_BI_FUNC2, SR_BI_RGB, SR_BI_COLOUR, SR_BI_FUNC, SR_BI_CLOCK
} sr_builtin;

/* clock and its kin for one frame, as POV-Ray 3.7 gives them without an
 * animation: clock is +K's value (0 by default), clock_on is true when +K
 * was given, the rest are 0 */
enum { SR_CLOCK_VALUE, SR_CLOCK_ON, SR_CLOCK_ZERO };

enum { SR_F_SQRT, SR_F_ABS, SR_F_SIN, SR_F_COS, SR_F_RADIANS, SR_F_POW, SR_F_MIN, SR_F_MAX };

static sr_builtin sr_find_builtin(const char *text, size_t len, int *arg)
{
    static const struct {
        const char *name;
        unsigned char kind, arg;
    } table[] = {
        { "x", SR_BI_AXIS, 0 }, { "y", SR_BI_AXIS, 1 }, { "z", SR_BI_AXIS, 2 },
        { "version", SR_BI_VERSION, 0 }, { "pi", SR_BI_PI, 0 },
        { "image_width", SR_BI_IMAGE_SIZE, 0 }, { "image_height", SR_BI_IMAGE_SIZE, 1 },
        { "true", SR_BI_BOOL, 1 }, { "on", SR_BI_BOOL, 1 }, { "yes", SR_BI_BOOL, 1 },
        { "false", SR_BI_BOOL, 0 }, { "off", SR_BI_BOOL, 0 }, { "no", SR_BI_BOOL, 0 },
        { "sqrt", SR_BI_FUNC1, SR_F_SQRT }, { "abs", SR_BI_FUNC1, SR_F_ABS },
        { "sin", SR_BI_FUNC1, SR_F_SIN }, { "cos", SR_BI_FUNC1, SR_F_COS },
        { "radians", SR_BI_FUNC1, SR_F_RADIANS },
        { "pow", SR_BI_FUNC2, SR_F_POW }, { "min", SR_BI_FUNC2, SR_F_MIN },
        { "max", SR_BI_FUNC2, SR_F_MAX },
        { "mod", SR_BI_FUNC, SR_FN_MOD }, { "div", SR_BI_FUNC, SR_FN_DIV },
        { "int", SR_BI_FUNC, SR_FN_INT }, { "floor", SR_BI_FUNC, SR_FN_FLOOR },
        { "ceil", SR_BI_FUNC, SR_FN_CEIL }, { "tan", SR_BI_FUNC, SR_FN_TAN },
        { "atan", SR_BI_FUNC, SR_FN_ATAN }, { "atan2", SR_BI_FUNC, SR_FN_ATAN2 },
        { "asin", SR_BI_FUNC, SR_FN_ASIN }, { "acos", SR_BI_FUNC, SR_FN_ACOS },
        { "degrees", SR_BI_FUNC, SR_FN_DEGREES }, { "exp", SR_BI_FUNC, SR_FN_EXP },
        { "ln", SR_BI_FUNC, SR_FN_LN }, { "log", SR_BI_FUNC, SR_FN_LOG },
        { "vlength", SR_BI_FUNC, SR_FN_VLENGTH }, { "vnormalize", SR_BI_FUNC, SR_FN_VNORMALIZE },
        { "vdot", SR_BI_FUNC, SR_FN_VDOT }, { "vcross", SR_BI_FUNC, SR_FN_VCROSS },
        { "vrotate", SR_BI_FUNC, SR_FN_VROTATE },
        { "rgb", SR_BI_RGB, 0 }, { "rgbf", SR_BI_RGB, 1 }, { "rgbt", SR_BI_RGB, 2 },
        { "rgbft", SR_BI_RGB, 3 }, { "color", SR_BI_COLOUR, 0 }, { "colour", SR_BI_COLOUR, 0 },
        { "clock", SR_BI_CLOCK, SR_CLOCK_VALUE }, { "clock_on", SR_BI_CLOCK, SR_CLOCK_ON },
        { "clock_delta", SR_BI_CLOCK, SR_CLOCK_ZERO }, { "initial_clock", SR_BI_CLOCK, SR_CLOCK_ZERO },
        { "final_clock", SR_BI_CLOCK, SR_CLOCK_ZERO }, { "initial_frame", SR_BI_CLOCK, SR_CLOCK_ZERO },
        { "final_frame", SR_BI_CLOCK, SR_CLOCK_ZERO }, { "frame_number", SR_BI_CLOCK, SR_CLOCK_ZERO },
    };
    size_t i;
    for (i = 0; i < sizeof table / sizeof table[0]; i++)
        if (sr_streq_n(text, len, table[i].name)) {
            *arg = table[i].arg;
            return (sr_builtin)table[i].kind;
        }
    *arg = 0;
    return SR_BI_NONE;
}

int sr_is_builtin_word(const char *text, size_t len)
{
    int arg;
    return sr_find_builtin(text, len, &arg) != SR_BI_NONE;
}

/* V.x, C.red, ...: one component of a vector or colour, as POV-Ray's dot
 * operator (x/u/red, y/v/green, z/blue, filter/t, transmit). */
static int sr_parse_member(sr_parser *p, sr_value *out)
{
    static const struct {
        const char *name;
        unsigned char index;
    } members[] = {
        { "x", 0 }, { "u", 0 }, { "red", 0 }, { "y", 1 }, { "v", 1 }, { "green", 1 }, { "z", 2 },
        { "blue", 2 }, { "filter", 3 }, { "t", 3 }, { "transmit", 4 },
    };
    size_t i;
    int line = p->tok.line, col = p->tok.col;
    sr_next(p);                  /* '.' */
    if (p->tok.kind == SR_TOK_WORD)
        for (i = 0; i < sizeof members / sizeof members[0]; i++)
            if (sr_streq_n(p->tok.text, p->tok.len, members[i].name)) {
                int k = members[i].index;
                if (out->kind > SR_V_COLOUR)
                    return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "'.' needs a vector or colour", "", "");
                if (out->kind == SR_V_VECTOR && k > 2)
                    return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "a vector has no such component", "", "");
                sr_value_float(out, out->kind == SR_V_FLOAT ? out->v[0] : out->v[k]);
                sr_next(p);
                return 0;
            }
    return sr_fail_token(p, "a component after '.' (x y z, red green blue filter transmit)");
}

/* Every primary counts toward the nesting limit: 'rgb rgb rgb ...' and
 * 'color color ...' recurse through here without a bracket. */
static int sr_parse_primary(sr_parser *p, sr_value *out)
{
    int rc;
    SR_TRY(sr_enter(p));
    rc = sr_parse_primary_inner(p, out);
    while (rc == 0 && sr_is_punct(p, '.'))
        rc = sr_parse_member(p, out);
    sr_leave(p);
    return rc;
}

/* inside rgb's expression a colour keyword is an error */
static int sr_colour_allowed(sr_parser *p)
{
    if (p->numeric_only)
        return sr_fail_token(p, "a numeric expression (a colour keyword starts a colour, not a term)");
    return 0;
}

static int sr_parse_primary_inner(sr_parser *p, sr_value *out)
{
    sr_token *t = &p->tok;
    int arg;
    if (t->kind == SR_TOK_NUMBER) {
        sr_real x;
        if (t->overflow || sr_real_from_decimal(t->mant, t->exp10, &x) < 0 ||
            !(x <= SR_PARSE_VALUE_MAX)) {
            char num[40];
            sr_strbuf sb;
            sr_sb_init(&sb, num, sizeof num);
            sr_sb_putn(&sb, t->text, t->len > 32 ? 32 : t->len);
            return sr_fail(p, SR_ERR_RANGE, "number ", num, " out of range" SR_PARSE_RANGE_TEXT);
        }
        sr_value_float(out, x);
        sr_next(p);
        return 0;
    }
    if (sr_is_punct(p, '(')) {
        sr_next(p);
        SR_TRY(sr_parse_full_expression(p, out));
        return sr_expect_punct(p, ')');
    }
    if (sr_is_punct(p, '<'))
        return sr_parse_vector_literal(p, out);
    if (t->kind == SR_TOK_ERROR)
        return sr_fail_lex(p);
    if (t->kind != SR_TOK_WORD)
        return sr_fail_token(p, "a number, vector or colour");

    switch (sr_find_builtin(t->text, t->len, &arg)) {
    case SR_BI_NONE:
        break;
    case SR_BI_AXIS:
        sr_memzero(out, sizeof *out);
        out->kind = SR_V_VECTOR;
        out->v[arg] = SR_R(1);
        sr_next(p);
        return 0;
    case SR_BI_VERSION:
        /* the language version in effect: 3.7 before any #version, as
         * POV-Ray (include files save it, set their own and restore it) */
        sr_value_float(out, sr_div(sr_from_int(sr_language_version(p)), SR_R(100)));
        sr_next(p);
        return 0;
    case SR_BI_PI:
        sr_value_float(out, SR_PI);
        sr_next(p);
        return 0;
    case SR_BI_IMAGE_SIZE:
        sr_value_float(out, sr_from_int(arg ? p->ctx->cfg.height : p->ctx->cfg.width));
        sr_next(p);
        return 0;
    case SR_BI_BOOL:
        sr_value_float(out, sr_from_int(arg));
        sr_next(p);
        return 0;
    case SR_BI_CLOCK:
        sr_value_float(out, arg == SR_CLOCK_VALUE ? p->clock : arg == SR_CLOCK_ON ? sr_from_int(p->clock_on) : 0);
        sr_next(p);
        return 0;
    case SR_BI_FUNC1: {
        sr_real a;
        int line = t->line, col = t->col;
        sr_next(p);
        SR_TRY(sr_parse_args(p, &a, 1));
        if (arg == SR_F_SQRT && a < 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "sqrt of a negative number", "", "");
        if ((arg == SR_F_RADIANS || arg == SR_F_SIN || arg == SR_F_COS) && sr_abs(a) > SR_R(1.0e6))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "angle out of range", "", "");
        sr_value_float(out, arg == SR_F_SQRT ? sr_sqrt(a) : arg == SR_F_ABS ? sr_abs(a) :
                            arg == SR_F_SIN ? sr_sin(a) : arg == SR_F_COS ? sr_cos(a)
                                            : sr_mul(sr_div(a, SR_R(180)), SR_PI));
        return 0;
    }
    case SR_BI_FUNC2: {
        sr_real a[2];
        int line = t->line, col = t->col;
        sr_next(p);
        SR_TRY(sr_parse_args(p, a, 2));
        if (arg == SR_F_POW) {
            if (a[0] < 0)
                return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "pow of a negative base", "", "");
            sr_value_float(out, sr_pow(a[0], a[1]));
            return sr_check_range(p, out, line, col);
        }
        sr_value_float(out, arg == SR_F_MIN ? sr_min(a[0], a[1]) : sr_max(a[0], a[1]));
        return 0;
    }
    case SR_BI_FUNC:
        return sr_parse_function(p, arg, out);
    case SR_BI_RGB:       /* arg: bit 0 filter, bit 1 transmit */
        SR_TRY(sr_colour_allowed(p));
        return sr_parse_rgb_form(p, out, arg & 1, arg >> 1);
    case SR_BI_COLOUR:
        SR_TRY(sr_colour_allowed(p));
        sr_next(p);
        return sr_parse_colour(p, out);
    }
    return sr_parse_identifier(p, out);
}

static int sr_parse_unary(sr_parser *p, sr_value *out)
{
#if SR_ENABLE_DIRECTIVES
    if (sr_is_punct(p, '!')) {
        int line = p->tok.line, col = p->tok.col;
        int rc;
        sr_next(p);
        SR_TRY(sr_enter(p));
        rc = sr_parse_unary(p, out);
        sr_leave(p);
        SR_TRY(rc);
        if (out->kind != SR_V_FLOAT)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "'!' takes a number", "", "");
        sr_value_float(out, sr_abs(out->v[0]) > SR_R(1.0e-10) ? SR_R(0) : SR_R(1));
        return 0;
    }
#endif
    if (sr_is_punct(p, '-') || sr_is_punct(p, '+')) {
        int neg = p->tok.text[0] == '-';
        int line = p->tok.line, col = p->tok.col;
        int i, rc;
        sr_next(p);
        SR_TRY(sr_enter(p));
        rc = sr_parse_unary(p, out);
        sr_leave(p);
        SR_TRY(rc);
        SR_TRY(sr_check_numeric(p, out, line, col));
        if (neg)
            for (i = 0; i < 5; i++)
                out->v[i] = -out->v[i];
        return 0;
    }
    return sr_parse_primary(p, out);
}

int sr_parse_float(sr_parser *p, sr_real *out)
{
    sr_value v;
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_parse_expression(p, &v));
    if (v.kind != SR_V_FLOAT)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "expected a number, found a vector or colour", "", "");
    *out = v.v[0];
    return 0;
}

int (sr_parse_int)(sr_parser *p, int lo, int hi, const char *what, int *out)
{
    sr_real x;
    int line = p->tok.line, col = p->tok.col;
    int32_t i;
#if !SR_ENABLE_MESSAGES
    (void)what;
#endif
    SR_TRY(sr_parse_float(p, &x));
    char range[32];
    sr_strbuf sb;
    sr_sb_init(&sb, range, sizeof range);
    sr_sb_puts(&sb, " out of range (");
    sr_sb_putint(&sb, lo);
    sr_sb_puts(&sb, "..");
    sr_sb_putint(&sb, hi);
    sr_sb_puts(&sb, ")");
    /* range first: converting a value beyond int32 would be undefined */
    if (!(x >= sr_from_int(lo > -SR_PARSE_INT_MAX ? lo - 1 : -SR_PARSE_INT_MAX) &&
          x <= sr_from_int(hi < SR_PARSE_INT_MAX ? hi + 1 : SR_PARSE_INT_MAX)))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, what, range, "");
    /* POV-Ray rounds integer arguments */
    i = sr_floor_int(x);
    if (x - sr_from_int(i) >= SR_R(0.5))
        i++;
    if (i < lo || i > hi)
        return sr_fail_at(p, SR_ERR_RANGE, line, col, what, range, "");
    *out = (int)i;
    return 0;
}

int sr_parse_vector(sr_parser *p, sr_vec3 *out)
{
    sr_value v;
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_parse_expression(p, &v));
    SR_TRY(sr_check_numeric(p, &v, line, col));
    sr_promote(&v, SR_V_VECTOR);
    *out = sr_v3(v.v[0], v.v[1], v.v[2]);
    return 0;
}

/* After a flag keyword, POV-Ray accepts an optional boolean. */
int sr_parse_bool_opt(sr_parser *p, int *out)
{
    sr_token *t = &p->tok;
    if (t->kind == SR_TOK_NUMBER || sr_is_word(p, "on") || sr_is_word(p, "off") ||
        sr_is_word(p, "true") || sr_is_word(p, "false") || sr_is_word(p, "yes") ||
        sr_is_word(p, "no")) {
        sr_real x;
        SR_TRY(sr_parse_float(p, &x));
        *out = x != 0;
        return 0;
    }
    *out = 1;
    return 0;
}

#if SR_ENABLE_DIRECTIVES
/* ---- comparisons, logic and the conditional (POV-Ray's Parse_Express) ---- */

#define SR_EXPR_EPSILON SR_R(1.0e-10)   /* POV-Ray's EPSILON: 0 in fixed point */

static int sr_truth(sr_real x)
{
    return sr_abs(x) > SR_EXPR_EPSILON;
}

static int sr_parse_float_operand(sr_parser *p, int (*operand)(sr_parser *, sr_value *), sr_real *out,
                                  const char *what)
{
    sr_value v;
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(operand(p, &v));
    if (v.kind != SR_V_FLOAT)
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, what, " of vectors or colours is not supported", "");
    *out = v.v[0];
    return 0;
}

/* expr (op expr)*: '<' '<=' '=' '!=' '>=' '>'. Equality within EPSILON. */
static int sr_parse_rel(sr_parser *p, sr_value *out)
{
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_parse_expression(p, out));
    for (;;) {
        char op;
        sr_real a, b = SR_R(0);
        int r;
        if (sr_is_punct(p, '<') || sr_is_punct(p, '>') || sr_is_punct(p, '=')) {
            op = p->tok.text[0];
            sr_next(p);
            if (op != '=' && sr_is_punct(p, '=')) {
                op = op == '<' ? 'l' : 'g';
                sr_next(p);
            }
        } else if (sr_is_punct(p, '!')) {
            sr_next(p);
            if (!sr_is_punct(p, '='))
                return sr_fail_token(p, "'=' after '!' (a comparison)");
            op = 'n';
            sr_next(p);
        } else {
            return 0;
        }
        if (out->kind != SR_V_FLOAT)
            return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                              "comparison of vectors or colours is not supported", "", "");
        a = out->v[0];
        SR_TRY(sr_parse_float_operand(p, sr_parse_expression, &b, "comparison"));
        switch (op) {
        case '<': r = a < b; break;
        case '>': r = a > b; break;
        case 'l': r = a <= b || !sr_truth(a - b); break;
        case 'g': r = a >= b || !sr_truth(a - b); break;
        case '=': r = a == b || !sr_truth(a - b); break;
        default: r = a != b && sr_truth(a - b); break;
        }
        sr_value_float(out, r ? SR_R(1) : SR_R(0));
    }
}

/* rel (('&' | '|') rel)*, left to right at one level, as POV-Ray. */
static int sr_parse_logical(sr_parser *p, sr_value *out)
{
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_parse_rel(p, out));
    while (sr_is_punct(p, '&') || sr_is_punct(p, '|')) {
        char op = p->tok.text[0];
        sr_real b = SR_R(0);
        if (out->kind != SR_V_FLOAT)
            return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "'&' and '|' take numbers", "", "");
        sr_next(p);
        SR_TRY(sr_parse_float_operand(p, sr_parse_rel, &b, "'&' or '|'"));
        sr_value_float(out, (op == '&' ? sr_truth(out->v[0]) && sr_truth(b)
                                       : sr_truth(out->v[0]) || sr_truth(b)) ? SR_R(1) : SR_R(0));
    }
    return 0;
}

int sr_parse_full_expression(sr_parser *p, sr_value *out)
{
    int line = p->tok.line, col = p->tok.col;
    sr_value a, b;
    int rc;
    SR_TRY(sr_parse_logical(p, out));
    if (!sr_is_punct(p, '?'))
        return 0;
    if (out->kind != SR_V_FLOAT)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "the condition before '?' must be a number", "", "");
    sr_next(p);
    SR_TRY(sr_enter(p));
    rc = sr_parse_full_expression(p, &a);
    if (rc == 0)
        rc = sr_expect_punct(p, ':');
    if (rc == 0)
        rc = sr_parse_full_expression(p, &b);
    sr_leave(p);
    SR_TRY(rc);
    *out = sr_truth(out->v[0]) ? a : b;
    return 0;
}

/* ---- strings: "text", concat(S, ...), str(F, L, P) ---------------------- */

/* F with P decimals (0..16; -1: as many as it needs up to 6), at least |L|
 * characters: padded with spaces, or with zeros after the sign when L < 0
 * (POV-Ray's str). */
static int sr_format_number(sr_parser *p, sr_strbuf *sb, sr_real f, int width, int prec, int line, int col)
{
    char digits[48];
    int n = 0, neg = f < 0, i, zero_pad = width < 0, trim = prec < 0;
    int32_t ip;
    sr_real frac;
    if (neg)
        f = -f;
    if (!(f < SR_R(2.0e9)))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "str: the number is too large to print", "", "");
    if (trim)
        prec = 6;
    if (prec > 16)
        prec = 16;
    {   /* round at the last decimal */
        sr_real half = SR_R(0.5);
        for (i = 0; i < prec; i++)
            half = sr_div(half, SR_R(10));
        f = f + half;
    }
    ip = sr_floor_int(f);
    frac = f - sr_from_int(ip);
    do {
        digits[n++] = (char)('0' + ip % 10);
        ip /= 10;
    } while (ip > 0 && n < 12);
    {
        char out[48];
        int m = 0, len;
        if (neg)
            out[m++] = '-';
        for (i = n - 1; i >= 0; i--)
            out[m++] = digits[i];
        if (prec > 0) {
            int last = m;
            out[m++] = '.';
            for (i = 0; i < prec; i++) {
                int32_t d;
                frac = sr_mul(frac, SR_R(10));
                d = sr_floor_int(frac);
                if (d > 9)
                    d = 9;
                if (d < 0)
                    d = 0;
                frac = frac - sr_from_int(d);
                out[m++] = (char)('0' + d);
            }
            if (trim) {
                while (m > last + 1 && out[m - 1] == '0')
                    m--;
                if (m == last + 1)
                    m = last;
            }
        }
        len = m;
        if (width < 0)
            width = -width;
        for (; len < width && len < 40; len++) {
            if (zero_pad) {
                int at = neg ? 1 : 0;
                int k;
                for (k = m; k > at; k--)
                    out[k] = out[k - 1];
                out[at] = '0';
                m++;
            } else {
                sr_sb_puts(sb, " ");
            }
        }
        sr_sb_putn(sb, out, (size_t)m);
    }
    return 0;
}

/* `last`: the string ends a directive, so its final token (the string or
 * the ')') stays current and nothing after it is read. */
static int sr_close_string(sr_parser *p, int last)
{
    if (!last)
        return sr_expect_punct(p, ')');
    return sr_is_punct(p, ')') ? 0 : sr_fail_token(p, "')'");
}

static int sr_parse_string_into(sr_parser *p, sr_strbuf *sb, int last)
{
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_enter(p));
    if (p->tok.kind == SR_TOK_STRING) {
        sr_sb_putn(sb, p->tok.text, p->tok.len);
        if (!last)
            sr_next(p);
    } else if (sr_is_word(p, "concat")) {
        sr_next(p);
        SR_TRY(sr_expect_punct(p, '('));
        for (;;) {
            SR_TRY(sr_parse_string_into(p, sb, 0));
            if (!sr_accept_punct(p, ','))
                break;
        }
        SR_TRY(sr_close_string(p, last));
    } else if (sr_is_word(p, "str")) {
        sr_real f;
        int width, prec;
        sr_next(p);
        SR_TRY(sr_expect_punct(p, '('));
        SR_TRY(sr_parse_float(p, &f));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_int(p, -40, 40, "str: length", &width));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_int(p, -1, 16, "str: precision", &prec));
        SR_TRY(sr_close_string(p, last));
        SR_TRY(sr_format_number(p, sb, f, width, prec, line, col));
    } else {
        return sr_fail_token(p, "a string (\"...\", concat or str)");
    }
    sr_leave(p);
    return 0;
}

int sr_parse_string(sr_parser *p, char *buf, size_t cap)
{
    sr_strbuf sb;
    sr_sb_init(&sb, buf, cap);
    return sr_parse_string_into(p, &sb, 1);
}

#else

int sr_parse_full_expression(sr_parser *p, sr_value *out)
{
    return sr_parse_expression(p, out);
}
#endif   /* SR_ENABLE_DIRECTIVES */

#else
typedef int sr_parse_expr_compiled_out;   /* ISO C: no empty translation unit */
#endif
