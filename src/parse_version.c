/* parse_version.c - #version and what POV-Ray 3.7 makes of it in the subset
 * (measured against povray 3.7.0.10):
 *
 * - a version above 3.7 is an error ("requires POV-Ray version X or later");
 * - the last #version of the file decides gamma: with no assumed_gamma, a
 *   version below 3.7 -- or no #version at all -- turns gamma correction off
 *   (output linear whatever the file gamma), 3.7 warns and uses 1.0;
 *   with assumed_gamma 1.0 the version changes nothing;
 * - #include "colors.inc" before any #version sets 3.7 (the include saves
 *   `version`, sets 3.5 and restores it), and counts as a declaration before
 *   the first #version;
 * - from 3.5 on, #declare of a number, vector or colour needs its ';' (an
 *   error), before 3.5 a missing one is a warning; #version's own ';' is
 *   always only a warning;
 * - below 3.5 camera items apply in file order (parse_scene.c).
 * Warnings go through sr_warn with POV-Ray's wording, cut to fit. */
#include "parse.h"
#include "util.h"
#include "warn.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

int sr_language_version(const sr_parser *p)
{
    return p->version ? p->version : SR_POV_VERSION;
}

static void sr_semicolon_warning(sr_parser *p)
{
    sr_warn(p->ctx, p->tok.line, p->tok.col,
            "all #version and #declares of float, vector, and color require semi-colon ';' at end");
}

int sr_parse_version(sr_parser *p)
{
    sr_real v;
    int line = p->tok.line, col = p->tok.col;   /* the word after '#' */
    int32_t v100;
    sr_next(p);
    SR_TRY(sr_parse_float(p, &v));
    /* POV-Ray keeps the version as an integer x 100, rounded */
    if (!(v >= SR_R(1) && v < SR_R(100)))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "#version must be between 1.0 and 3.7", "", "");
    v100 = sr_floor_int(sr_mul(v, SR_R(100)) + SR_R(0.5));
    if (v100 > SR_POV_VERSION) {
        char num[16];
        sr_strbuf sb;
        sr_sb_init(&sb, num, sizeof num);
        sr_sb_putint(&sb, v100 / 100);
        sr_sb_puts(&sb, ".");
        sr_sb_putint(&sb, (v100 % 100) / 10);
        if (v100 % 10)
            sr_sb_putint(&sb, v100 % 10);
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "the scene requires POV-Ray version ", num,
                          " or later (scanray reads POV-Ray 3.7's language)");
    }
    /* set before the ';' is passed: a directive after it may read `version` */
    if (!p->first_version_line) {
        p->first_version_line = line;
        p->first_version_col = col;
    }
    p->version = (int)v100;
    p->version_line = line;
    p->version_col = col;
    if (!sr_accept_punct(p, ';'))
        sr_semicolon_warning(p);
    return 0;
}

void sr_version_before_statement(sr_parser *p)
{
    if (!p->version)
        p->statements_before_version = 1;
}

void sr_version_colors_inc(sr_parser *p, int line, int col)
{
    if (p->version)
        return;                  /* restored to what it was: no change */
    p->statements_before_version = 1;
    p->first_version_line = p->version_line = line;
    p->first_version_col = p->version_col = col;
    p->version = SR_POV_VERSION;
}

int sr_declare_semicolon(sr_parser *p)
{
    if (sr_accept_punct(p, ';'))
        return 0;
    if (sr_language_version(p) >= 350)
        return sr_fail(p, SR_ERR_SYNTAX,
                       "#declare of a float, vector or color needs ';' at its end (language version 3.5 or later)",
                       "", "");
    sr_semicolon_warning(p);
    return 0;
}

void sr_version_finish(sr_parser *p)
{
    /* where the warning points: the statement that set the version */
    int line = p->version ? p->version_line : 1, col = p->version ? p->version_col : 1;
    if (!p->has_assumed_gamma) {
        if (!p->version || p->version < 370) {
            p->ctx->linear_output = 1;
            sr_warn(p->ctx, line, col, "assumed_gamma not specified, so gamma_correction is turned off "
                                       "for compatibility with this pre POV-Ray 3.7 scene (linear output)");
        } else {
            sr_warn(p->ctx, line, col, "assumed_gamma not specified in this POV-Ray 3.7 or later scene: "
                                       "using 1.0 (add 'assumed_gamma 1.0' to global_settings)");
        }
    }
    if (!p->version)
        sr_warn(p->ctx, 1, 1, "this scene did not contain a #version directive: POV-Ray 3.7 "
                              "treats it as a pre-3.7 scene (start it with '#version 3.7;')");
    else if (p->statements_before_version)
        sr_warn(p->ctx, p->first_version_line, p->first_version_col,
                "this scene had other declarations preceding the first #version directive "
                "(make '#version 3.7;' its first statement)");
    if (p->version && p->version <= 310)
        sr_warn(p->ctx, line, col, "the scene finished parsing with a language version set to 3.1 or "
                                   "earlier: full backward compatibility with its bugs is not guaranteed");
}

#else
typedef int sr_parse_version_compiled_out;   /* ISO C: no empty translation unit */
#endif
