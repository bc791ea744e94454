/* parse_material.c - pigment { }, finish { }, texture { } blocks, #default. */
#include "parse.h"
#include "util.h"
#if SR_ENABLE_PATTERNS
#include "pattern.h"
#endif

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

void sr_default_finish(sr_finish *f)
{
    f->ambient = sr_rgb3(SR_R(0.1), SR_R(0.1), SR_R(0.1));
    f->diffuse = SR_R(0.6);
    f->brilliance = SR_R(1);
    f->phong = 0;
    f->phong_size = SR_R(40);
    f->specular = 0;
    f->roughness = SR_R(0.05);
    f->reflection = sr_rgb3(0, 0, 0);
}

/* An identifier of the wanted kind at the start of a block, e.g.
 * finish { F_Shiny phong 0.5 }: returns 1 and the value if so. */
static int sr_block_base(sr_parser *p, sr_value_kind kind, sr_value *out)
{
    const sr_decl *d;
    if (p->tok.kind != SR_TOK_WORD)
        return 0;
    d = sr_lookup(p, p->tok.text, p->tok.len);
    if (!d || d->value.kind != kind)
        return 0;
    sr_decl_value(d, out);
    sr_next(p);
    return 1;
}

static int sr_unsupported_here(sr_parser *p, const char *block)
{
    char name[SR_MAX_IDENT + 1];
    sr_strbuf sb;
    if (p->tok.kind != SR_TOK_WORD)
        return sr_fail_token(p, "a keyword or '}'");
    SR_TRY(sr_fail_keyword(p, block, block));
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, p->tok.text, p->tok.len);
    {
        /* not a keyword: an identifier that is undeclared or of the wrong kind */
        const sr_decl *d = sr_lookup(p, p->tok.text, p->tok.len);
        static const char *const kinds[] = { "a number", "a vector", "a colour", "a pigment",
                                             "a finish", "a texture", "a transform", "a color_map",
                                             "an object", "a layered texture whose top layer is transparent "
                                             "(not supported: its lower layers would show through)" };
        if (!d)
            return sr_fail(p, SR_ERR_SYNTAX, "undeclared identifier '", name, "'");
        {
            char what[SR_MAX_IDENT + 4];
            sr_strbuf wb;
            sr_sb_init(&wb, what, sizeof what);
            sr_sb_puts(&wb, "'");
            sr_sb_puts(&wb, name);
            sr_sb_puts(&wb, "' is ");
            return sr_fail(p, SR_ERR_SYNTAX, what, kinds[d->value.kind], block + 1);
        }
    }
}

void sr_start_pigment(const sr_parser *p, sr_real pigment[5], const struct sr_pattern **pattern)
{
    int i;
    for (i = 0; i < 5; i++)
        pigment[i] = p->has_default ? p->default_pigment[i] : 0;
    *pattern = p->has_default ? p->default_pattern : 0;
}

void sr_start_finish(const sr_parser *p, sr_finish *f)
{
    if (p->has_default)
        *f = p->default_finish;
    else
        sr_default_finish(f);
}

static int sr_is_pattern_word(const sr_parser *p)
{
    return sr_is_word(p, "checker") || sr_is_word(p, "gradient") || sr_is_word(p, "hexagon") ||
           sr_is_word(p, "brick");
}

/* bozo, spotted, granite, marble, wood, agate, leopard, onion */
static int sr_is_noise_pattern_word(const sr_parser *p)
{
    static const char *const words[] = { "bozo", "spotted", "granite", "marble", "wood", "agate",
                                         "leopard", "onion" };
    size_t i;
    for (i = 0; i < sizeof words / sizeof words[0]; i++)
        if (sr_is_word(p, words[i]))
            return 1;
    return 0;
}

#if SR_ENABLE_PATTERNS
static int sr_is_pattern_modifier(const sr_parser *p)
{
    static const char *const words[] = { "scale", "rotate", "translate", "color_map", "colour_map",
                                         "frequency", "phase", "brick_size", "mortar",
                                         "turbulence", "octaves", "omega", "lambda", "noise_generator",
                                         "agate_turb", "ramp_wave", "triangle_wave", "sine_wave",
                                         "scallop_wave", "cubic_wave" };
    size_t i;
    for (i = 0; i < sizeof words / sizeof words[0]; i++)
        if (sr_is_word(p, words[i]))
            return 1;
    return 0;
}
#endif

int sr_parse_pigment_block(sr_parser *p, sr_real pigment[5], const struct sr_pattern **pattern)
{
    sr_value base;
    int i;
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    if (sr_block_base(p, SR_V_PIGMENT, &base)) {
        for (i = 0; i < 5; i++)
            pigment[i] = base.v[i];
        *pattern = base.pattern;
    }
    while (!sr_is_punct(p, '}')) {
        sr_value c;
        if (sr_is_noise_pattern_word(p)) {
#if SR_ENABLE_NOISE
            SR_TRY(sr_parse_pattern_pigment(p, pattern));
            break;               /* the pattern read the block up to its '}' */
#else
            return sr_fail(p, SR_ERR_UNSUPPORTED, "the noise patterns were compiled out (SR_ENABLE_NOISE=0)",
                           "", "");
#endif
        }
        if (sr_is_pattern_word(p)) {
#if SR_ENABLE_PATTERNS
            SR_TRY(sr_parse_pattern_pigment(p, pattern));
            break;               /* the pattern read the block up to its '}' */
#else
            return sr_fail(p, SR_ERR_UNSUPPORTED, "pattern pigments were compiled out (SR_ENABLE_PATTERNS=0)",
                           "", "");
#endif
        }
#if SR_ENABLE_PATTERNS
        if (*pattern && sr_is_pattern_modifier(p)) {
            /* the pattern it starts from (declared, #default's, the
             * object's own) modified: on this block's own copy */
            struct sr_pattern *own = sr_pattern_copy(p, *pattern);
            if (!own)
                return -1;
            SR_TRY(sr_parse_pattern_modifiers(p, own));
            *pattern = own;
            break;
        }
#endif
        if (p->tok.kind == SR_TOK_WORD && !sr_is_word(p, "color") && !sr_is_word(p, "colour") &&
            !sr_is_word(p, "rgb") && !sr_is_word(p, "rgbf") && !sr_is_word(p, "rgbt") &&
            !sr_is_word(p, "rgbft") && !sr_is_word(p, "red") && !sr_is_word(p, "green") &&
            !sr_is_word(p, "blue") && !sr_is_word(p, "filter") && !sr_is_word(p, "transmit") &&
            sr_is_keyword(p->tok.text, p->tok.len))
            return sr_unsupported_here(p, "' in a pigment (plain colours and checker, gradient, "
                                       "hexagon, brick are supported)");
        if (sr_is_word(p, "color") || sr_is_word(p, "colour"))
            sr_next(p);
        SR_TRY(sr_parse_colour(p, &c));
        for (i = 0; i < 5; i++)
            pigment[i] = c.v[i];
        *pattern = 0;            /* a colour: a plain pigment again */
    }
    sr_next(p);
    sr_leave(p);
    return 0;
}

/* ambient and reflection take a number or a colour */
static int sr_parse_rgb_or_float(sr_parser *p, sr_rgb *out)
{
    sr_value v;
    SR_TRY(sr_parse_colour(p, &v));
    *out = sr_rgb3(v.v[0], v.v[1], v.v[2]);
    return 0;
}

static int sr_parse_reflection(sr_parser *p, sr_rgb *out)
{
    if (!sr_is_punct(p, '{'))
        return sr_parse_rgb_or_float(p, out);
    /* reflection { value } — the 3.5+ block form, without its options */
    sr_next(p);
    SR_TRY(sr_enter(p));
    SR_TRY(sr_parse_rgb_or_float(p, out));
    if (!sr_is_punct(p, '}'))
        return sr_unsupported_here(p, "' in reflection { } (only a value is supported)");
    sr_next(p);
    sr_leave(p);
    return 0;
}

int sr_parse_finish_block(sr_parser *p, sr_finish *f)
{
    sr_value base;
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    if (sr_block_base(p, SR_V_FINISH, &base))
        *f = *base.finish;
    while (!sr_is_punct(p, '}')) {
        int line = p->tok.line, col = p->tok.col;
        if (sr_is_word(p, "ambient")) {
            sr_next(p);
            SR_TRY(sr_parse_rgb_or_float(p, &f->ambient));
        } else if (sr_is_word(p, "diffuse")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->diffuse));
        } else if (sr_is_word(p, "brilliance")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->brilliance));
            if (f->brilliance < 0)
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "brilliance must not be negative", "", "");
        } else if (sr_is_word(p, "phong")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->phong));
        } else if (sr_is_word(p, "phong_size")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->phong_size));
            if (f->phong_size < 0)
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "phong_size must not be negative", "", "");
        } else if (sr_is_word(p, "specular")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->specular));
        } else if (sr_is_word(p, "roughness")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->roughness));
            /* POV-Ray takes any roughness > 0; 0.0001 (finish.inc's Glossy)
             * is an exponent of 10000, which fixed point still holds */
            if (!(f->roughness >= SR_R(0.0001)))
                return sr_fail_at(p, SR_ERR_RANGE, line, col,
                                  "roughness must be at least 0.0001 (its inverse is the exponent)", "", "");
        } else if (sr_is_word(p, "reflection")) {
            sr_next(p);
            SR_TRY(sr_parse_reflection(p, &f->reflection));
#if !SR_ENABLE_REFLECTION
            if (sr_rgb_maxc(f->reflection) > 0)
                return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                                  "reflection was compiled out (SR_ENABLE_REFLECTION=0)", "", "");
#endif
        } else {
            return sr_unsupported_here(p, "' in a finish");
        }
    }
    sr_next(p);
    sr_leave(p);
    return 0;
}

int sr_parse_texture_block(sr_parser *p, sr_real pigment[5], const struct sr_pattern **pattern, sr_finish *f)
{
    sr_value base;
    int i;
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    if (sr_block_base(p, SR_V_TEXTURE, &base)) {
        for (i = 0; i < 5; i++)
            pigment[i] = base.v[i];
        *pattern = base.pattern;
        *f = *base.finish;
    }
    while (!sr_is_punct(p, '}')) {
        if (sr_is_word(p, "pigment")) {
            sr_next(p);
            SR_TRY(sr_parse_pigment_block(p, pigment, pattern));
        } else if (sr_is_word(p, "finish")) {
            sr_next(p);
            SR_TRY(sr_parse_finish_block(p, f));
        } else {
            return sr_unsupported_here(p, "' in a texture");
        }
    }
    sr_next(p);
    sr_leave(p);
    return 0;
}

/* #default { pigment { } finish { } texture { } } (after '#default'): what
 * every later pigment, finish and texture starts from (POV-Ray's meaning:
 * an object, a #declare or a block of its own). */
int sr_parse_default(sr_parser *p)
{
    sr_real pig[5];
    const struct sr_pattern *pat;
    sr_finish f;
    sr_start_pigment(p, pig, &pat);
    sr_start_finish(p, &f);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    while (!sr_is_punct(p, '}')) {
        if (sr_is_word(p, "pigment")) {
            sr_next(p);
            SR_TRY(sr_parse_pigment_block(p, pig, &pat));
        } else if (sr_is_word(p, "finish")) {
            sr_next(p);
            SR_TRY(sr_parse_finish_block(p, &f));
        } else if (sr_is_word(p, "texture")) {
            sr_next(p);
            SR_TRY(sr_parse_texture_block(p, pig, &pat, &f));
        } else {
            return sr_unsupported_here(p, "' in #default (pigment, finish and texture are supported)");
        }
    }
    sr_next(p);
    sr_leave(p);
    {
        int i;
        for (i = 0; i < 5; i++)
            p->default_pigment[i] = pig[i];
    }
    p->default_pattern = pat;
    p->default_finish = f;
    p->has_default = 1;
    return 0;
}

#else
typedef int sr_parse_material_compiled_out;   /* ISO C: no empty translation unit */
#endif
