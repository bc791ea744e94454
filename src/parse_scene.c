/* parse_scene.c - statements: directives, camera, lights, objects, settings. */
#include "parse.h"
#include "util.h"
#include "warn.h"
#if SR_ENABLE_PATTERNS
#include "pattern.h"
#endif

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

static int sr_copy_name(sr_parser *p, char *dst)
{
    sr_strbuf sb;
    if (p->tok.len > SR_MAX_IDENT)
        return sr_fail(p, SR_ERR_LIMIT, "identifier longer than 40 characters", "", "");
    sr_sb_init(&sb, dst, SR_MAX_IDENT + 1);
    sr_sb_putn(&sb, p->tok.text, p->tok.len);
    return 0;
}

static int sr_unsupported_word(sr_parser *p, const char *where)
{
    char name[SR_MAX_IDENT + 1];
    sr_strbuf sb;
    if (p->tok.kind == SR_TOK_ERROR)
        return sr_fail_lex(p);
    if (p->tok.kind != SR_TOK_WORD)
        return sr_fail_token(p, where);
    SR_TRY(sr_fail_keyword(p, "'", "' is not allowed here"));
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, p->tok.text, p->tok.len);
    return sr_fail(p, SR_ERR_SYNTAX, "unknown keyword '", name, "'");
}

/* ---- #declare ---------------------------------------------------------- */

static int sr_parse_declare(sr_parser *p)
{
    char name[SR_MAX_IDENT + 1];
    sr_value v;
    sr_finish f;                 /* a finish or texture's, until it is stored */
    sr_xf xf;                    /* a transform's, until it is stored */
    sr_decl *d;
    const char *ntext;
    size_t nlen;
    int line, col;
    int local = sr_streq_n(p->tok.text, p->tok.len, "local");
#if SR_ENABLE_DIRECTIVES
    p->name_next = 1;            /* the name, even a macro's, is not a call here */
#endif
    sr_next(p);                  /* #declare / #local */
    if (p->tok.kind != SR_TOK_WORD)
        return sr_fail_token(p, "an identifier after #declare");
    if (sr_is_keyword(p->tok.text, p->tok.len)) {
        SR_TRY(sr_copy_name(p, name));
        return sr_fail(p, SR_ERR_SYNTAX, "cannot #declare the keyword '", name, "'");
    }
    SR_TRY(sr_copy_name(p, name));
    ntext = p->tok.text;
    nlen = p->tok.len;
    line = p->tok.line;
    col = p->tok.col;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '='));
    sr_memzero(&v, sizeof v);
    if (sr_is_word(p, "pigment")) {
        sr_next(p);
        v.kind = SR_V_PIGMENT;
        sr_start_pigment(p, v.v, &v.pattern);
        SR_TRY(sr_parse_pigment_block(p, v.v, &v.pattern));
    } else if (sr_is_word(p, "finish")) {
        sr_next(p);
        v.kind = SR_V_FINISH;
        v.finish = &f;
        sr_start_finish(p, &f);
        SR_TRY(sr_parse_finish_block(p, &f));
    } else if (sr_is_word(p, "texture")) {
        sr_next(p);
        v.kind = SR_V_TEXTURE;
        v.finish = &f;
        sr_start_pigment(p, v.v, &v.pattern);
        sr_start_finish(p, &f);
        SR_TRY(sr_parse_texture_block(p, v.v, &v.pattern, &f));
        /* layered: texture { } texture { } ... (textures.inc declares such).
         * An opaque top layer hides the ones below it, as in POV-Ray: the
         * value is that layer. One with filter or transmit would show them:
         * it is read and refused where it is used. */
        while (sr_is_word(p, "texture")) {
            sr_next(p);
            sr_start_pigment(p, v.v, &v.pattern);
            sr_start_finish(p, &f);
            SR_TRY(sr_parse_texture_block(p, v.v, &v.pattern, &f));
            v.kind = (v.v[3] != 0 || v.v[4] != 0) ? SR_V_LAYERED : SR_V_TEXTURE;
        }
    } else if (sr_is_word(p, "transform")) {
        sr_next(p);
        v.kind = SR_V_TRANSFORM;
        if (p->tok.kind == SR_TOK_WORD) {      /* a copy of a declared one */
            const sr_decl *src = sr_lookup(p, p->tok.text, p->tok.len);
            if (!src || src->value.kind != SR_V_TRANSFORM || !src->xf)
                return sr_fail_token(p, "'{' or a declared transform after transform");
            xf = *src->xf;
            sr_next(p);
        } else {
            SR_TRY(sr_parse_declared_transform(p, &xf));
        }
    } else if (sr_is_word(p, "color_map") || sr_is_word(p, "colour_map")) {
#if SR_ENABLE_PATTERNS
        SR_TRY(sr_parse_declared_color_map(p, &v));
#else
        return sr_fail(p, SR_ERR_UNSUPPORTED, "color_map was compiled out (SR_ENABLE_PATTERNS=0)", "", "");
#endif
    } else if (p->tok.kind == SR_TOK_WORD && sr_is_unsupported_keyword(p->tok.text, p->tok.len) && !sr_is_word(p, "quadric") &&
               !sr_is_word(p, "function") &&
               !sr_is_builtin_word(p->tok.text, p->tok.len)) {
        return sr_unsupported_word(p, "a value");
    } else if (sr_is_word(p, "camera") || sr_is_word(p, "light_source")) {
        return sr_fail(p, SR_ERR_UNSUPPORTED, "declaring a camera or light_source is not supported (write it out)",
                       "", "");
    } else if (sr_is_object_start(p) || sr_is_word(p, "quadric") || sr_is_word(p, "function")) {
        /* read before the name is defined: it may use the old one */
        SR_TRY(sr_parse_declared_object(p, &v));
    } else {
        SR_TRY(sr_parse_expression(p, &v));
    }
    /* defined before the ';' is passed: reading past it may run a
     * directive (#end of a loop, #if) that uses the name (parse_flow.c) */
    {
        const sr_decl *old = sr_lookup(p, ntext, nlen);
        if (old && old->macro)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "cannot #declare '", name, "': it names a #macro");
    }
    d = local ? sr_decl_define_local(p, ntext, nlen, name, &v) : sr_decl_define(p, ntext, nlen, name, &v);
    if (!d)
        return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
    if (v.kind == SR_V_TRANSFORM) {
        if (!d->xf)
            d->xf = (sr_xf *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *d->xf);
        if (!d->xf)
            return sr_fail_at(p, SR_ERR_NOMEM, line, col, "memory block too small for the scene", "", "");
        *d->xf = xf;
    }
    if (v.kind == SR_V_FLOAT || v.kind == SR_V_VECTOR || v.kind == SR_V_COLOUR)
        SR_TRY(sr_declare_semicolon(p));
    else
        sr_accept_punct(p, ';');
    return 0;
}

/* #include "NAME" (not colors.inc): the caller's sr_config.include reads
 * it; its tokens come next, then the parent's after the name. */
static int sr_include_push(sr_parser *p)
{
    const sr_config *cfg = &p->ctx->cfg;
    char name[128], msg[96];
    const char *text = 0, *path = 0;
    size_t len = 0;
    sr_strbuf sb;
    sr_include_frame *f;
    sr_sb_init(&sb, name, sizeof name);
    sr_put_printable(&sb, p->tok.text, p->tok.len > sizeof name - 1 ? sizeof name - 1 : p->tok.len);
    if (!cfg->include)
        return sr_fail(p, SR_ERR_UNSUPPORTED, "cannot include \"", name, "\": only \"colors.inc\" is built in");
    if (p->tok.len >= sizeof name || p->tok.len == 0)
        return sr_fail(p, SR_ERR_SYNTAX, "cannot include \"", name, "\": not a file name");
    if (p->ninc >= SR_MAX_INCLUDE_DEPTH)
        return sr_fail(p, SR_ERR_LIMIT, "cannot include \"", name,
                       "\": includes nested too deeply (more than " SR_PARSE_STR(SR_MAX_INCLUDE_DEPTH) ")");
    msg[0] = '\0';
    if (cfg->include(cfg->include_user, name, p->file, &text, &len, &path, msg, sizeof msg) != 0 ||
        (!text && len) || !path) {
        char tail[sizeof msg + 4];
        msg[sizeof msg - 1] = '\0';
        sr_sb_init(&sb, tail, sizeof tail);
        sr_sb_puts(&sb, "\": ");
        sr_sb_puts(&sb, msg[0] ? msg : "not found");
        return sr_fail(p, SR_ERR_IO, "cannot include \"", name, tail);
    }
    if (!p->inc) {               /* parse-time memory, released with the parser */
        p->inc = (sr_include_frame *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *p->inc * SR_MAX_INCLUDE_DEPTH);
        if (!p->inc)
            return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    }
    f = &p->inc[p->ninc++];
    f->lx = p->lx;
    f->file = p->file;
#if SR_ENABLE_DIRECTIVES
    f->nflow = p->nflow;
#else
    f->nflow = 0;
#endif
    p->file = path;
    p->ctx->file = path;          /* warnings name the file they are in */
    sr_lex_init(&p->lx, text ? text : "", len);
    sr_next(p);
    return 0;
}

int sr_parse_directive(sr_parser *p)
{
    char name[SR_MAX_IDENT + 1];
    sr_strbuf sb;
    if (sr_streq_n(p->tok.text, p->tok.len, "declare") || sr_streq_n(p->tok.text, p->tok.len, "local")) {
        sr_version_before_statement(p);
        return sr_parse_declare(p);
    }
    if (sr_streq_n(p->tok.text, p->tok.len, "version"))
        return sr_parse_version(p);
    if (sr_streq_n(p->tok.text, p->tok.len, "include")) {
        int line = p->tok.line, col = p->tok.col;
        sr_next(p);
        if (p->tok.kind != SR_TOK_STRING)
            return sr_fail_token(p, "a file name in quotes after #include");
        if (!sr_streq_n(p->tok.text, p->tok.len, "colors.inc"))
            return sr_include_push(p);
#if !SR_ENABLE_COLORS_INC
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                          "colors.inc was compiled out (SR_ENABLE_COLORS_INC=0)", "", "");
#endif
        p->colors_included = 1;
        sr_version_colors_inc(p, line, col);
        sr_next(p);
        return 0;
    }
    sr_sb_init(&sb, name, sizeof name);
    sr_sb_putn(&sb, p->tok.text, p->tok.len > SR_MAX_IDENT ? SR_MAX_IDENT : p->tok.len);
    if (sr_streq_n(p->tok.text, p->tok.len, "default")) {
#if SR_ENABLE_DEFAULT
        sr_version_before_statement(p);
        sr_next(p);
        return sr_parse_default(p);
#else
        return sr_fail(p, SR_ERR_UNSUPPORTED, "directive '#default' was compiled out (SR_ENABLE_DEFAULT=0)", "", "");
#endif
    }
#if !SR_ENABLE_DIRECTIVES
    {
        static const char *const flow[] = { "if", "ifdef", "ifndef", "else", "elseif", "end", "while", "for",
                                            "switch", "case", "range", "break", "undef", "debug", "warning",
                                            "error", "macro" };
        size_t i;
        for (i = 0; i < sizeof flow / sizeof flow[0]; i++)
            if (sr_streq_n(p->tok.text, p->tok.len, flow[i]))
                return sr_fail(p, SR_ERR_UNSUPPORTED, "directive '#", name,
                               "' was compiled out (SR_ENABLE_DIRECTIVES=0)");
    }
#endif
    return sr_fail(p, SR_ERR_UNSUPPORTED, "unsupported directive '#", name, "'");
}

/* ---- global_settings, background -------------------------------------- */

static int sr_parse_global_settings(sr_parser *p)
{
    sr_context *ctx = p->ctx;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    while (!sr_is_punct(p, '}')) {
        int line = p->tok.line, col = p->tok.col;
        if (sr_is_word(p, "assumed_gamma")) {
            sr_real g;
            sr_next(p);
            SR_TRY(sr_parse_float(p, &g));
            /* POV-Ray 3.7: the scene's working gamma; its output is the
             * rendered value to the power g, then the file's encoding */
            if (!(g >= SR_R(0.1) && g <= SR_R(10)))
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "assumed_gamma must be in 0.1..10", "", "");
            ctx->assumed_gamma = g;
            p->has_assumed_gamma = 1;
        } else if (sr_is_word(p, "ambient_light")) {
            sr_value c;
            sr_next(p);
            SR_TRY(sr_parse_colour(p, &c));
            ctx->ambient_light = sr_rgb3(c.v[0], c.v[1], c.v[2]);
        } else if (sr_is_word(p, "max_trace_level")) {
            int n;
            sr_next(p);
            SR_TRY(sr_parse_int(p, -SR_PARSE_INT_MAX, SR_PARSE_INT_MAX, "max_trace_level", &n));
            /* POV-Ray: below 1 traces as 1 (measured), above 256 warns and uses 256 */
            if (n < 1)
                n = 1;
            if (n > 256) {
                sr_warn(ctx, line, col, "maximum max_trace_level is 256 but %d was specified: using 256", n);
                n = 256;
            }
            if (n > SR_MAX_TRACE_LEVEL)
                return sr_fail_at(p, SR_ERR_LIMIT, line, col,
                                  "max_trace_level above SR_MAX_TRACE_LEVEL (sr_config.h)", "", "");
            ctx->max_trace_level = n;
        } else if (sr_is_word(p, "noise_generator")) {
            int g;
            sr_next(p);
            SR_TRY(sr_parse_int(p, 1, 3, "noise_generator", &g));
            if (g == 3)
                return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "noise_generator 3 (Perlin's, with its own "
                                  "gradient tables) is not supported; 1 and 2 are", "", "");
            p->noise_generator = g;
        } else if (sr_is_word(p, "adc_bailout")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &ctx->adc_bailout));
            if (ctx->adc_bailout < 0)
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "adc_bailout must not be negative", "", "");
        } else {
            return sr_unsupported_word(p, "a global setting or '}'");
        }
    }
    sr_next(p);
    sr_leave(p);
    return 0;
}

static int sr_parse_background(sr_parser *p)
{
    sr_value c;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    if (sr_is_word(p, "color") || sr_is_word(p, "colour"))
        sr_next(p);
    SR_TRY(sr_parse_colour(p, &c));
    p->ctx->background = sr_rgb3(c.v[0], c.v[1], c.v[2]);
    SR_TRY(sr_expect_punct(p, '}'));
    sr_leave(p);
    return 0;
}

#if SR_ENABLE_FOG
/* fog { distance D color C [fog_type 1] } (the word is current): POV-Ray's
 * constant fog; one per scene. */
static int sr_parse_fog(sr_parser *p)
{
    sr_fog *f = p->ctx->fog;
    int line = p->tok.line, col = p->tok.col, have_distance = 0;
    if (f)
        return sr_fail(p, SR_ERR_UNSUPPORTED, "only one fog is supported", "", "");
    f = (sr_fog *)sr_arena_alloc(&p->ctx->arena, sizeof *f);
    if (!f)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    f->colour = sr_rgb3(0, 0, 0);
    f->filter = f->transmit = 0;
    while (!sr_is_punct(p, '}')) {
        if (sr_is_word(p, "distance")) {
            int dl = p->tok.line, dc = p->tok.col;
            sr_next(p);
            SR_TRY(sr_parse_float(p, &f->distance));
            if (!(f->distance > 0))
                return sr_fail_at(p, SR_ERR_RANGE, dl, dc, "fog distance must be positive", "", "");
            have_distance = 1;
        } else if (sr_is_word(p, "fog_type")) {
            sr_real t;
            int tl = p->tok.line, tc = p->tok.col;
            sr_next(p);
            SR_TRY(sr_parse_float(p, &t));
            if (t != SR_R(1))
                return sr_fail_at(p, SR_ERR_UNSUPPORTED, tl, tc,
                                  "only fog_type 1 (constant fog) is supported", "", "");
        } else if (sr_is_word(p, "fog_offset") || sr_is_word(p, "fog_alt") || sr_is_word(p, "turbulence") ||
                   sr_is_word(p, "up") || sr_is_word(p, "omega") || sr_is_word(p, "lambda") ||
                   sr_is_word(p, "octaves") || sr_is_word(p, "turb_depth") || sr_is_transform_word(p)) {
            return sr_fail(p, SR_ERR_UNSUPPORTED,
                           "ground fog, turbulence and transforms of a fog are not supported "
                           "(distance, color and fog_type 1 are)", "", "");
        } else {
            sr_value c;
            if (sr_is_word(p, "color") || sr_is_word(p, "colour"))
                sr_next(p);
            SR_TRY(sr_parse_colour(p, &c));
            f->colour = sr_rgb3(c.v[0], c.v[1], c.v[2]);
            f->filter = c.v[3];
            f->transmit = c.v[4];
        }
    }
    sr_next(p);
    sr_leave(p);
    if (!have_distance)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "a fog needs a distance", "", "");
    f->on = 1;
    f->line = line;
    f->col = col;
    p->ctx->fog = f;
    return 0;
}
#endif

/* ---- camera ------------------------------------------------------------ */

/* camera.c's verdict on an item: its error (already in p->err) fails the parse */
static int sr_camera_status(sr_parser *p, sr_status st)
{
    if (st == SR_OK)
        return 0;
    p->failed = 1;
    p->status = st;
    return -1;
}

/* One camera vector item: its last value for POV-Ray's fixed order, and
 * (below 3.5) applied at once, as POV-Ray reads it. */
static int sr_camera_vector_item(sr_parser *p, sr_cam_item item, sr_vec3 v, int line, int col)
{
    sr_camera_items *c = &p->cam;
    switch (item) {
    case SR_CAM_LOCATION: c->location = v; c->has_location = 1; break;
    case SR_CAM_LOOK_AT: c->look_at = v; c->has_look_at = 1; break;
    case SR_CAM_RIGHT: c->right = v; c->has_right = 1; break;
    case SR_CAM_UP: c->up = v; c->has_up = 1; break;
    case SR_CAM_SKY: c->sky = v; c->has_sky = 1; break;
    case SR_CAM_DIRECTION: c->direction = v; c->has_direction = 1; break;
    case SR_CAM_FOCAL_POINT: c->focal_point = v; c->has_focal_point = 1; break;
    case SR_CAM_ANGLE: break;
    }
    return c->legacy ? sr_camera_status(p, sr_camera_apply(p->ctx, c, item, v, 0, line, col, p->err)) : 0;
}

static int sr_parse_blur_samples(sr_parser *p, int line, int col)
{
    int n, max;
    sr_next(p);
    SR_TRY(sr_parse_int(p, 1, SR_MAX_BLUR_SAMPLES, "blur_samples", &n));
    if (sr_accept_punct(p, ',')) {   /* blur_samples min, max: scanray takes max */
        SR_TRY(sr_parse_int(p, 1, SR_MAX_BLUR_SAMPLES, "blur_samples", &max));
        if (n > max)
            return sr_fail_at(p, SR_ERR_RANGE, line, col,
                              "focal blur samples minimum must not be larger than maximum", "", "");
        p->cam.blur_min = n;
        n = max;
    }
    p->cam.blur_samples = n;
    return 0;
}

static int sr_parse_camera(sr_parser *p)
{
    sr_camera_items *c = &p->cam;
    int items = 0;
    if (p->have_camera)
        return sr_fail(p, SR_ERR_UNSUPPORTED, "more than one camera", "", "");
    p->have_camera = 1;
    sr_camera_items_begin(c, sr_language_version(p) < 350, p->tok.line, p->tok.col);
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    while (!sr_is_punct(p, '}')) {
        static const char *const vec_items[] = {     /* in sr_cam_item's order */
            "location", "look_at", "right", "up", "sky", "direction", "focal_point"
        };
        int line = p->tok.line, col = p->tok.col;
        size_t vi;
        for (vi = 0; vi < sizeof vec_items / sizeof vec_items[0]; vi++)
            if (sr_is_word(p, vec_items[vi]))
                break;
        if (vi < sizeof vec_items / sizeof vec_items[0]) {
            sr_vec3 v;
            sr_next(p);
            SR_TRY(sr_parse_vector(p, &v));
            SR_TRY(sr_camera_vector_item(p, (sr_cam_item)vi, v, line, col));
        } else if (sr_is_word(p, "perspective") || sr_is_word(p, "orthographic")) {
            /* from 3.5 on the camera type comes before every other item */
            if (items && !c->legacy)
                return sr_fail(p, SR_ERR_SYNTAX, sr_is_word(p, "perspective")
                               ? "'perspective' must be the first item of the camera"
                               : "'orthographic' must be the first item of the camera", "", "");
            c->orthographic = sr_is_word(p, "orthographic");
            sr_next(p);
            continue;
        } else if (sr_is_word(p, "angle")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &c->angle));
            if (c->angle < 0)
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "negative camera angle", "", "");
            if (!(c->angle < SR_R(180)))
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "camera angle must be smaller than 180", "", "");
            c->has_angle = c->angle > 0;     /* angle 0 changes nothing */
            if (c->legacy && c->has_angle)
                SR_TRY(sr_camera_status(p, sr_camera_apply(p->ctx, c, SR_CAM_ANGLE, sr_v3(0, 0, 0),
                                                            c->angle, line, col, p->err)));
        } else if (sr_is_word(p, "aperture")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &c->aperture));
            if (c->aperture < 0)
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "aperture must not be negative", "", "");
        } else if (sr_is_word(p, "blur_samples")) {
            SR_TRY(sr_parse_blur_samples(p, line, col));
        } else if (sr_is_word(p, "confidence") || sr_is_word(p, "variance")) {
            /* parsed and checked as POV-Ray does: the adaptive stop of
             * focal blur (blur.c) */
            int conf = p->tok.text[0] == 'c';
            sr_real x;
            sr_next(p);
            SR_TRY(sr_parse_float(p, &x));
            if (conf ? !(x > 0 && x < SR_R(1)) : !(x >= 0 && x <= SR_R(1)))
                sr_warn(p->ctx, line, col, conf ? "illegal confidence value: the default is used"
                                                : "illegal variance value: the default is used");
            else if (conf)
                c->confidence = x;
            else
                c->variance = x;
        } else {
            return sr_unsupported_word(p, "a camera item or '}'");
        }
        items++;
    }
    sr_next(p);
    sr_leave(p);
    return 0;
}

/* ---- transforms shared by objects and lights -------------------------- */

int sr_parse_uniform_scale(sr_parser *p, sr_real *s)
{
    sr_value v;
    int line = p->tok.line, col = p->tok.col;
    SR_TRY(sr_parse_expression(p, &v));
    if (v.kind == SR_V_FLOAT) {
        *s = v.v[0];
    } else if (v.kind == SR_V_VECTOR && v.v[0] == v.v[1] && v.v[1] == v.v[2]) {
        *s = v.v[0];
    } else {
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "non-uniform scale is not supported", "", "");
    }
    if (*s == 0)
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "scale by zero", "", "");
    return 0;
}

/* x = x op y within the parse range, or an error at the object's line */
int sr_xop(sr_parser *p, sr_real *x, char op, sr_real y)
{
    if (sr_parse_arith(op, *x, y, x) < 0)
        return sr_fail_at(p, SR_ERR_RANGE, p->item_line, p->item_col, "transformed object out of range",
                          SR_PARSE_RANGE_TEXT, "");
    return 0;
}

int sr_v3_op(sr_parser *p, sr_vec3 *v, char op, sr_vec3 t)
{
    SR_TRY(sr_xop(p, &v->x, op, t.x));
    SR_TRY(sr_xop(p, &v->y, op, t.y));
    return sr_xop(p, &v->z, op, t.z);
}

/* ---- light_source ------------------------------------------------------ */

/* A parse warning about light l, with POV-Ray's text, through the warning
 * channel (sr_config.warn); the bit records that it was given (tests read
 * it). */
static void sr_light_warn(sr_parser *p, sr_light *l, unsigned bit, int line, int col, const char *text)
{
    sr_warn(p->ctx, line, col, "%s", text);
    l->warned |= bit;
}

/* orient, circular or area_illumination before (or without) area_light */
static void sr_light_warn_not_area(sr_parser *p, sr_light *l, const int *flag, int line, int col)
{
    if (flag == &l->orient)
        sr_light_warn(p, l, SR_LIGHT_WARN_ORIENT_NOT_AREA, line, col, "Orient only affects area_light");
    else if (flag == &l->circular)
        sr_light_warn(p, l, SR_LIGHT_WARN_CIRCULAR_NOT_AREA, line, col, "Circular only affects area_light");
    else if (flag == &l->area_illumination)
        sr_light_warn(p, l, SR_LIGHT_WARN_ILLUM_NOT_AREA, line, col,
                      "Area_illumination only affects area_light");
}

/* At the light's closing brace, POV-Ray's rules for circular and orient
 * (its Parse_Light_Source end and Post_Process): `circular` needs two or
 * more samples per axis (an error); `orient` makes the light circular and
 * uses axis1's length for both axes (warnings; the lengths are applied in
 * light.c), and a circle on a 1 x n grid is then dropped again (a warning). */
static int sr_light_check(sr_parser *p, sr_light *l, int circ_line, int circ_col)
{
    int line = p->tok.line, col = p->tok.col;
    if (l->circular && (l->n1 <= 1 || l->n2 <= 1))
        return sr_fail_at(p, SR_ERR_RANGE, circ_line, circ_col,
                          "a circular area light needs more than 1 point per axis", "", "");
    if (l->orient) {
        sr_real len1 = sr_v3_len(l->axis1), len2 = sr_v3_len(l->axis2);
        if (!l->circular) {
            l->circular = 1;
            sr_light_warn(p, l, SR_LIGHT_WARN_ORIENT_CIRCULAR, line, col,
                          "Orient can only be used with circular area lights. "
                          "This area light is now circular.");
        }
        /* POV-Ray's test is |len1 - len2| > 1e-10 in doubles: here any
         * difference beyond our own rounding (a few Q16.16 steps) */
        if (sr_abs(len1 - len2) > sr_mul(sr_max(len1, len2), SR_R(1e-5)) + SR_R(5e-5))
            sr_light_warn(p, l, SR_LIGHT_WARN_ORIENT_LENGTHS, line, col,
                          "When using orient, the two axes of the area light must be of equal length. "
                          "Only the length of the first axis will be used.");
        if (l->n1 != l->n2)
            sr_light_warn(p, l, SR_LIGHT_WARN_ORIENT_SIZES, line, col,
                          "When using orient, the two sample sizes for the area light should be equal.");
        if (l->n1 <= 1 || l->n2 <= 1) {
            l->circular = 0;
            sr_light_warn(p, l, SR_LIGHT_WARN_CIRCULAR_OFF, line, col,
                          "Circular area lights must have more than one sample along each axis.");
        }
    }
    return 0;
}

static int sr_parse_light(sr_parser *p)
{
    sr_context *ctx = p->ctx;
    sr_light_node *node;
    sr_light *l;
    sr_value c;
    int line = p->tok.line, col = p->tok.col;
    int circ_line = 0, circ_col = 0;     /* of the `circular` keyword */
    if (ctx->nlights >= SR_MAX_LIGHTS)
        return sr_fail(p, SR_ERR_LIMIT, "more light sources than SR_MAX_LIGHTS allows (sr_config.h)", "", "");
    node = (sr_light_node *)sr_arena_alloc_temp(&ctx->arena, sizeof *node);
    if (!node)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    if (p->light_tail)
        p->light_tail->next = node;
    else
        p->light_head = node;
    p->light_tail = node;
    ctx->nlights++;
    l = &node->light;
    l->line = line;
    l->col = col;
    l->n1 = l->n2 = 1;
    l->adaptive = -1;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    SR_TRY(sr_parse_vector(p, &l->pos));
    sr_accept_punct(p, ',');
    if (sr_is_word(p, "color") || sr_is_word(p, "colour"))
        sr_next(p);
    SR_TRY(sr_parse_colour(p, &c));
    l->colour = sr_rgb3(c.v[0], c.v[1], c.v[2]);
    while (!sr_is_punct(p, '}')) {
        int ln = p->tok.line, cl = p->tok.col;
        /* the flags that take an optional boolean */
        int *flag = sr_is_word(p, "jitter") ? &l->jitter
                  : sr_is_word(p, "circular") ? &l->circular
                  : sr_is_word(p, "orient") ? &l->orient
                  : sr_is_word(p, "area_illumination") ? &l->area_illumination : 0;
        if (sr_is_word(p, "area_light")) {
            sr_next(p);
#if !SR_ENABLE_AREA_LIGHTS
            return sr_fail_at(p, SR_ERR_UNSUPPORTED, ln, cl,
                              "area lights were compiled out (SR_ENABLE_AREA_LIGHTS=0)", "", "");
#endif
            SR_TRY(sr_parse_vector(p, &l->axis1));
            SR_TRY(sr_expect_punct(p, ','));
            SR_TRY(sr_parse_vector(p, &l->axis2));
            SR_TRY(sr_expect_punct(p, ','));
            SR_TRY(sr_parse_int(p, 1, SR_MAX_AREA_SIZE, "area_light size", &l->n1));
            SR_TRY(sr_expect_punct(p, ','));
            SR_TRY(sr_parse_int(p, 1, SR_MAX_AREA_SIZE, "area_light size", &l->n2));
            l->area = 1;
        } else if (sr_is_word(p, "adaptive")) {
            sr_next(p);
            SR_TRY(sr_parse_int(p, 0, 16, "adaptive level", &l->adaptive));
        } else if (flag) {
            if (!l->area)       /* POV-Ray warns even when area_light follows */
                sr_light_warn_not_area(p, l, flag, ln, cl);
            if (flag == &l->circular) {
                circ_line = ln;
                circ_col = cl;
            }
            sr_next(p);
            /* only area_illumination takes a value; POV-Ray refuses one
             * after jitter, circular or orient (the next item check does) */
            if (flag == &l->area_illumination)
                SR_TRY(sr_parse_bool_opt(p, flag));
            else
                *flag = 1;
        } else if (sr_is_word(p, "shadowless")) {
            sr_next(p);
            l->shadowless = 1;
        } else if (sr_is_word(p, "fade_distance")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &l->fade_distance));
            if (l->fade_distance < 0)
                return sr_fail_at(p, SR_ERR_RANGE, ln, cl, "fade_distance must not be negative", "", "");
        } else if (sr_is_word(p, "fade_power")) {
            sr_next(p);
            SR_TRY(sr_parse_float(p, &l->fade_power));
            if (l->fade_power < 0 || l->fade_power > SR_R(64))
                return sr_fail_at(p, SR_ERR_RANGE, ln, cl, "fade_power must be in 0..64", "", "");
        } else if (sr_is_word(p, "translate")) {
            sr_vec3 t;
            p->item_line = ln;
            p->item_col = cl;
            sr_next(p);
            SR_TRY(sr_parse_vector(p, &t));
            SR_TRY(sr_v3_op(p, &l->pos, '+', t));
        } else {
            return sr_unsupported_word(p, "a light_source item or '}'");
        }
    }
    SR_TRY(sr_light_check(p, l, circ_line, circ_col));
    sr_next(p);
    sr_leave(p);
    return 0;
}

/* ---- objects ----------------------------------------------------------- */

static void sr_sort2(sr_real *a, sr_real *b)
{
    if (*a > *b) {
        sr_real t = *a;
        *a = *b;
        *b = t;
    }
}

int sr_apply_translate(sr_parser *p, sr_object *o, sr_vec3 t)
{
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        return sr_v3_op(p, &o->g.sphere.centre, '+', t);
    case SR_OBJ_PLANE: {
        sr_vec3 n = o->g.plane.normal;
        sr_real d;
        SR_TRY(sr_v3_op(p, &n, '*', t));
        d = n.x;
        SR_TRY(sr_xop(p, &d, '+', n.y));
        SR_TRY(sr_xop(p, &d, '+', n.z));
        return sr_xop(p, &o->g.plane.dist, '+', d);
    }
    case SR_OBJ_TRANSFORMED: /* made at the object's end (parse_transform.c) */
        break;
    case SR_OBJ_BOX:
        SR_TRY(sr_v3_op(p, &o->g.box.lo, '+', t));
        return sr_v3_op(p, &o->g.box.hi, '+', t);
    case SR_OBJ_DISC:
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
        return sr_shape_translate(p, o, t);
    }
    return 0;
}

int sr_apply_scale(sr_parser *p, sr_object *o, sr_real s)
{
    sr_vec3 sv = sr_v3(s, s, s);
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        SR_TRY(sr_v3_op(p, &o->g.sphere.centre, '*', sv));
        SR_TRY(sr_xop(p, &o->g.sphere.radius, '*', sr_abs(s)));
        if (!(o->g.sphere.radius > 0))
            return sr_fail(p, SR_ERR_RANGE, "scaled sphere radius is too small", SR_PARSE_RANGE_TEXT, "");
        return 0;
    case SR_OBJ_PLANE:
        /* n.p = d and p' = s p give n.p' = s d, for either sign of s */
        return sr_xop(p, &o->g.plane.dist, '*', s);
    case SR_OBJ_BOX:
        SR_TRY(sr_v3_op(p, &o->g.box.lo, '*', sv));
        SR_TRY(sr_v3_op(p, &o->g.box.hi, '*', sv));
        sr_sort2(&o->g.box.lo.x, &o->g.box.hi.x);
        sr_sort2(&o->g.box.lo.y, &o->g.box.hi.y);
        sr_sort2(&o->g.box.lo.z, &o->g.box.hi.z);
        return 0;
    case SR_OBJ_DISC:
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
        return sr_shape_scale(p, o, s);
    case SR_OBJ_TRANSFORMED: /* made at the object's end (parse_transform.c) */
        break;
    }
    return 0;
}

/* An object's pigment { } or texture { } block over pig[5] (and, for a
 * texture, its finish): the object takes the colour, which must be opaque. */
static int sr_parse_object_colour(sr_parser *p, sr_obj_node *n, sr_real pig[5], int texture)
{
    sr_next(p);
    if (texture)
        SR_TRY(sr_parse_texture_block(p, pig, &n->mat.pattern, &n->mat.finish));
    else
        SR_TRY(sr_parse_pigment_block(p, pig, &n->mat.pattern));
    n->own_pattern = 0;      /* shared with its declaration until a transform moves it */
    n->mat.pigment = sr_rgb3(pig[0], pig[1], pig[2]);
    n->mat.filter = n->mat.transmit = 0;
    if (n->mat.pattern || (pig[3] == 0 && pig[4] == 0))
        return 0;
#if SR_ENABLE_TRANSPARENCY
    /* a plain pigment's filter and transmit (transparency.c); a later
     * texture { } is a layer over this one, which an opaque layer hides
     * and a transparent one would not */
    n->mat.filter = pig[3];
    n->mat.transmit = pig[4];
    return 0;
#else
    return sr_fail_at(p, SR_ERR_UNSUPPORTED, p->item_line, p->item_col,
                      "transparent pigments (filter, transmit) were compiled out (SR_ENABLE_TRANSPARENCY=0)",
                      "", "");
#endif
}

#if SR_ENABLE_PATTERNS
/* An object's translate or scale moves the pattern it already has (POV-Ray
 * transforms an object's texture with it): on the object's own copy. */
static int sr_move_pattern(sr_parser *p, sr_obj_node *n, sr_vec3 v, int scale)
{
    sr_pattern *own;
    if (!n->mat.pattern)
        return 0;
    if (!n->own_pattern) {
        own = sr_pattern_copy(p, n->mat.pattern);
        if (!own)
            return -1;
        n->mat.pattern = own;
        n->own_pattern = 1;
    }
    own = (sr_pattern *)(uintptr_t)n->mat.pattern;
    if ((scale ? sr_pattern_scale(own, v) : sr_pattern_translate(own, v)) < 0)
        return sr_fail_at(p, SR_ERR_RANGE, p->item_line, p->item_col, "pattern transform out of range",
                          SR_FIXED ? " (fixed point: a pattern scaled down by at most 1/256)" : "", "");
    return 0;
}

/* ... and turns it with a rotate */
static int sr_turn_pattern(sr_parser *p, sr_obj_node *n, sr_vec3 degrees)
{
    sr_pattern *own;
    if (!n->own_pattern) {
        own = sr_pattern_copy(p, n->mat.pattern);
        if (!own)
            return -1;
        n->mat.pattern = own;
        n->own_pattern = 1;
    }
    own = (sr_pattern *)(uintptr_t)n->mat.pattern;
    if (sr_pattern_rotate(own, degrees) < 0)
        return sr_fail_at(p, SR_ERR_RANGE, p->item_line, p->item_col, "pattern transform out of range", "", "");
    return 0;
}
#endif

/* A transform item (SR_XI_*) moves the pattern the object has. */
int sr_node_move_pattern(sr_parser *p, sr_obj_node *n, int kind, sr_vec3 arg)
{
#if SR_ENABLE_PATTERNS
    if (!n->mat.pattern)
        return 0;
    if (kind == SR_XI_TRANSLATE || kind == SR_XI_SCALE)
        return sr_move_pattern(p, n, arg, kind == SR_XI_SCALE);
    if (kind == SR_XI_ROTATE)
        return sr_turn_pattern(p, n, arg);
    return sr_fail_at(p, SR_ERR_UNSUPPORTED, p->item_line, p->item_col,
                      "matrix and transform on an object with a pattern pigment are not "
                      "supported (rotate, scale and translate are)", "", "");
#else
    (void)p, (void)n, (void)kind, (void)arg;
    return 0;
#endif
}

/* One modifier of an object (the current token starts it). */
int sr_parse_object_modifier(sr_parser *p, sr_obj_node *n)
{
    p->item_line = p->tok.line;
    p->item_col = p->tok.col;
    {
        if (sr_is_word(p, "pigment") || sr_is_word(p, "finish") || sr_is_word(p, "texture"))
            n->tex_owner = -1;       /* its own texture: a group's does not replace it */
        if (sr_is_word(p, "pigment")) {
            sr_real pig[5];
            pig[0] = n->mat.pigment.r;
            pig[1] = n->mat.pigment.g;
            pig[2] = n->mat.pigment.b;
            pig[3] = n->mat.filter;
            pig[4] = n->mat.transmit;
            SR_TRY(sr_parse_object_colour(p, n, pig, 0));
        } else if (sr_is_word(p, "finish")) {
            sr_next(p);
            SR_TRY(sr_parse_finish_block(p, &n->mat.finish));
        } else if (sr_is_word(p, "texture")) {
            /* POV-Ray: each texture { } is a new layer that starts from the
             * default texture (black pigment, default finish), laid over
             * what the object had; pigment and finish after it change that
             * top layer. Every layer is opaque (transparent pigments are
             * refused), so the top layer hides the ones under it: the
             * object shows the last texture alone. */
            sr_real pig[5];
            sr_start_pigment(p, pig, &n->mat.pattern);
            sr_start_finish(p, &n->mat.finish);
            SR_TRY(sr_parse_object_colour(p, n, pig, 1));
            if (n->textured && (n->mat.filter != 0 || n->mat.transmit != 0))
                return sr_fail_at(p, SR_ERR_UNSUPPORTED, p->item_line, p->item_col,
                                  "a transparent texture layered over another is not supported "
                                  "(only the top layer is shown)", "", "");
            n->textured = 1;
        } else if (sr_is_transform_word(p)) {
            int kind;
            sr_vec3 arg;
            SR_TRY(sr_parse_object_transform(p, n, &kind, &arg));
            /* POV-Ray transforms an object's texture with it */
            SR_TRY(sr_node_move_pattern(p, n, kind, arg));
        } else if (sr_is_word(p, "no_shadow")) {
            sr_next(p);
            n->obj.no_shadow = 1;
        } else if (sr_is_word(p, "hollow")) {
            /* POV-Ray: hollow lets media and fog inside the object; the
             * subset renders neither, so it changes no pixel */
            int on = 1;
            sr_next(p);
            SR_TRY(sr_parse_bool_opt(p, &on));
        } else if (sr_is_word(p, "inverse")) {
            sr_next(p);
            n->inverse = !n->inverse;
        } else {
            return sr_unsupported_word(p, "an object modifier or '}'");
        }
    }
    return 0;
}

static int sr_parse_object_modifiers(sr_parser *p, sr_obj_node *n)
{
    while (!sr_is_punct(p, '}'))
        SR_TRY(sr_parse_object_modifier(p, n));
    return 0;
}

static int sr_parse_object(sr_parser *p, sr_obj_type type)
{
    sr_obj_node *n;
    int line = p->tok.line, col = p->tok.col;
    n = (sr_obj_node *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n);
    if (!n)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    if (p->nobjects >= 65535)
        return sr_fail(p, SR_ERR_LIMIT, "more than 65535 objects", "", "");
    n->obj.type = (uint8_t)type;
    n->obj.line = line;
    {
        /* POV-Ray's default pigment is black, or #default's */
        sr_real pig[5];
        sr_start_pigment(p, pig, &n->mat.pattern);
        n->mat.pigment = sr_rgb3(pig[0], pig[1], pig[2]);
        n->mat.filter = n->mat.pattern ? 0 : pig[3];
        n->mat.transmit = n->mat.pattern ? 0 : pig[4];
    }
    sr_start_finish(p, &n->mat.finish);
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    switch (type) {
    case SR_OBJ_SPHERE:
        SR_TRY(sr_parse_vector(p, &n->obj.g.sphere.centre));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_float(p, &n->obj.g.sphere.radius));
        if (!(n->obj.g.sphere.radius > 0))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "sphere radius must be positive", "", "");
        break;
    case SR_OBJ_PLANE: {
        sr_vec3 nv;
        sr_real d, len;
        SR_TRY(sr_parse_vector(p, &nv));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_float(p, &d));
        len = sr_v3_len(nv);
        if (!(len > 0))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "plane normal must not be zero", "", "");
        /* POV-Ray normalises the normal and keeps the distance as given:
         * plane { <0,2,0>, 1 } is the plane y = 1 (measured) */
        n->obj.g.plane.normal = sr_v3_norm(nv);
        n->obj.g.plane.dist = d;
        break;
    }
    case SR_OBJ_TRANSFORMED:     /* not a keyword */
        break;
    case SR_OBJ_BOX: {
        sr_vec3 a, b;
        SR_TRY(sr_parse_vector(p, &a));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_vector(p, &b));
        sr_sort2(&a.x, &b.x);
        sr_sort2(&a.y, &b.y);
        sr_sort2(&a.z, &b.z);
        n->obj.g.box.lo = a;
        n->obj.g.box.hi = b;
        break;
    }
    case SR_OBJ_DISC:        /* parse_shape.c reads these */
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
        break;
    }
    SR_TRY(sr_parse_object_modifiers(p, n));
    SR_TRY(sr_finish_object_transform(p, n));
    sr_next(p);
    sr_leave(p);
    sr_append_object(p, n);
    return 0;
}

void sr_append_object(sr_parser *p, sr_obj_node *n)
{
    if (p->obj_tail)
        p->obj_tail->next = n;
    else
        p->obj_head = n;
    p->obj_tail = n;
    p->nobjects++;
}

/* ---- the file ---------------------------------------------------------- */

int sr_parse_object_at(sr_parser *p)
{
    if (sr_is_word(p, "sphere"))
        return sr_parse_object(p, SR_OBJ_SPHERE);
    if (sr_is_word(p, "plane"))
        return sr_parse_object(p, SR_OBJ_PLANE);
    if (sr_is_word(p, "box"))
        return sr_parse_object(p, SR_OBJ_BOX);
    if (sr_is_shape_word(p))
        return sr_parse_shape(p);
    if (sr_is_csg_word(p))
        return sr_parse_csg_statement(p);
    return sr_fail_token(p, "an object");
}

static int sr_parse_statement(sr_parser *p)
{
    if (p->tok.kind == SR_TOK_DIRECTIVE)
        return sr_parse_directive(p);
    sr_version_before_statement(p);
    if (sr_is_word(p, "camera"))
        return sr_parse_camera(p);
    if (sr_is_word(p, "light_source"))
        return sr_parse_light(p);
    if (sr_is_object_start(p))
        return sr_parse_object_at(p);
    if (sr_is_word(p, "global_settings"))
        return sr_parse_global_settings(p);
    if (sr_is_word(p, "background"))
        return sr_parse_background(p);
    if (sr_is_word(p, "fog")) {
#if SR_ENABLE_FOG
        return sr_parse_fog(p);
#else
        return sr_fail(p, SR_ERR_UNSUPPORTED, "fog was compiled out (SR_ENABLE_FOG=0)", "", "");
#endif
    }
    if (sr_is_word(p, "sky_sphere")) {
#if SR_ENABLE_PATTERNS
        return sr_parse_sky_sphere(p);
#else
        return sr_fail(p, SR_ERR_UNSUPPORTED, "sky_sphere was compiled out (SR_ENABLE_PATTERNS=0)", "", "");
#endif
    }
    return sr_unsupported_word(p, "a statement");
}

/* The lights, from their list into an array of exactly their number. */
static int sr_collect_lights(sr_parser *p)
{
    sr_context *ctx = p->ctx;
    const sr_light_node *n;
    int i = 0;
    if (!ctx->nlights)
        return 0;
    ctx->lights = (sr_light *)sr_arena_alloc(&ctx->arena, sizeof(sr_light) * (size_t)ctx->nlights);
    if (!ctx->lights)
        return sr_fail_at(p, SR_ERR_NOMEM, 0, 0, "memory block too small for the scene", "", "");
    for (n = p->light_head; n; n = n->next)
        ctx->lights[i++] = n->light;
    return 0;
}

static int sr_collect_objects(sr_parser *p)
{
    sr_context *ctx = p->ctx;
    sr_obj_node *n;
    int i = 0;
    ctx->nobjects = p->nobjects;
    ctx->nmaterials = p->nobjects;
    if (!p->nobjects)
        return 0;
    ctx->objects = (sr_object *)sr_arena_alloc(&ctx->arena, sizeof(sr_object) * (size_t)p->nobjects);
    ctx->materials = (sr_material *)sr_arena_alloc(&ctx->arena, sizeof(sr_material) * (size_t)p->nobjects);
    if (!ctx->objects || !ctx->materials)
        return sr_fail_at(p, SR_ERR_NOMEM, 0, 0, "memory block too small for the scene", "", "");
    for (n = p->obj_head; n; n = n->next, i++) {
        ctx->objects[i] = n->obj;
        ctx->objects[i].material = (uint16_t)i;
        ctx->materials[i] = n->mat;
#if SR_ENABLE_PATTERNS
        if (n->mat.pattern) {
            /* folded for the render; the colour bounds what it can give (fixed_range.c) */
            if (sr_pattern_ready(p, n->mat.pattern) < 0)
                return -1;
            ctx->materials[i].pigment = sr_pattern_bound(n->mat.pattern);
        }
#endif
    }
    return 0;
}

#if SR_ENABLE_TRANSPARENCY
/* A scene with transparent objects traces every area-light sample in
 * colour (light.c, sr_light_filter): POV-Ray's adaptive subdivision of a
 * coloured grid is not implemented, so it is refused at the light. */
static void sr_check_transparency(sr_parser *p)
{
    const sr_context *ctx = p->ctx;
    int i, any = 0;
    for (i = 0; i < ctx->nmaterials && !any; i++)
        any = !ctx->materials[i].pattern && (ctx->materials[i].filter != 0 || ctx->materials[i].transmit != 0);
    if (!any)
        return;
    for (i = 0; i < ctx->nlights; i++) {
        const sr_light *l = &ctx->lights[i];
        if (l->area && l->adaptive >= 0 && !l->shadowless) {
            sr_fail_at(p, SR_ERR_UNSUPPORTED, l->line, l->col,
                       "an adaptive area light in a scene with transparent objects is not supported "
                       "(leave out adaptive: the full grid is traced)", "", "");
            return;
        }
    }
}
#endif

/* cfg.clock, POV-Ray's +K: an optional '-', then one decimal number, read
 * as a literal in the scene would be (the same value in either maths). */
static int sr_parse_clock_value(sr_parser *p, const char *text)
{
    sr_lexer lx;
    sr_token t;
    int neg = 0;
    sr_real v;
    sr_lex_init(&lx, text, sr_strlen(text));
    sr_lex_next(&lx, &t);
    if (t.kind == SR_TOK_PUNCT && t.len == 1 && (t.text[0] == '-' || t.text[0] == '+')) {
        neg = t.text[0] == '-';
        sr_lex_next(&lx, &t);
    }
    if (t.kind != SR_TOK_NUMBER || t.overflow || sr_real_from_decimal(t.mant, t.exp10, &v) < 0)
        return -1;
    sr_lex_next(&lx, &t);
    if (t.kind != SR_TOK_EOF)
        return -1;
    p->clock = neg ? -v : v;
    p->clock_on = 1;
    return 0;
}

sr_status sr_parse_scene(sr_context *ctx, const char *text, size_t len, const char *file, sr_error *err)
{
    /* the parser's state is large (declaration table): keep it off the
     * stack, at the top of the block, released with the rest of the parse */
    sr_parser *p = (sr_parser *)sr_arena_alloc_temp(&ctx->arena, sizeof *p);
    sr_status st;
    if (!p) {
        if (err) {
            sr_strbuf sb;
            err->status = SR_ERR_NOMEM;
            err->file = file;
            err->line = err->col = 0;
            sr_sb_init(&sb, err->msg, sizeof err->msg);
            sr_sb_puts(&sb, "memory block too small for the parser");
        }
        return SR_ERR_NOMEM;
    }
    p->ctx = ctx;
    p->err = err;
    p->file = file;
    if (sr_decl_table_init(p, len) < 0) {
        sr_fail_at(p, SR_ERR_NOMEM, 0, 0, "memory block too small for the parser", "", "");
        st = p->status;
        sr_arena_release_temp(&ctx->arena);
        return st;
    }
    p->clock = 0;
    p->clock_on = 0;
    if (ctx->cfg.clock && sr_parse_clock_value(p, ctx->cfg.clock) < 0) {
        sr_fail_at(p, SR_ERR_ARG, 0, 0, "the clock value (+K) is not a number in range: ", ctx->cfg.clock,
                   SR_FIXED ? " (fixed point: -32767..32767)" : "");
        st = p->status;
        sr_arena_release_temp(&ctx->arena);
        return st;
    }
    sr_lex_init(&p->lx, text, len);
    sr_next(p);
    while (p->tok.kind != SR_TOK_EOF) {
        if (sr_parse_statement(p) < 0)
            break;
        if (p->depth != 0) {   /* a statement left a block open: cannot happen */
            sr_fail(p, SR_ERR_SYNTAX, "internal: unbalanced nesting", "", "");
            break;
        }
    }
    /* the basis (camera.c) before the end-of-file checks: POV-Ray's camera
     * warnings come while it parses */
    if (!p->failed)
        sr_camera_status(p, sr_camera_build(ctx, &p->cam, err));
    if (!p->failed)
        sr_version_finish(p);
    if (!p->failed)
        sr_collect_lights(p);
    if (!p->failed)
        sr_collect_objects(p);
#if SR_ENABLE_TRANSPARENCY
    if (!p->failed)
        sr_check_transparency(p);
#endif
    st = p->failed ? p->status : SR_OK;
    sr_arena_release_temp(&ctx->arena);   /* p is gone from here on */
    return st;
}

#else
typedef int sr_parse_scene_compiled_out;   /* ISO C: no empty translation unit */
#endif
