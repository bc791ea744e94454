/* parse_flow.c - POV-Ray's control directives, applied as tokens stream by.
 *
 *   #if (C) ... [#elseif (C) ...]* [#else ...] #end     #ifdef (Name)  #ifndef (Name)
 *   #while (C) ... #end         #for (Name, Start, End [, Step]) ... #end
 *   #switch (V) #case (A) ... [#break] #range (Lo, Hi) ... #else ... #end
 *   #undef Name   #debug "..."   #warning "..."   #error "..."
 *   #macro Name(P1, ..., Pn) ... #end      and its calls Name(A1, ..., An)
 *
 * As in POV-Ray these work at the token level: sr_next() handles them
 * wherever they appear (between statements or inside an object) and hands
 * the parser only the tokens that remain. A loop is a jump of the lexer
 * back to a saved position (the scene text is in memory), so loops cost no
 * memory per iteration. Skipped text is scanned for nested directives only.
 *
 * Work is bounded: every token read, kept or skipped, counts toward
 * SR_MAX_PARSE_TOKENS and every loop pass toward SR_MAX_LOOP_PASSES, each a
 * clear error at the loop's #while / #for when it is exceeded; the frames
 * of open directives are a fixed table (SR_MAX_FLOW_DEPTH).
 *
 * Numbers: conditions are true when |C| > EPSILON (POV-Ray's 1e-10, which
 * in fixed point is 0). A #for counter is Start + k * Step, not a running
 * sum, and ends past End + |Step| / 1024: POV-Ray adds Step in double
 * precision and stops past End + 1e-10; the tolerance keeps the pass count
 * of a loop such as #for (I, 0, 1, 0.1) the same in single-precision float
 * and in Q16.16 as in POV-Ray (11 passes).
 */
#include "parse.h"
#include "util.h"
#include "warn.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

#if SR_ENABLE_DIRECTIVES

#define SR_FLOW_EPSILON SR_R(1.0e-10)

typedef enum sr_dir {
    SR_D_NONE, SR_D_IF, SR_D_IFDEF, SR_D_IFNDEF, SR_D_ELSE, SR_D_ELSEIF, SR_D_END,
    SR_D_WHILE, SR_D_FOR, SR_D_SWITCH, SR_D_CASE, SR_D_RANGE, SR_D_BREAK,
    SR_D_UNDEF, SR_D_DEBUG, SR_D_WARNING, SR_D_ERROR, SR_D_MACRO
} sr_dir;

static sr_dir sr_dir_of(const sr_token *t)
{
    static const struct {
        const char *name;
        unsigned char kind;
    } table[] = {
        { "if", SR_D_IF }, { "ifdef", SR_D_IFDEF }, { "ifndef", SR_D_IFNDEF },
        { "else", SR_D_ELSE }, { "elseif", SR_D_ELSEIF }, { "end", SR_D_END },
        { "while", SR_D_WHILE }, { "for", SR_D_FOR }, { "switch", SR_D_SWITCH },
        { "case", SR_D_CASE }, { "range", SR_D_RANGE }, { "break", SR_D_BREAK },
        { "undef", SR_D_UNDEF }, { "debug", SR_D_DEBUG }, { "warning", SR_D_WARNING },
        { "error", SR_D_ERROR }, { "macro", SR_D_MACRO },
    };
    size_t i;
    if (t->kind != SR_TOK_DIRECTIVE)
        return SR_D_NONE;
    for (i = 0; i < sizeof table / sizeof table[0]; i++)
        if (sr_streq_n(t->text, t->len, table[i].name))
            return (sr_dir)table[i].kind;
    return SR_D_NONE;
}

/* Directives that open a block closed by #end (counted while skipping). */
static int sr_dir_opens(sr_dir d)
{
    return d == SR_D_IF || d == SR_D_IFDEF || d == SR_D_IFNDEF || d == SR_D_WHILE ||
           d == SR_D_FOR || d == SR_D_SWITCH || d == SR_D_MACRO;
}

/* After an error: the parse sees the end of the file and stops. */
static void sr_flow_halt(sr_parser *p)
{
    p->lx.pos = p->lx.len;
    p->tok.kind = SR_TOK_EOF;
    p->tok.len = 0;
}

static int sr_flow_fail(sr_parser *p, sr_status st, int line, int col, const char *a, const char *b,
                        const char *c)
{
    sr_fail_at(p, st, line, col, a, b, c);
    sr_flow_halt(p);
    return -1;
}

/* Every token read counts, kept or skipped. */
static int sr_flow_count_token(sr_parser *p)
{
    if (++p->flow_tokens <= SR_MAX_PARSE_TOKENS)
        return 0;
    return sr_flow_fail(p, SR_ERR_LIMIT, p->tok.line, p->tok.col,
                        "the scene takes more than " SR_PARSE_STR(SR_MAX_PARSE_TOKENS)
                        " tokens to read (SR_MAX_PARSE_TOKENS): a loop that does not end?", "", "");
}

static const char *sr_dir_name(sr_dir d)
{
    switch (d) {
    case SR_D_IF: return "#if";
    case SR_D_IFDEF: return "#ifdef";
    case SR_D_IFNDEF: return "#ifndef";
    case SR_D_WHILE: return "#while";
    case SR_D_FOR: return "#for";
    case SR_D_SWITCH: return "#switch";
    case SR_D_MACRO: return "#macro";
    case SR_D_ELSE: return "#else";
    case SR_D_ELSEIF: return "#elseif";
    case SR_D_CASE: return "#case";
    case SR_D_RANGE: return "#range";
    case SR_D_BREAK: return "#break";
    case SR_D_END: return "#end";
    case SR_D_UNDEF: return "#undef";
    case SR_D_DEBUG: return "#debug";
    case SR_D_WARNING: return "#warning";
    case SR_D_ERROR: return "#error";
    case SR_D_NONE: break;
    }
    return "#";
}

/* Skip raw tokens past `ends` unmatched #end directives, or (ends == 1
 * and stop set) to the first directive of `stop` at this level: #else,
 * #elseif, #case, #range. Returns the directive that stopped it (the lexer
 * stands just after it), or SR_D_NONE after an error. `what` names the
 * block for the error at the end of the file. */
#define SR_STOP_ELSE 1u
#define SR_STOP_CASE 2u
static sr_dir sr_flow_skip(sr_parser *p, int ends, unsigned stop, const char *what, int line, int col)
{
    int depth = 0;
    for (;;) {
        sr_dir d;
        sr_lex_next(&p->lx, &p->tok);
        if (sr_flow_count_token(p) < 0)
            return SR_D_NONE;
        if (p->tok.kind == SR_TOK_EOF) {
            sr_flow_fail(p, SR_ERR_SYNTAX, line, col, what, " has no matching #end", "");
            return SR_D_NONE;
        }
        if (p->tok.kind == SR_TOK_ERROR && p->lx.pos >= p->lx.len) {
            sr_fail_lex(p);               /* an unterminated comment runs to the end */
            sr_flow_halt(p);
            return SR_D_NONE;
        }
        d = sr_dir_of(&p->tok);
        if (d == SR_D_NONE)
            continue;
        if (sr_dir_opens(d)) {
            depth++;
        } else if (d == SR_D_END) {
            if (depth > 0)
                depth--;
            else if (--ends == 0)
                return d;
        } else if (depth == 0 && ends == 1 &&
                   (((stop & SR_STOP_ELSE) && (d == SR_D_ELSE || d == SR_D_ELSEIF)) ||
                    ((stop & SR_STOP_CASE) && (d == SR_D_CASE || d == SR_D_RANGE || d == SR_D_ELSE)))) {
            return d;
        }
    }
}

/* '(' ... ')' of a directive: the lexer is left just after the ')', so the
 * tokens after it are read (or skipped) from there. */
static int sr_flow_open(sr_parser *p, const char *dir)
{
    char what[48];
    sr_strbuf sb;
    sr_next(p);
    if (sr_is_punct(p, '(')) {
        sr_next(p);
        return 0;
    }
    sr_sb_init(&sb, what, sizeof what);
    sr_sb_puts(&sb, "'(' after ");
    sr_sb_puts(&sb, dir);
    return sr_fail_token(p, what);
}

static int sr_flow_close(sr_parser *p)
{
    if (!sr_is_punct(p, ')'))
        return sr_fail_token(p, "')'");
    return 0;                    /* not sr_next: the lexer stands after ')' */
}

static int sr_flow_float(sr_parser *p, sr_real *out)
{
    sr_value v;
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_parse_full_expression(p, &v));
    if (v.kind != SR_V_FLOAT)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "expected a number, found a vector or colour", "", "");
    *out = v.v[0];
    return 0;
}

/* (C) */
static int sr_flow_cond(sr_parser *p, const char *dir, sr_real *v)
{
    SR_TRY(sr_flow_open(p, dir));
    SR_TRY(sr_flow_float(p, v));
    return sr_flow_close(p);
}

static int sr_flow_true(sr_real v)
{
    return sr_abs(v) > SR_FLOW_EPSILON;
}

/* (Name): is it declared? */
static int sr_flow_ifdef(sr_parser *p, int *defined)
{
    p->name_next = 1;
    SR_TRY(sr_flow_open(p, "#ifdef"));
    if (p->tok.kind != SR_TOK_WORD)
        return sr_fail_token(p, "an identifier");
    *defined = sr_lookup(p, p->tok.text, p->tok.len) != 0;
    sr_next(p);
    return sr_flow_close(p);
}

static int sr_flow_push(sr_parser *p, int kind, int line, int col, sr_flow_frame **out)
{
    sr_flow_frame *f;
    if (!p->flow) {              /* parse-time memory, released with the parser */
        p->flow = (sr_flow_frame *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *p->flow * SR_MAX_FLOW_DEPTH);
        if (!p->flow)
            return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
    }
    if (p->nflow >= SR_MAX_FLOW_DEPTH)
        return sr_fail_at(p, SR_ERR_LIMIT, line, col, "directives nested too deeply (more than "
                          SR_PARSE_STR(SR_MAX_FLOW_DEPTH) ")", "", "");
    f = &p->flow[p->nflow++];
    sr_memzero(f, sizeof *f);
    f->kind = (unsigned char)kind;
    f->line = line;
    f->col = col;
    *out = f;
    return 0;
}

/* A loop goes round once more: bounded. */
static int sr_flow_pass(sr_parser *p, const sr_flow_frame *f)
{
    if (++p->flow_passes <= SR_MAX_LOOP_PASSES)
        return 0;
    return sr_fail_at(p, SR_ERR_LIMIT, f->line, f->col, f->kind == SR_FLOW_WHILE ? "#while" : "#for",
                      ": loops ran more than " SR_PARSE_STR(SR_MAX_LOOP_PASSES)
                      " times in this scene (SR_MAX_LOOP_PASSES): a loop that does not end?", "");
}

/* #if / #elseif chains: run the first true branch, else the #else. */
static int sr_flow_if(sr_parser *p, int taken, int line, int col)
{
    sr_flow_frame *f;
    while (!taken) {
        sr_dir d = sr_flow_skip(p, 1, SR_STOP_ELSE, "#if", line, col);
        if (d == SR_D_NONE)
            return -1;
        if (d == SR_D_END)
            return 0;            /* no branch taken: nothing stays open */
        if (d == SR_D_ELSE)
            break;
        {
            sr_real v;
            SR_TRY(sr_flow_cond(p, "#elseif", &v));
            taken = sr_flow_true(v);
        }
    }
    return sr_flow_push(p, SR_FLOW_IF, line, col, &f);
}

/* #for (Name, Start, End [, Step]) */
static int sr_flow_for(sr_parser *p, int line, int col)
{
    char name[SR_MAX_IDENT + 1];
    const char *ntext;
    size_t nlen;
    sr_real start, end, step = SR_R(1);
    sr_decl *d;
    sr_flow_frame *f;
    sr_strbuf sb;
    p->name_next = 1;
    SR_TRY(sr_flow_open(p, "#for"));
    if (p->tok.kind != SR_TOK_WORD || sr_is_keyword(p->tok.text, p->tok.len))
        return sr_fail_token(p, "the loop variable's name after #for (");
    if (p->tok.len > SR_MAX_IDENT)
        return sr_fail(p, SR_ERR_LIMIT, "identifier longer than " SR_PARSE_STR(SR_MAX_IDENT) " characters", "", "");
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, p->tok.text, p->tok.len);
    ntext = p->tok.text;
    nlen = p->tok.len;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, ','));
    SR_TRY(sr_flow_float(p, &start));
    SR_TRY(sr_expect_punct(p, ','));
    SR_TRY(sr_flow_float(p, &end));
    if (sr_is_punct(p, ',')) {
        sr_next(p);
        SR_TRY(sr_flow_float(p, &step));
    }
    SR_TRY(sr_flow_close(p));
    if (step == 0)
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "#for: the step must not be 0", "", "");
    {
        const sr_decl *old = sr_lookup(p, ntext, nlen);
        sr_value v;
        if (old && old->macro)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "#for: '", name, "' names a #macro");
        sr_memzero(&v, sizeof v);
        v.kind = SR_V_FLOAT;
        v.v[0] = start;
        d = sr_decl_define_local(p, ntext, nlen, name, &v);
    }
    if (!d)
        return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
    if (step > 0 ? start > end + sr_abs(step) / 1024 : start < end - sr_abs(step) / 1024) {
        sr_dir e = sr_flow_skip(p, 1, 0, "#for", line, col);
        return e == SR_D_NONE ? -1 : 0;
    }
    SR_TRY(sr_flow_push(p, SR_FLOW_FOR, line, col, &f));
    f->back = p->lx;
    f->var = d;
    f->start = start;
    f->end = end;
    f->step = step;
    f->current = start;
    f->k = 0;
    return 0;
}

/* #case (A) or #range (Lo, Hi) against the #switch value */
static int sr_flow_case(sr_parser *p, sr_dir d, sr_real value, int *match)
{
    sr_real a, b;
    SR_TRY(sr_flow_open(p, d == SR_D_CASE ? "#case" : "#range"));
    SR_TRY(sr_flow_float(p, &a));
    if (d == SR_D_RANGE) {
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_flow_float(p, &b));
        *match = value >= a && value <= b;
    } else {
        *match = sr_abs(value - a) < SR_FLOW_EPSILON || value == a;
    }
    return sr_flow_close(p);
}

/* #switch: find the first clause that matches (or #else) and run it. */
static int sr_flow_switch(sr_parser *p, int line, int col)
{
    sr_real value;
    sr_flow_frame *f;
    sr_dir d;
    SR_TRY(sr_flow_cond(p, "#switch", &value));
    sr_lex_next(&p->lx, &p->tok);
    SR_TRY(sr_flow_count_token(p));
    d = sr_dir_of(&p->tok);
    if (d != SR_D_CASE && d != SR_D_RANGE)
        return sr_fail_at(p, SR_ERR_SYNTAX, p->tok.line, p->tok.col, "#switch not followed by #case or #range",
                          "", "");
    for (;;) {
        int match = 1;
        if (d != SR_D_ELSE)
            SR_TRY(sr_flow_case(p, d, value, &match));
        if (match)
            break;
        d = sr_flow_skip(p, 1, SR_STOP_CASE, "#switch", line, col);
        if (d == SR_D_NONE)
            return -1;
        if (d == SR_D_END)
            return 0;
    }
    SR_TRY(sr_flow_push(p, SR_FLOW_SWITCH, line, col, &f));
    f->start = value;
    return 0;
}

/* Directives opened in the file being read (frames at or above this
 * index); an included file cannot close its parent's. */
static int sr_flow_base(const sr_parser *p)
{
    int base = p->ninc ? p->inc[p->ninc - 1].nflow : 0, i;
    for (i = p->nflow - 1; i >= base; i--)
        if (p->flow[i].kind == SR_FLOW_MACRO)
            return i + 1;        /* a macro's body closes only its own */
    return base;
}

/* The macro's #end: its locals go, the caller goes on after its ')'. */
static void sr_flow_return(sr_parser *p, sr_flow_frame *f)
{
    sr_decl_drop_locals(p);
    p->locals = f->locals;
    p->scope--;
    p->lx = f->back;
    p->file = f->file;
    p->ctx->file = f->file;
    p->nflow--;
}

/* #end of the innermost open directive */
static int sr_flow_end(sr_parser *p, int line, int col)
{
    sr_flow_frame *f;
    if (p->nflow > 0 && p->flow[p->nflow - 1].kind == SR_FLOW_MACRO) {
        sr_flow_return(p, &p->flow[p->nflow - 1]);
        return 0;
    }
    if (p->nflow <= sr_flow_base(p))
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "#end without #if, #while, #for or #switch", "", "");
    f = &p->flow[p->nflow - 1];
    if (f->kind == SR_FLOW_WHILE) {
        sr_lexer after = p->lx;
        sr_real v;
        SR_TRY(sr_flow_pass(p, f));
        p->lx = f->back;
        SR_TRY(sr_flow_cond(p, "#while", &v));
        if (sr_flow_true(v))
            return 0;
        p->lx = after;          /* done: carry on after this #end */
    } else if (f->kind == SR_FLOW_FOR) {
        sr_value *var = &f->var->value;
        sr_real next;
        SR_TRY(sr_flow_pass(p, f));
        if (var->kind != SR_V_FLOAT)
            return sr_fail_at(p, SR_ERR_SYNTAX, f->line, f->col,
                              "#for: the loop variable must stay a number during the loop", "", "");
        /* the counter as Start + k * Step while the body leaves it alone */
        if (var->v[0] == f->current && f->k < SR_MAX_LOOP_PASSES) {
            f->k++;
            if (sr_parse_arith('*', f->step, sr_from_int(f->k), &next) < 0 ||
                sr_parse_arith('+', f->start, next, &next) < 0)
                return sr_fail_at(p, SR_ERR_RANGE, f->line, f->col, "#for: the loop variable leaves the range",
                                  SR_PARSE_RANGE_TEXT, "");
        } else if (sr_parse_arith('+', var->v[0], f->step, &next) < 0) {
            return sr_fail_at(p, SR_ERR_RANGE, f->line, f->col, "#for: the loop variable leaves the range",
                              SR_PARSE_RANGE_TEXT, "");
        }
        var->v[0] = next;
        f->current = next;
        if (f->step > 0 ? next <= f->end + f->step / 1024 : next >= f->end + f->step / 1024) {
            p->lx = f->back;
            return 0;
        }
    }
    p->nflow--;
    return 0;
}

/* #break: leave the innermost #switch, #while or #for. */
static int sr_flow_break(sr_parser *p, int line, int col)
{
    int n = p->nflow, base = sr_flow_base(p);
    while (n > base && p->flow[n - 1].kind == SR_FLOW_IF)
        n--;
    if (n == base)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "#break outside #switch, #while or #for", "", "");
    if (sr_flow_skip(p, p->nflow - n + 1, 0, "#break's block", line, col) == SR_D_NONE)
        return -1;
    p->nflow = n - 1;
    return 0;
}

/* A string for #debug / #warning / #error: "..." (concat and str are the
 * expression layer's, parse_expr.c). */
static int sr_flow_message(sr_parser *p, sr_dir d, int line, int col)
{
    char text[sizeof p->err->msg];
    sr_next(p);
    SR_TRY(sr_parse_string(p, text, sizeof text));
    if (d == SR_D_ERROR)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "parse halted by #error: ", text, "");
    sr_warn(p->ctx, line, col, "%s%s", d == SR_D_DEBUG ? "#debug: " : "", text);
    return 0;
}

static int sr_flow_undef(sr_parser *p)
{
    int line = p->tok.line, col = p->tok.col;
    p->name_next = 1;
    sr_next(p);
    if (p->tok.kind != SR_TOK_WORD)
        return sr_fail_token(p, "an identifier after #undef");
    if (!sr_decl_undef(p, p->tok.text, p->tok.len))
        sr_warn(p->ctx, line, col, "attempt to #undef an unknown identifier");
    return 0;
}

/* #macro NAME(P1, ..., Pn) BODY #end: remembered, the body skipped. */
static int sr_flow_macro(sr_parser *p, int line, int col)
{
    char name[SR_MAX_IDENT + 1];
    sr_strbuf sb;
    sr_macro *m;
    sr_decl *d;
    const char *ntext;
    size_t nlen;
    if (p->scope > 0)
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "a #macro inside a macro's body is not supported",
                          "", "");
    p->name_next = 1;
    sr_next(p);
    if (p->tok.kind != SR_TOK_WORD || sr_is_keyword(p->tok.text, p->tok.len))
        return sr_fail_token(p, "the macro's name after #macro");
    if (p->tok.len > SR_MAX_IDENT)
        return sr_fail(p, SR_ERR_LIMIT, "identifier longer than " SR_PARSE_STR(SR_MAX_IDENT) " characters", "", "");
    ntext = p->tok.text;
    nlen = p->tok.len;
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, ntext, nlen);
    m = (sr_macro *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *m);   /* parse-time only */
    if (!m)
        return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
    sr_memzero(m, sizeof *m);
    SR_TRY(sr_flow_open(p, "the macro's name"));
    while (!sr_is_punct(p, ')')) {
        if (m->nparams && !sr_is_punct(p, ','))
            return sr_fail_token(p, "',' or ')' in the macro's parameters");
        if (m->nparams)
            sr_next(p);
        if (p->tok.kind != SR_TOK_WORD || sr_is_keyword(p->tok.text, p->tok.len) || p->tok.len > SR_MAX_IDENT)
            return sr_fail_token(p, "a parameter name");
        if (m->nparams == SR_MAX_MACRO_PARAMS)
            return sr_fail(p, SR_ERR_LIMIT, "more than " SR_PARSE_STR(SR_MAX_MACRO_PARAMS) " macro parameters",
                           "", "");
        m->param[m->nparams] = p->tok.text;
        m->param_len[m->nparams++] = (unsigned char)p->tok.len;
        sr_next(p);
    }
    m->body = p->lx;             /* just after ')' */
    m->file = p->file;
    {
        sr_value none;
        sr_memzero(&none, sizeof none);
        none.kind = SR_V_FLOAT;
        d = sr_decl_define(p, ntext, nlen, name, &none);
    }
    if (!d)
        return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
    d->macro = m;
    return sr_flow_skip(p, 1, 0, "#macro", line, col) == SR_D_NONE ? -1 : 0;
}

/* NAME(A1, ..., An): the arguments become the call's locals, the tokens of
 * the body come next, and its #end brings the caller back after ')'. */
static int sr_flow_call(sr_parser *p, const sr_decl *md)
{
    const sr_macro *m = md->macro;
    sr_decl *args[SR_MAX_MACRO_PARAMS];
    sr_flow_frame *f;
    int line = p->tok.line, col = p->tok.col, i;
    SR_TRY(sr_flow_open(p, "a macro's name"));
    for (i = 0; i < m->nparams; i++) {
        if (sr_is_punct(p, ')'))
            break;
        if (i)
            SR_TRY(sr_expect_punct(p, ','));
        p->scope++;              /* the argument is read in the caller's scope, stored for the call's */
        args[i] = sr_decl_new(p, m->param[i], m->param_len[i]);
        p->scope--;
        if (!args[i])
            return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
        {
            sr_value v;
            SR_TRY(sr_parse_full_expression(p, &v));
            if (sr_decl_set(p, args[i], &v) < 0)
                return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
        }
    }
    if (i != m->nparams || !sr_is_punct(p, ')'))
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "macro '", md->name,
                          i != m->nparams ? "' called with too few arguments" : "' called with too many arguments");
    SR_TRY(sr_flow_push(p, SR_FLOW_MACRO, line, col, &f));
    f->back = p->lx;             /* just after the call's ')' */
    f->file = p->file;
    f->locals = p->locals;
    p->locals = 0;
    p->scope++;
    for (i = 0; i < m->nparams; i++)
        sr_decl_link_local(p, args[i]);
    p->lx = m->body;
    p->file = m->file;
    p->ctx->file = m->file;
    return 0;
}

static int sr_flow_directive(sr_parser *p, sr_dir d)
{
    int line = p->tok.line, col = p->tok.col;
    sr_flow_frame *top = p->nflow > sr_flow_base(p) ? &p->flow[p->nflow - 1] : 0;
    switch (d) {
    case SR_D_IF: {
        sr_real v;
        SR_TRY(sr_flow_cond(p, "#if", &v));
        return sr_flow_if(p, sr_flow_true(v), line, col);
    }
    case SR_D_IFDEF:
    case SR_D_IFNDEF: {
        int defined = 0;
        SR_TRY(sr_flow_ifdef(p, &defined));
        return sr_flow_if(p, d == SR_D_IFDEF ? defined : !defined, line, col);
    }
    case SR_D_ELSE:
    case SR_D_ELSEIF:
        if (top && top->kind == SR_FLOW_SWITCH && d == SR_D_ELSE)
            return 0;            /* POV-Ray: a running #case falls into #else */
        if (!top || top->kind != SR_FLOW_IF)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, sr_dir_name(d), " without #if", "");
        /* the branch that ran ends here: skip the rest of the chain */
        if (sr_flow_skip(p, 1, 0, "#if", top->line, top->col) == SR_D_NONE)
            return -1;
        p->nflow--;
        return 0;
    case SR_D_END:
        return sr_flow_end(p, line, col);
    case SR_D_WHILE: {
        sr_real v;
        sr_flow_frame *f;
        sr_lexer back = p->lx;
        SR_TRY(sr_flow_cond(p, "#while", &v));
        if (!sr_flow_true(v))
            return sr_flow_skip(p, 1, 0, "#while", line, col) == SR_D_NONE ? -1 : 0;
        SR_TRY(sr_flow_push(p, SR_FLOW_WHILE, line, col, &f));
        f->back = back;
        return 0;
    }
    case SR_D_FOR:
        return sr_flow_for(p, line, col);
    case SR_D_SWITCH:
        return sr_flow_switch(p, line, col);
    case SR_D_CASE:
    case SR_D_RANGE: {
        int match;
        if (!top || top->kind != SR_FLOW_SWITCH)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, sr_dir_name(d), " without #switch", "");
        return sr_flow_case(p, d, top->start, &match);   /* a running case falls through */
    }
    case SR_D_BREAK:
        return sr_flow_break(p, line, col);
    case SR_D_UNDEF:
        return sr_flow_undef(p);
    case SR_D_DEBUG:
    case SR_D_WARNING:
    case SR_D_ERROR:
        return sr_flow_message(p, d, line, col);
    case SR_D_MACRO:
        return sr_flow_macro(p, line, col);
    case SR_D_NONE:
        break;
    }
    return 0;
}

void sr_next(sr_parser *p)
{
    for (;;) {
        sr_dir d;
        sr_lex_next(&p->lx, &p->tok);
        if (sr_flow_count_token(p) < 0)
            return;
        if (p->tok.kind == SR_TOK_EOF && !p->failed &&
            p->nflow > (p->ninc ? p->inc[p->ninc - 1].nflow : 0)) {
            /* a directive must end in the file where it began (POV-Ray) */
            const sr_flow_frame *f = &p->flow[p->nflow - 1];
            sr_flow_fail(p, SR_ERR_SYNTAX, f->line, f->col,
                         f->kind == SR_FLOW_WHILE ? "#while" : f->kind == SR_FLOW_FOR ? "#for" :
                         f->kind == SR_FLOW_SWITCH ? "#switch" : "#if", " has no matching #end", "");
            return;
        }
        if (p->tok.kind == SR_TOK_EOF && !p->failed && sr_include_pop(p))
            continue;            /* the end of an included file: its parent goes on */
        if (p->tok.kind == SR_TOK_WORD) {
            const sr_decl *md;
            int name = p->name_next;
            p->name_next = 0;
            if (name || p->failed || !(md = sr_lookup(p, p->tok.text, p->tok.len)) || !md->macro)
                return;
            if (p->flow_busy) {
                sr_flow_fail(p, SR_ERR_UNSUPPORTED, p->tok.line, p->tok.col, "a macro call inside a directive's "
                             "parameters or another call's arguments is not supported", "", "");
                return;
            }
            p->flow_busy = 1;
            if (sr_flow_call(p, md) < 0 || p->failed) {
                p->flow_busy = 0;
                sr_flow_halt(p);
                return;
            }
            p->flow_busy = 0;
            continue;
        }
        d = sr_dir_of(&p->tok);
        if (d == SR_D_NONE)
            return;              /* #declare, #include, #version: the statement layer's */
        if (p->failed) {
            sr_flow_halt(p);
            return;
        }
        if (p->flow_busy) {      /* inside a directive's own expression */
            sr_flow_fail(p, SR_ERR_SYNTAX, p->tok.line, p->tok.col, sr_dir_name(d),
                         " inside another directive's expression", "");
            return;
        }
        p->flow_busy = 1;
        if (sr_flow_directive(p, d) < 0 || p->failed) {
            p->flow_busy = 0;
            sr_flow_halt(p);
            return;
        }
        p->flow_busy = 0;
    }
}

#else   /* !SR_ENABLE_DIRECTIVES: the directives are refused where they stand */

void sr_next(sr_parser *p)
{
    do
        sr_lex_next(&p->lx, &p->tok);
    while (p->tok.kind == SR_TOK_EOF && !p->failed && sr_include_pop(p));
}

#endif

int sr_include_pop(sr_parser *p)
{
    sr_include_frame *f;
    if (p->ninc == 0)
        return 0;
    f = &p->inc[--p->ninc];
    p->lx = f->lx;
    p->file = f->file;
    p->ctx->file = f->file;
    return 1;
}

#else
typedef int sr_parse_flow_compiled_out;   /* ISO C: no empty translation unit */
#endif
