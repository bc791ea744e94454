/* parse_pattern.c - pattern pigments: checker, gradient, hexagon, brick,
 * their colour lists, color_map { }, and the modifiers scale, rotate,
 * translate, frequency, phase, brick_size, mortar; sky_sphere { }. */
#include "parse.h"
#include "pattern.h"
#include "util.h"
#include "warn.h"

#if SR_ENABLE_PARSER && SR_ENABLE_PATTERNS

int sr_pattern_keyword(const sr_parser *p)
{
    if (sr_is_word(p, "checker")) return SR_PAT_CHECKER;
    if (sr_is_word(p, "gradient")) return SR_PAT_GRADIENT;
    if (sr_is_word(p, "hexagon")) return SR_PAT_HEXAGON;
    if (sr_is_word(p, "brick")) return SR_PAT_BRICK;
#if SR_ENABLE_NOISE
    if (sr_is_word(p, "bozo")) return SR_PAT_BOZO;
    if (sr_is_word(p, "spotted")) return SR_PAT_SPOTTED;
    if (sr_is_word(p, "granite")) return SR_PAT_GRANITE;
    if (sr_is_word(p, "marble")) return SR_PAT_MARBLE;
    if (sr_is_word(p, "wood")) return SR_PAT_WOOD;
    if (sr_is_word(p, "agate")) return SR_PAT_AGATE;
    if (sr_is_word(p, "leopard")) return SR_PAT_LEOPARD;
    if (sr_is_word(p, "onion")) return SR_PAT_ONION;
#endif
    return -1;
}

#if SR_ENABLE_NOISE
/* The scene's noise hash, built in the caller's block at the first noise
 * pattern (8 KB; a scene without one never pays for it). */
static int sr_noise_hash(sr_parser *p, const uint16_t **out)
{
    if (!p->noise_hash) {
        uint16_t *h = (uint16_t *)sr_arena_alloc(&p->ctx->arena, sizeof *h * SR_NOISE_HASH_SIZE);
        if (!h)
            return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
        sr_noise_hash_build(h);
        p->noise_hash = h;
    }
    *out = p->noise_hash;
    return 0;
}
#endif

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
#if SR_ENABLE_NOISE
    if (SR_PAT_IS_NOISE(kind))
        return sr_noise_hash(p, &pt->u.noise.hash);   /* no colour list: a color_map */
#endif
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

#if SR_ENABLE_NOISE
static int sr_noise_only(sr_parser *p, const sr_pattern *pt, int line, int col)
{
    if (SR_PAT_IS_NOISE(pt->kind))
        return 0;
    return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "turbulence, octaves, omega, lambda, noise_generator "
                      "and the wave types are supported on the noise patterns only (bozo, spotted, granite, "
                      "marble, wood, agate, leopard, onion)", "", "");
}

/* turbulence, octaves, omega, lambda, noise_generator, agate_turb and the
 * wave types: 1 if the current word was one */
static int sr_parse_noise_modifier(sr_parser *p, sr_pattern *pt)
{
    static const char *const waves[] = { "ramp_wave", "triangle_wave", "sine_wave", "scallop_wave",
                                         "cubic_wave" };
    sr_noise_params *np = &pt->u.noise;
    int line = p->tok.line, col = p->tok.col, i;
    for (i = 0; i < (int)(sizeof waves / sizeof waves[0]); i++)
        if (sr_is_word(p, waves[i])) {
            SR_TRY(sr_noise_only(p, pt, line, col));
            np->wave_type = (uint8_t)i;
            sr_next(p);
            return 1;
        }
    if (sr_is_word(p, "turbulence")) {
        sr_value v;
        SR_TRY(sr_noise_only(p, pt, line, col));
        sr_next(p);
        SR_TRY(sr_parse_expression(p, &v));
        if (v.kind == SR_V_FLOAT)
            np->turb.amount = sr_v3(v.v[0], v.v[0], v.v[0]);
        else if (v.kind == SR_V_VECTOR)
            np->turb.amount = sr_v3(v.v[0], v.v[1], v.v[2]);
        else
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "turbulence takes a number or a vector", "", "");
        np->has_turb = 1;
        return 1;
    }
    if (sr_is_word(p, "octaves")) {
        sr_real n;
        SR_TRY(sr_noise_only(p, pt, line, col));
        sr_next(p);
        SR_TRY(sr_parse_float(p, &n));
        /* POV-Ray: (int) of the value, then 1..10 */
        if (n < SR_R(1)) {
            sr_warn(p->ctx, line, col, "octaves below 1: using 1, as POV-Ray");
            np->turb.octaves = 1;
        } else if (n >= SR_R(SR_NOISE_MAX_OCTAVES + 1)) {
            sr_warn(p->ctx, line, col, "octaves above 10: using 10, as POV-Ray");
            np->turb.octaves = SR_NOISE_MAX_OCTAVES;
        } else {
            np->turb.octaves = (uint8_t)sr_floor_int(n);
        }
        np->has_turb = 1;
        return 1;
    }
    if (sr_is_word(p, "omega") || sr_is_word(p, "lambda")) {
        int omega = sr_is_word(p, "omega");
        SR_TRY(sr_noise_only(p, pt, line, col));
        sr_next(p);
        SR_TRY(sr_parse_float(p, omega ? &np->turb.omega : &np->turb.lambda));
        np->has_turb = 1;
        return 1;
    }
    if (sr_is_word(p, "noise_generator")) {
        int g;
        SR_TRY(sr_noise_only(p, pt, line, col));
        sr_next(p);
        SR_TRY(sr_parse_int(p, 1, 3, "noise_generator", &g));
        if (g == 3)
            return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "noise_generator 3 (Perlin's, with its own "
                              "gradient tables) is not supported; 1 and 2 are", "", "");
        np->gen = (uint8_t)g;
        return 1;
    }
    if (sr_is_word(p, "agate_turb") && pt->kind == SR_PAT_AGATE) {
        sr_next(p);
        SR_TRY(sr_parse_float(p, &np->agate_turb));
        return 1;
    }
    return 0;
}
#endif

/* The modifiers of a pattern, up to the pigment's '}' (not read). */
int sr_parse_pattern_modifiers(sr_parser *p, sr_pattern *pt)
{
    while (!sr_is_punct(p, '}')) {
        int line = p->tok.line, col = p->tok.col;
        int r = sr_parse_pattern_transform(p, pt);
        SR_TRY(r);
        if (r)
            continue;
#if SR_ENABLE_NOISE
        r = sr_parse_noise_modifier(p, pt);
        SR_TRY(r);
        if (r)
            continue;
#endif
        if (sr_is_word(p, "color_map") || sr_is_word(p, "colour_map")) {
            if ((sr_pattern_kind)pt->kind != SR_PAT_GRADIENT && !SR_PAT_IS_NOISE(pt->kind))
                return sr_fail(p, SR_ERR_SYNTAX, "a color_map is for gradient (checker, hexagon and brick "
                               "take a list of colours)", "", "");
            SR_TRY(sr_parse_color_map(p, pt));
        } else if (sr_is_word(p, "frequency") || sr_is_word(p, "phase")) {
            int freq = sr_is_word(p, "frequency");
            sr_next(p);
            SR_TRY(sr_parse_float(p, freq ? &pt->frequency : &pt->phase));
            if ((sr_pattern_kind)pt->kind == SR_PAT_GRADIENT)
                pt->wave = 1;     /* discrete patterns ignore it, as in POV-Ray; the noise
                                     patterns always apply it (pattern_noise.c) */
        } else if (sr_is_word(p, "brick_size") && (sr_pattern_kind)pt->kind == SR_PAT_BRICK) {
            sr_value v;
            sr_next(p);
            SR_TRY(sr_parse_expression(p, &v));
            if (v.kind == SR_V_FLOAT)
                pt->u.brick.size = sr_v3(v.v[0], v.v[0], v.v[0]);
            else if (v.kind == SR_V_VECTOR)
                pt->u.brick.size = sr_v3(v.v[0], v.v[1], v.v[2]);
            else
                return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "brick_size takes a vector", "", "");
            if (!(pt->u.brick.size.x > 0 && pt->u.brick.size.y > 0 && pt->u.brick.size.z > 0))
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "brick_size must be positive", "", "");
        } else if (sr_is_word(p, "mortar") && (sr_pattern_kind)pt->kind == SR_PAT_BRICK) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &pt->u.brick.mortar));
            if (pt->u.brick.mortar < 0)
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
#if SR_ENABLE_NOISE
#if SR_FIXED
/* |a|^n <= lim, stepwise (n <= 9) */
static int sr_power_within(sr_real a, int n, sr_real lim)
{
    sr_real v = SR_R(1);
    int i;
    a = sr_abs(a);
    for (i = 0; i < n; i++)
        if (sr_real_op_within('*', v, a, lim, &v) < 0)
            return 0;
    return 1;
}
#endif

/* The scene's noise_generator for a pattern that gave none; fixed point:
 * the items' range, so the sums stay inside Q16.16 and the 64-bit point */
static int sr_noise_ready(sr_parser *p, sr_pattern *pt)
{
    sr_noise_params *np = &pt->u.noise;
    if (!np->gen)
        np->gen = (uint8_t)(p->noise_generator ? p->noise_generator : 2);
#if SR_FIXED
    {
        const sr_real lim = SR_R(256);
        int n = (int)np->turb.octaves - 1;
        if (!(sr_abs(np->turb.amount.x) <= lim && sr_abs(np->turb.amount.y) <= lim &&
              sr_abs(np->turb.amount.z) <= lim && sr_abs(np->agate_turb) <= lim &&
              sr_abs(pt->frequency) <= lim && sr_abs(pt->phase) <= lim &&
              sr_power_within(np->turb.lambda, n, SR_R(16384)) && sr_power_within(np->turb.omega, n, lim)))
            return sr_fail_at(p, SR_ERR_RANGE, pt->line, pt->col, "noise pattern out of range in fixed point",
                              " (turbulence, agate_turb, frequency and phase at most 256, lambda^(octaves-1) "
                              "at most 16384, |omega|^(octaves-1) at most 256)", "");
    }
#endif
    return 0;
}
#endif

int sr_pattern_ready(sr_parser *p, const sr_pattern *pt)
{
#if SR_ENABLE_NOISE
    if (SR_PAT_IS_NOISE(pt->kind))
        SR_TRY(sr_noise_ready(p, (sr_pattern *)(uintptr_t)pt));
#endif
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
