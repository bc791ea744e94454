/* parse_pattern.c - pattern pigments: checker, gradient, hexagon, brick,
 * their colour lists, color_map { }, and the modifiers scale, rotate,
 * translate, frequency, phase, brick_size, mortar; sky_sphere { }. */
#include "parse.h"
#include "pattern.h"
#include "util.h"

#if SR_ENABLE_PARSER && SR_ENABLE_PATTERNS

int sr_pattern_keyword(const sr_parser *p)
{
    if (sr_is_word(p, "checker")) return SR_PAT_CHECKER;
    if (sr_is_word(p, "gradient")) return SR_PAT_GRADIENT;
    if (sr_is_word(p, "hexagon")) return SR_PAT_HEXAGON;
    if (sr_is_word(p, "brick")) return SR_PAT_BRICK;
    return -1;
}

sr_pattern *sr_pattern_copy(sr_parser *p, const sr_pattern *src)
{
    sr_pattern *pt = (sr_pattern *)sr_arena_alloc(&p->ctx->arena, sizeof *pt);
    if (!pt) {
        sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
        return 0;
    }
    *pt = *src;
    return pt;
}

#if SR_FIXED
#define SR_PATTERN_RANGE_TEXT " (fixed point: a pattern scaled down by at most 1/256, moved by at most 16383)"
#else
#define SR_PATTERN_RANGE_TEXT ""
#endif

static int sr_pattern_range(sr_parser *p, int line, int col)
{
    return sr_fail_at(p, SR_ERR_RANGE, line, col, "pattern transform out of range", SR_PATTERN_RANGE_TEXT, "");
}

/* scale, rotate, translate: 1 if the current word was one (and applied) */
int sr_parse_pattern_transform(sr_parser *p, sr_pattern *pt)
{
    int line = p->tok.line, col = p->tok.col;
    sr_value v;
    if (sr_is_word(p, "translate")) {
        sr_vec3 t;
        sr_next(p);
        SR_TRY(sr_parse_vector(p, &t));
        if (sr_pattern_translate(pt, t) < 0)
            return sr_pattern_range(p, line, col);
        return 1;
    }
    if (sr_is_word(p, "rotate")) {
        sr_vec3 r;
        sr_next(p);
        SR_TRY(sr_parse_vector(p, &r));
        if (sr_pattern_rotate(pt, r) < 0)
            return sr_pattern_range(p, line, col);
        return 1;
    }
    if (sr_is_word(p, "scale")) {
        sr_vec3 s;
        sr_next(p);
        SR_TRY(sr_parse_expression(p, &v));
        if (v.kind == SR_V_FLOAT)
            s = sr_v3(v.v[0], v.v[0], v.v[0]);
        else if (v.kind == SR_V_VECTOR)
            s = sr_v3(v.v[0], v.v[1], v.v[2]);
        else
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "scale takes a number or a vector", "", "");
        if (s.x == 0 || s.y == 0 || s.z == 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "scale by zero", "", "");
        if (sr_pattern_scale(pt, s) < 0)
            return sr_pattern_range(p, line, col);
        return 1;
    }
    return 0;
}

/* An opaque colour for a pattern, after 'color' or in its place. */
static int sr_parse_pattern_colour(sr_parser *p, sr_rgb *out)
{
    sr_value c;
    int line = p->tok.line, col = p->tok.col;
    if (sr_is_word(p, "color") || sr_is_word(p, "colour"))
        sr_next(p);
    SR_TRY(sr_parse_colour(p, &c));
    if (c.v[3] != 0 || c.v[4] != 0)
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                          "transparent pigments (filter, transmit) are not supported", "", "");
    *out = sr_rgb3(c.v[0], c.v[1], c.v[2]);
    return 0;
}

/* Does a colour start here (a colour list goes on)? */
static int sr_colour_starts(const sr_parser *p)
{
    static const char *const words[] = { "color", "colour", "rgb", "rgbf", "rgbt", "rgbft",
                                         "red", "green", "blue" };
    size_t i;
    const sr_decl *d;
    if (sr_is_punct(p, '<'))
        return 1;
    if (p->tok.kind != SR_TOK_WORD)
        return 0;
    for (i = 0; i < sizeof words / sizeof words[0]; i++)
        if (sr_is_word(p, words[i]))
            return 1;
    if (sr_is_keyword(p->tok.text, p->tok.len))
        return 0;
    d = sr_lookup(p, p->tok.text, p->tok.len);
    if (d)
        return d->value.kind == SR_V_COLOUR;
    {
        sr_value v;
        return sr_lookup_builtin_colour(p, p->tok.text, p->tok.len, &v);
    }
}

/* A map entry while the map is read: kept in a temporary list. */
typedef struct sr_map_node {
    struct sr_map_node *next;
    sr_map_entry e;
} sr_map_node;

/* color_map { [v colour] ... } (the word is current) */
static int sr_parse_color_map(sr_parser *p, sr_pattern *pt)
{
    sr_map_node *head = 0, *tail = 0, *n;
    sr_map_entry *map;
    int count = 0, i;
    int line = p->tok.line, col = p->tok.col;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    if (p->tok.kind == SR_TOK_WORD) {
        /* color_map { M }: a declared map, shared */
        const sr_decl *d = sr_lookup(p, p->tok.text, p->tok.len);
        if (d && d->value.kind == SR_V_COLOR_MAP) {
            pt->map = d->value.pattern->map;
            pt->nmap = d->value.pattern->nmap;
            sr_next(p);
            if (!sr_is_punct(p, '}'))
                return sr_fail_token(p, "'}' after a declared color_map (entries cannot be added to it)");
            sr_next(p);
            sr_leave(p);
            return 0;
        }
    }
    while (!sr_is_punct(p, '}')) {
        int eline = p->tok.line, ecol = p->tok.col;
        if (!sr_is_punct(p, '['))
            return sr_fail_token(p, "'[' or '}' in a color_map");
        if (count >= SR_MAX_COLOR_MAP)
            return sr_fail(p, SR_ERR_LIMIT, "more than " SR_PARSE_STR(SR_MAX_COLOR_MAP) " color_map entries",
                           "", "");
        sr_next(p);
        SR_TRY(sr_enter(p));
        n = (sr_map_node *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n);
        if (!n)
            return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
        n->next = 0;
        SR_TRY(sr_parse_float(p, &n->e.value));
        sr_accept_punct(p, ',');
        if (!sr_colour_starts(p)) {
            /* POV-Ray's older form [v1 v2 colour1 colour2]: two entries */
            sr_map_node *n2 = (sr_map_node *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n2);
            if (!n2)
                return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
            if (p->tok.kind != SR_TOK_NUMBER && !sr_is_punct(p, '-') && !sr_is_punct(p, '('))
                return sr_fail_token(p, "a colour in a color_map entry");
            SR_TRY(sr_parse_float(p, &n2->e.value));
            sr_accept_punct(p, ',');
            /* POV-Ray wants the word color (colour) before each of them */
            if (!sr_is_word(p, "color") && !sr_is_word(p, "colour"))
                return sr_fail_token(p, "'color' in a color_map entry [v1 v2 color C1 color C2]");
            SR_TRY(sr_parse_pattern_colour(p, &n->e.colour));
            sr_accept_punct(p, ',');
            if (!sr_is_word(p, "color") && !sr_is_word(p, "colour"))
                return sr_fail_token(p, "'color' in a color_map entry [v1 v2 color C1 color C2]");
            SR_TRY(sr_parse_pattern_colour(p, &n2->e.colour));
            n->next = n2;
            n2->next = 0;
        } else {
            SR_TRY(sr_parse_pattern_colour(p, &n->e.colour));
        }
        if (!sr_is_punct(p, ']'))
            return sr_fail_token(p, "']' after a color_map entry");
        sr_next(p);
        sr_leave(p);
        for (; n; n = n->next) {
            if (count >= SR_MAX_COLOR_MAP)
                return sr_fail_at(p, SR_ERR_LIMIT, eline, ecol,
                                  "more than " SR_PARSE_STR(SR_MAX_COLOR_MAP) " color_map entries", "", "");
            if (tail && n->e.value < tail->e.value)
                return sr_fail_at(p, SR_ERR_RANGE, eline, ecol, "color_map values must not decrease", "", "");
            if (tail)
                tail->next = n;
            else
                head = n;
            tail = n;
            count++;
            if (n->next == 0)
                break;
        }
    }
    sr_next(p);
    sr_leave(p);
    if (!count)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "a color_map needs at least one entry", "", "");
    map = (sr_map_entry *)sr_arena_alloc(&p->ctx->arena, sizeof *map * (size_t)count);
    if (!map)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    for (i = 0, n = head; n; n = n->next)
        map[i++] = n->e;
    pt->map = map;
    pt->nmap = (uint16_t)count;
    return 0;
}

/* #declare M = color_map { ... } (the word is current): *v holds it */
int sr_parse_declared_color_map(sr_parser *p, sr_value *v)
{
    sr_pattern *holder = (sr_pattern *)sr_arena_alloc(&p->ctx->arena, sizeof *holder);
    if (!holder)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    sr_pattern_init(holder, SR_PAT_GRADIENT);
    SR_TRY(sr_parse_color_map(p, holder));
    v->kind = SR_V_COLOR_MAP;
    v->pattern = holder;
    return 0;
}

/* The pattern word is current: a new pattern with POV-Ray's defaults, its
 * arguments and its colour list. */
static int sr_parse_pattern_head(sr_parser *p, sr_pattern *pt, sr_pattern_kind kind)
{
    int line = p->tok.line, col = p->tok.col;
    int i, ncol = kind == SR_PAT_HEXAGON ? 3 : 2;
    sr_pattern_init(pt, kind);
    pt->line = line;
    pt->col = col;
    sr_next(p);
    if (kind == SR_PAT_GRADIENT) {
        SR_TRY(sr_parse_vector(p, &pt->gradient));
        if (!(sr_v3_len(pt->gradient) > 0))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "gradient vector must not be zero", "", "");
        pt->gradient = sr_v3_norm(pt->gradient);   /* POV-Ray: its length does not matter */
        return 0;
    }
    /* checker A, B / hexagon A, B, C / brick MORTAR, BRICK: any left out
     * keep their defaults */
    for (i = 0; i < ncol && sr_colour_starts(p); i++) {
        SR_TRY(sr_parse_pattern_colour(p, &pt->colour[i]));
        sr_accept_punct(p, ',');
    }
    return 0;
}

/* In a pigment { } block, at a pattern keyword: the pattern and what
 * follows it up to the block's '}' (not read). *out: the new pattern. */
int sr_parse_pattern_pigment(sr_parser *p, const sr_pattern **out)
{
    sr_pattern *pt = (sr_pattern *)sr_arena_alloc(&p->ctx->arena, sizeof *pt);
    int kind = sr_pattern_keyword(p);
    if (!pt)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    SR_TRY(sr_parse_pattern_head(p, pt, (sr_pattern_kind)kind));
    SR_TRY(sr_parse_pattern_modifiers(p, pt));
    *out = pt;
    return 0;
}

/* The modifiers of a pattern, up to the pigment's '}' (not read). */
int sr_parse_pattern_modifiers(sr_parser *p, sr_pattern *pt)
{
    while (!sr_is_punct(p, '}')) {
        int line = p->tok.line, col = p->tok.col;
        int r = sr_parse_pattern_transform(p, pt);
        SR_TRY(r);
        if (r)
            continue;
        if (sr_is_word(p, "color_map") || sr_is_word(p, "colour_map")) {
            if ((sr_pattern_kind)pt->kind != SR_PAT_GRADIENT)
                return sr_fail(p, SR_ERR_SYNTAX, "a color_map is for gradient (checker, hexagon and brick "
                               "take a list of colours)", "", "");
            SR_TRY(sr_parse_color_map(p, pt));
        } else if (sr_is_word(p, "frequency") || sr_is_word(p, "phase")) {
            int freq = sr_is_word(p, "frequency");
            sr_next(p);
            SR_TRY(sr_parse_float(p, freq ? &pt->frequency : &pt->phase));
            if ((sr_pattern_kind)pt->kind == SR_PAT_GRADIENT)
                pt->wave = 1;     /* discrete patterns ignore it, as in POV-Ray */
        } else if (sr_is_word(p, "brick_size") && (sr_pattern_kind)pt->kind == SR_PAT_BRICK) {
            sr_value v;
            sr_next(p);
            SR_TRY(sr_parse_expression(p, &v));
            if (v.kind == SR_V_FLOAT)
                pt->brick_size = sr_v3(v.v[0], v.v[0], v.v[0]);
            else if (v.kind == SR_V_VECTOR)
                pt->brick_size = sr_v3(v.v[0], v.v[1], v.v[2]);
            else
                return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "brick_size takes a vector", "", "");
            if (!(pt->brick_size.x > 0 && pt->brick_size.y > 0 && pt->brick_size.z > 0))
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "brick_size must be positive", "", "");
        } else if (sr_is_word(p, "mortar") && (sr_pattern_kind)pt->kind == SR_PAT_BRICK) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &pt->mortar));
            if (pt->mortar < 0)
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "mortar must not be negative", "", "");
        } else if (sr_colour_starts(p)) {
            return sr_fail(p, SR_ERR_SYNTAX, "a colour after the pattern's own list (checker takes 2, "
                           "hexagon 3, brick 2)", "", "");
        } else {
            if (p->tok.kind != SR_TOK_WORD)
                return sr_fail_token(p, "a pattern modifier or '}'");
            SR_TRY(sr_fail_keyword(p, "' in a pattern pigment", "' in a pattern pigment"));
            return sr_fail_token(p, "a pattern modifier or '}'");
        }
    }
    return 0;
}

/* Fold the pattern for the render; its line:col if out of range. */
int sr_pattern_ready(sr_parser *p, const sr_pattern *pt)
{
    if (sr_pattern_finish((sr_pattern *)(uintptr_t)pt) < 0)
        return sr_fail_at(p, SR_ERR_RANGE, pt->line, pt->col,
                          "pattern out of range after its transforms", SR_PATTERN_RANGE_TEXT, "");
    return 0;
}

/* sky_sphere { pigment { ... } scale/rotate } (the word is current) */
int sr_parse_sky_sphere(sr_parser *p)
{
    sr_real pig[5] = { 0, 0, 0, 0, 0 };
    const sr_pattern *pat = 0;
    sr_pattern *own = 0;
    int have = 0;
    int line = p->tok.line, col = p->tok.col;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    while (!sr_is_punct(p, '}')) {
        int r;
        if (sr_is_word(p, "pigment")) {
            if (have)
                return sr_fail(p, SR_ERR_UNSUPPORTED, "only one pigment in a sky_sphere is supported", "", "");
            sr_next(p);
            SR_TRY(sr_parse_pigment_block(p, pig, &pat));
            if (pig[3] != 0 || pig[4] != 0)
                return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                                  "transparent pigments (filter, transmit) are not supported", "", "");
            if (!pat) {
                /* a plain colour: a one-entry map */
                sr_map_entry *e = (sr_map_entry *)sr_arena_alloc(&p->ctx->arena, sizeof *e);
                own = (sr_pattern *)sr_arena_alloc(&p->ctx->arena, sizeof *own);
                if (!e || !own)
                    return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
                sr_pattern_init(own, SR_PAT_GRADIENT);
                own->gradient = sr_v3(0, SR_R(1), 0);
                e->value = 0;
                e->colour = sr_rgb3(pig[0], pig[1], pig[2]);
                own->map = e;
                own->nmap = 1;
                own->line = line;
                own->col = col;
            } else {
                own = sr_pattern_copy(p, pat);
                if (!own)
                    return -1;
            }
            have = 1;
            continue;
        }
        if (!own)
            return sr_fail_token(p, "pigment { } first in a sky_sphere");
        if (sr_is_word(p, "translate"))
            return sr_fail(p, SR_ERR_UNSUPPORTED, "translate in a sky_sphere is not supported (only scale "
                           "and rotate turn its directions)", "", "");
        r = sr_parse_pattern_transform(p, own);
        SR_TRY(r);
        if (!r) {
            if (p->tok.kind != SR_TOK_WORD)
                return sr_fail_token(p, "pigment, scale, rotate or '}' in a sky_sphere");
            SR_TRY(sr_fail_keyword(p, "' in a sky_sphere", "' in a sky_sphere"));
            return sr_fail_token(p, "pigment, scale, rotate or '}' in a sky_sphere");
        }
    }
    sr_next(p);
    sr_leave(p);
    if (!own)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "a sky_sphere needs a pigment", "", "");
    SR_TRY(sr_pattern_ready(p, own));
    p->ctx->sky = own;
    return 0;
}

#else
typedef int sr_parse_pattern_compiled_out;   /* ISO C: no empty translation unit */
#endif
