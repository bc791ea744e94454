/* test_parse.c - the POV-Ray 3.7 subset parser (src/parse_*.c,
 * src/keywords.c) through sr_create: every keyword of the subset, #declare
 * and reuse of each kind of value, colors.inc, expressions, and every error
 * path with its status, line:col and message.
 *
 * Values are checked in the context the parser builds (src/scene.h);
 * defaults are POV-Ray's (tests/parity/POVRAY-FACTS.md, "Finish defaults and
 * shading" and "Camera").
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "sr_test.h"
#include "parse.h"
#include "warn.h"
#include "transparency.h"

#define W 64
#define H 48

static sr_test_block blk;
static sr_error err;
static sr_context *ctx;
static char text[1 << 20];

static sr_status run_len(const char *src, size_t len)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_status st;
    cfg.width = W;
    cfg.height = H;
    cfg.gamma_milli = 1000u;
    memset(&err, 0x55, sizeof err);
    ctx = (sr_context *)&err;             /* must be overwritten */
    st = sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, src, len, "test.pov", &err);
    assert_int_equal(err.status, st);
    assert_true(memchr(err.msg, '\0', sizeof err.msg) != NULL);   /* terminated */
    if (st == SR_OK) {
        assert_non_null(ctx);
    } else {
        assert_null(ctx);
        assert_true(err.msg[0] != '\0');
        assert_string_equal(err.file, "test.pov");
    }
    return st;
}

static sr_status run(const char *src)
{
    return run_len(src, strlen(src));
}

static sr_context *ok(const char *src)
{
    sr_status st = run(src);
    if (st != SR_OK) {
        print_error("unexpected %s at %d:%d: %s\nscene: %s\n", sr_strerror(st), err.line, err.col, err.msg, src);
        fail();
    }
    return ctx;
}

/* The scene fails with status st at line:col (0 = do not check) and a
 * message containing msg. */
static void expect_err(const char *src, sr_status st, int line, int col, const char *msg)
{
    sr_status got = run(src);
    if (got != st || (line && err.line != line) || (col && err.col != col) || !strstr(err.msg, msg)) {
        print_error("scene: %s\n  got %s at %d:%d: \"%s\"\n  expected %s at %d:%d: \"...%s...\"\n", src,
                    sr_strerror(got), err.line, err.col, got == SR_OK ? "" : err.msg, sr_strerror(st), line, col, msg);
        fail();
    }
}

/* As expect_err, at the first occurrence of `at` in src ("" = the end). */
static void expect_at(const char *src, sr_status st, const char *at, const char *msg)
{
    const char *pos = *at ? strstr(src, at) : src + strlen(src), *q;
    int line = 1, col = 1;
    assert_non_null(pos);
    for (q = src; q < pos; q++) {
        if (*q == '\n') {
            line++;
            col = 1;
        } else {
            col++;
        }
    }
    expect_err(src, st, line, col, msg);
}

static double float_of(const char *expr)
{
    snprintf(text, sizeof text, "sphere { <%s, 0, 0>, 1 }", expr);
    return ok(text)->objects[0].g.sphere.centre.x;
}

static sr_vec3 vector_of(const char *expr)
{
    snprintf(text, sizeof text, "sphere { %s, 1 }", expr);
    return ok(text)->objects[0].g.sphere.centre;
}

static sr_rgb colour_of(const char *prefix, const char *expr)
{
    snprintf(text, sizeof text, "%s\nbackground { %s }", prefix, expr);
    return ok(text)->background;
}

#define ASSERT_V3(v, X, Y, Z, tol)           \
    do {                                     \
        sr_vec3 v_ = (v);                    \
        SR_ASSERT_NEAR(v_.x, (X), (tol));    \
        SR_ASSERT_NEAR(v_.y, (Y), (tol));    \
        SR_ASSERT_NEAR(v_.z, (Z), (tol));    \
    } while (0)
#define ASSERT_RGB(c, R, G, B, tol)          \
    do {                                     \
        sr_rgb c_ = (c);                     \
        SR_ASSERT_NEAR(c_.r, (R), (tol));    \
        SR_ASSERT_NEAR(c_.g, (G), (tol));    \
        SR_ASSERT_NEAR(c_.b, (B), (tol));    \
    } while (0)

/* ---- empty files and the defaults -------------------------------------- */

static void test_empty_file_is_ok(void **state)
{
    static const char *empties[] = { "", "   \n\t\n", "// just a comment\n", "/* a /* nested */ one */",
                                     "#version 3.7;", "global_settings { assumed_gamma 1.0 }" };
    size_t i;
    sr_config cfg = SR_CONFIG_DEFAULT;
    (void)state;
    cfg.width = W;
    cfg.height = H;
    for (i = 0; i < sizeof empties / sizeof empties[0]; i++) {
        ok(empties[i]);
        assert_int_equal(ctx->nobjects, 0);
        assert_int_equal(ctx->nlights, 0);
        /* the default camera */
        assert_true(ctx->cam.right.x == SR_R(1.33) && ctx->cam.up.y == 1 && ctx->cam.direction.z == 1);
        assert_int_equal(ctx->max_trace_level, 5);
        ASSERT_RGB(ctx->background, 0, 0, 0, 0);
        ASSERT_RGB(ctx->ambient_light, 1, 1, 1, 0);
        assert_int_equal(err.status, SR_OK);
        assert_string_equal(err.msg, "");
    }
    /* no text at all */
    ctx = NULL;
    assert_int_equal(sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, NULL, 0, "none.pov", &err), SR_OK);
    assert_non_null(ctx);
}

static void test_default_material(void **state)
{
    const sr_material *m;
    (void)state;
    ok("sphere { 0, 1 }");
    m = &ctx->materials[ctx->objects[0].material];
    ASSERT_RGB(m->pigment, 0, 0, 0, 0);                  /* POV-Ray's default pigment is black */
    ASSERT_RGB(m->finish.ambient, 0.1, 0.1, 0.1, 1e-7);
    SR_ASSERT_NEAR(m->finish.diffuse, 0.6, 1e-7);
    SR_ASSERT_NEAR(m->finish.brilliance, 1, 0);
    SR_ASSERT_NEAR(m->finish.phong, 0, 0);
    SR_ASSERT_NEAR(m->finish.phong_size, 40, 0);
    SR_ASSERT_NEAR(m->finish.specular, 0, 0);
    SR_ASSERT_NEAR(m->finish.roughness, 0.05, 1e-7);
    ASSERT_RGB(m->finish.reflection, 0, 0, 0, 0);
    assert_int_equal(ctx->objects[0].no_shadow, 0);
}

/* ---- expressions ------------------------------------------------------- */

static void test_arithmetic_and_precedence(void **state)
{
    (void)state;
    SR_ASSERT_NEAR(float_of("1+2*3"), 7, 0);
    SR_ASSERT_NEAR(float_of("(1+2)*3"), 9, 0);
    SR_ASSERT_NEAR(float_of("2*3+4*5"), 26, 0);
    SR_ASSERT_NEAR(float_of("10/4/5"), 0.5, 0);          /* left to right */
    SR_ASSERT_NEAR(float_of("8-2-1"), 5, 0);
    SR_ASSERT_NEAR(float_of("2*6/4"), 3, 0);
    SR_ASSERT_NEAR(float_of("-2*3"), -6, 0);
    SR_ASSERT_NEAR(float_of("2*-3"), -6, 0);
    SR_ASSERT_NEAR(float_of("2--3"), 5, 0);
    SR_ASSERT_NEAR(float_of("- -2"), 2, 0);
    SR_ASSERT_NEAR(float_of("-(2+3)"), -5, 0);
    SR_ASSERT_NEAR(float_of("+4"), 4, 0);
    SR_ASSERT_NEAR(float_of("-2-3"), -5, 0);
    SR_ASSERT_NEAR(float_of("((((7))))"), 7, 0);
    SR_ASSERT_NEAR(float_of("1.5e1"), 15, 0);
    SR_ASSERT_NEAR(float_of("1."), 1, 0);
    SR_ASSERT_NEAR(float_of(".25"), 0.25, 0);
}

static void test_functions_and_constants(void **state)
{
    (void)state;
    SR_ASSERT_NEAR(float_of("pi"), 3.14159265358979, 2e-7);
    SR_ASSERT_NEAR(float_of("sqrt(16)"), 4, 0);
    SR_ASSERT_NEAR(float_of("abs(-3.5)"), 3.5, 0);
    SR_ASSERT_NEAR(float_of("sin(pi/2)"), 1, 1e-6);
    SR_ASSERT_NEAR(float_of("cos(0)"), 1, 1e-6);
    SR_ASSERT_NEAR(float_of("sin(radians(30))"), 0.5, 1e-6);
    SR_ASSERT_NEAR(float_of("radians(180)"), 3.14159265358979, 1e-6);
    SR_ASSERT_NEAR(float_of("pow(2,10)"), 1024, 0);
    SR_ASSERT_NEAR(float_of("pow(9,0.5)"), 3, 1e-5);
    SR_ASSERT_NEAR(float_of("min(3,1)"), 1, 0);
    SR_ASSERT_NEAR(float_of("max(3,-1)"), 3, 0);
    SR_ASSERT_NEAR(float_of("image_width"), W, 0);
    SR_ASSERT_NEAR(float_of("image_height"), H, 0);
    SR_ASSERT_NEAR(float_of("image_width/image_height"), 4.0 / 3.0, 1e-7);
    SR_ASSERT_NEAR(float_of("true"), 1, 0);
    SR_ASSERT_NEAR(float_of("yes"), 1, 0);
    SR_ASSERT_NEAR(float_of("on"), 1, 0);
    SR_ASSERT_NEAR(float_of("false"), 0, 0);
    SR_ASSERT_NEAR(float_of("no"), 0, 0);
    SR_ASSERT_NEAR(float_of("off"), 0, 0);
    SR_ASSERT_NEAR(float_of("2*sqrt(abs(-9))+max(1,min(4,2))"), 8, 0);
}

static void test_vectors(void **state)
{
    (void)state;
    ASSERT_V3(vector_of("<1,2,3>"), 1, 2, 3, 0);
    ASSERT_V3(vector_of("2*<1,2,3>"), 2, 4, 6, 0);        /* scalar * vector */
    ASSERT_V3(vector_of("<1,2,3>*2"), 2, 4, 6, 0);
    ASSERT_V3(vector_of("<2,4,6>/2"), 1, 2, 3, 0);
    ASSERT_V3(vector_of("<1,2,3>+1"), 2, 3, 4, 0);        /* a float is promoted to every component */
    ASSERT_V3(vector_of("<1,2,3>*<2,0.5,-1>"), 2, 1, -3, 0);  /* component by component */
    ASSERT_V3(vector_of("<1,2,3>-<1,1,1>"), 0, 1, 2, 0);
    ASSERT_V3(vector_of("x*3"), 3, 0, 0, 0);
    ASSERT_V3(vector_of("y"), 0, 1, 0, 0);
    ASSERT_V3(vector_of("-z"), 0, 0, -1, 0);
    ASSERT_V3(vector_of("x+y+z"), 1, 1, 1, 0);
    ASSERT_V3(vector_of("3"), 3, 3, 3, 0);
    ASSERT_V3(vector_of("<1+1, 2*3, -(4)>"), 2, 6, -4, 0);
    ASSERT_V3(vector_of("<1., .5, 2e1>"), 1, 0.5, 20, 0);
    ASSERT_V3(vector_of("-<1,-2,3>"), -1, 2, -3, 0);
}

static void test_expression_errors(void **state)
{
    (void)state;
    /* division by zero: at the '/' */
    expect_err("sphere { <1/0, 0, 0>, 1 }", SR_ERR_RANGE, 1, 12, "division by zero");
    expect_err("sphere { <0/0, 0, 0>, 1 }", SR_ERR_RANGE, 1, 12, "division by zero");
    expect_err("sphere { <1,2,3>/<1,0,1>, 1 }", SR_ERR_RANGE, 1, 17, "division by zero");
    expect_err("#declare Z = 0;\nsphere { 0, 1/Z }", SR_ERR_RANGE, 2, 14, "division by zero");
    /* out of range: a literal, and an overflowing product */
    expect_err("sphere { <1e999, 0, 0>, 1 }", SR_ERR_RANGE, 1, 11, "out of range");
    expect_err("sphere { 0,\n  1e999 }", SR_ERR_RANGE, 2, 3, "1e999");
    expect_err("sphere { <1e10*1e10, 0, 0>, 1 }", SR_ERR_RANGE, 1, 15, "out of range");
    expect_err("sphere { 0, 1e20 }", SR_ERR_RANGE, 1, 13, "out of range");
    /* functions */
    expect_err("sphere { <sqrt(-1), 0, 0>, 1 }", SR_ERR_RANGE, 1, 11, "sqrt");
    expect_err("sphere { <pow(-2, 2), 0, 0>, 1 }", SR_ERR_UNSUPPORTED, 1, 11, "pow");
    expect_err("sphere { <sin(1e7), 0, 0>, 1 }", SR_ERR_RANGE, 1, 11, "angle out of range");
    /* shapes of values */
    expect_err("sphere { <1,2>, 1 }", SR_ERR_UNSUPPORTED, 1, 10, "2-component");
    expect_err("sphere { <1,2,3,4,5,6>, 1 }", SR_ERR_SYNTAX, 1, 10, "at most 5");
    expect_err("sphere { <1,<1,2,3>,3>, 1 }", SR_ERR_SYNTAX, 1, 10, "must be numbers");
    expect_err("sphere { 0, <1,2,3> }", SR_ERR_SYNTAX, 1, 13, "expected a number");
    expect_err("#declare P = pigment { color rgb 1 }\nsphere { 0, P*2 }", SR_ERR_SYNTAX, 2, 0,
               "cannot be used in arithmetic");
    expect_err("#declare F = finish { phong 1 }\nsphere { -F, 1 }", SR_ERR_SYNTAX, 2, 10, "cannot be used in arithmetic");
    /* missing operands and parentheses */
    expect_err("sphere { <(1+2, 0, 0>, 1 }", SR_ERR_SYNTAX, 1, 15, "expected ')'");
    expect_err("sphere { <1+, 0, 0>, 1 }", SR_ERR_SYNTAX, 1, 13, "expected a number, vector or colour, found ','");
    expect_err("sphere { <1, 2, 3, 1 }", SR_ERR_SYNTAX, 1, 22, "expected '>'");
    expect_err("sphere { <max(1), 0, 0>, 1 }", SR_ERR_SYNTAX, 1, 16, "expected ','");
    expect_err("sphere { <look_at, 0, 0>, 1 }", SR_ERR_SYNTAX, 1, 11, "keyword 'look_at' cannot start an expression");
}

/* ---- colours ------------------------------------------------------------ */

static void test_colours(void **state)
{
    (void)state;
    ASSERT_RGB(colour_of("", "color rgb <1,0.5,0>"), 1, 0.5, 0, 0);
    ASSERT_RGB(colour_of("", "colour rgb <0.25,0.5,0.75>"), 0.25, 0.5, 0.75, 0);
    ASSERT_RGB(colour_of("", "rgb 0.5"), 0.5, 0.5, 0.5, 0);
    ASSERT_RGB(colour_of("", "color red 1 green 0.5"), 1, 0.5, 0, 0);
    ASSERT_RGB(colour_of("", "color blue 0.25"), 0, 0, 0.25, 0);
    /* 'color gray 0.7' is a parse error in POV-Ray 3.7 (measured) */
    expect_err("background { color gray 0.3 }", SR_ERR_SYNTAX, 1, 20, "'gray' is not a colour keyword");
    expect_err("background { color red 1 grey 0.7 }", SR_ERR_SYNTAX, 1, 26, "not a colour keyword");
    ASSERT_RGB(colour_of("", "color <0.1,0.2,0.3>"), 0.1, 0.2, 0.3, 1e-7);
    ASSERT_RGB(colour_of("", "rgb <1,0.5,0>*0.5"), 0.5, 0.25, 0, 0);   /* rgb binds over * */
    /* and over + and -: rgb <...> + 0.1 is opaque in POV-Ray (measured) */
    ASSERT_RGB(colour_of("", "rgb <0.2,0.3,0.4> + 0.1"), 0.3, 0.4, 0.5, 1e-6);
    ASSERT_RGB(colour_of("", "rgb 0.5*0.5 + 0.1"), 0.35, 0.35, 0.35, 1e-6);
    ASSERT_RGB(colour_of("", "color rgb <0.2,0.3,0.4> - 0.1"), 0.1, 0.2, 0.3, 1e-6);
    ok("sphere { 0, 1 pigment { rgb <0.2,0.3,0.4> + 0.1 } }");     /* not refused as transparent */
    expect_err("background { rgb 0.1 + rgb 0.2 }", SR_ERR_SYNTAX, 1, 24, "numeric expression");
    ASSERT_RGB(colour_of("", "rgb x"), 1, 0, 0, 0);
    ASSERT_RGB(colour_of("", "rgbf <0.2,0.4,0.6,0>"), 0.2, 0.4, 0.6, 1e-7);
    ASSERT_RGB(colour_of("", "rgbt <0.2,0.4,0.6,0>"), 0.2, 0.4, 0.6, 1e-7);
    ASSERT_RGB(colour_of("", "rgbft <0.2,0.4,0.6,0,0>"), 0.2, 0.4, 0.6, 1e-7);
    ASSERT_RGB(colour_of("", "color rgb <1,1,1> red 0.5"), 0.5, 1, 1, 0);
    ASSERT_RGB(colour_of("#declare C = rgb <0.1,0.2,0.3>;", "C"), 0.1, 0.2, 0.3, 1e-7);
    ASSERT_RGB(colour_of("#declare C = rgb <0.1,0.2,0.3>;", "color C*2"), 0.2, 0.4, 0.6, 1e-7);
    expect_err("background { rgbf <1,0,0> }", SR_ERR_SYNTAX, 1, 14, "needs more components");
}

static void test_colors_inc(void **state)
{
    const char *inc = "#include \"colors.inc\"";
    (void)state;
    /* the values of POV-Ray 3.7's colors.inc */
    ASSERT_RGB(colour_of(inc, "color Red"), 1, 0, 0, 0);
    ASSERT_RGB(colour_of(inc, "color Green"), 0, 1, 0, 0);
    ASSERT_RGB(colour_of(inc, "color Blue"), 0, 0, 1, 0);
    ASSERT_RGB(colour_of(inc, "color White"), 1, 1, 1, 0);
    ASSERT_RGB(colour_of(inc, "color Black"), 0, 0, 0, 0);
    ASSERT_RGB(colour_of(inc, "color Yellow"), 1, 1, 0, 0);
    ASSERT_RGB(colour_of(inc, "color Cyan"), 0, 1, 1, 0);
    ASSERT_RGB(colour_of(inc, "color Magenta"), 1, 0, 1, 0);
    ASSERT_RGB(colour_of(inc, "color Gray50"), 0.5, 0.5, 0.5, 0);
    ASSERT_RGB(colour_of(inc, "color Orange"), 1, 0.5, 0, 0);
    ASSERT_RGB(colour_of(inc, "color Gold"), 0.8, 0.498039, 0.196078, 1e-7);
    ASSERT_RGB(colour_of(inc, "color Aquamarine"), 0.439216, 0.858824, 0.576471, 1e-7);
    ASSERT_RGB(colour_of(inc, "Red*0.5 + Blue"), 0.5, 0, 1, 0);
    /* a #declare shadows a built-in name */
    ASSERT_RGB(colour_of("#include \"colors.inc\"\n#declare Red = rgb <0,0.25,0>;", "Red"), 0, 0.25, 0, 0);
    /* without the #include the names are not defined */
    expect_err("background { color Red }", SR_ERR_SYNTAX, 1, 20, "undeclared identifier 'Red'");
    /* Clear is rgbf 1: a clear pigment (transparency.c) */
    ok("#include \"colors.inc\"\nsphere { 0, 1 pigment { color Clear } }");
    SR_ASSERT_NEAR(ctx->materials[0].filter, 1, 0);
}

/* The built-in table (packed for small boards, src/colors_inc.c) holds, bit
 * for bit, what scanray's parser makes of POV-Ray 3.7's colors.inc itself:
 * every '#declare Name = ...;' of the file is parsed as scanray text, and
 * 'color Name' after them equals 'color Name' after #include "colors.inc".
 * Clear (rgbf 1) is left out: a background refuses its filter. */
#define SR_COLORS_INC_FILE "/usr/share/povray-3.7/include/colors.inc"
static void test_colors_inc_is_the_file(void **state)
{
    static char decls[1 << 16], name[64], expr[96];
    char line[512];
    size_t used = 0;
    int n = 0, checked = 0, i;
    FILE *f = fopen(SR_COLORS_INC_FILE, "r");
    (void)state;
    if (!f) {
        const char *ci = getenv("CI");
        print_message("no " SR_COLORS_INC_FILE " (Debian package povray-includes)\n");
        if (ci && strcmp(ci, "true") == 0)
            fail();
        skip();
    }
    while (fgets(line, sizeof line, f)) {
        size_t len = strlen(line);
        if (strncmp(line, "#declare ", 9) != 0)
            continue;
        assert_true(used + len < sizeof decls);
        memcpy(decls + used, line, len + 1);
        used += len;
    }
    fclose(f);
    /* every declared name, in the order of the file */
    for (i = 0; decls[i]; i++) {
        if ((i == 0 || decls[i - 1] == '\n') && sscanf(decls + i, "#declare %63[A-Za-z0-9_]", name) == 1) {
            sr_rgb want, got;
            n++;
            if (strcmp(name, "Colors_Inc_Temp") == 0 || strcmp(name, "Clear") == 0)
                continue;
            snprintf(expr, sizeof expr, "color %s", name);
            want = colour_of(decls, expr);
            got = colour_of("#include \"colors.inc\"", expr);
            if (memcmp(&want, &got, sizeof want) != 0) {
                print_error("%s: colors.inc gives %.9g %.9g %.9g, the built-in table %.9g %.9g %.9g\n", name,
                            (double)want.r, (double)want.g, (double)want.b, (double)got.r, (double)got.g,
                            (double)got.b);
                fail();
            }
            checked++;
        }
    }
    assert_true(checked > 0);
    assert_int_equal(checked, n - 2);      /* all but the two left out */
}

/* ---- #declare ----------------------------------------------------------- */

static void test_declare_and_reuse(void **state)
{
    const sr_material *m;
    (void)state;
    ok("#declare R = 2;\nsphere { 0, R }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 2, 0);
    ok("#declare P = <1,2,3>;\n#local Q = P*2;\nsphere { Q, 1 }");
    ASSERT_V3(ctx->objects[0].g.sphere.centre, 2, 4, 6, 0);
    ok("#declare A = 2;\n#declare B = A*3+1;\nsphere { <B,0,0>, A }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.centre.x, 7, 0);
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 2, 0);
    /* redeclaring replaces, even with another kind of value */
    ok("#declare A = 1;\n#declare A = 3;\nsphere { 0, A }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 3, 0);
    ok("#declare A = 1;\n#declare A = <4,5,6>;\nsphere { A, 1 }");
    ASSERT_V3(ctx->objects[0].g.sphere.centre, 4, 5, 6, 0);
    ok("#declare A = 1; #declare A = A + 1; sphere { 0, A }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 2, 0);
    /* pigment, finish and texture identifiers */
    ok("#declare Pig = pigment { color rgb <0.4,0.5,0.6> }\n"
       "#declare Fin = finish { phong 0.7 phong_size 20 }\n"
       "sphere { 0, 1 pigment { Pig } finish { Fin diffuse 0.3 } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 0.4, 0.5, 0.6, 1e-7);
    SR_ASSERT_NEAR(m->finish.phong, 0.7, 1e-7);
    SR_ASSERT_NEAR(m->finish.phong_size, 20, 0);
    SR_ASSERT_NEAR(m->finish.diffuse, 0.3, 1e-7);          /* overridden after the base */
    SR_ASSERT_NEAR(m->finish.ambient.r, 0.1, 1e-7);        /* untouched defaults */
    ok("#declare T = texture { pigment { color rgb <0.2,0.3,0.4> } finish { specular 0.5 roughness 0.1 } }\n"
       "sphere { 0, 1 texture { T } }\n"
       "sphere { 0, 1 texture { T finish { ambient 0.2 } } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 0.2, 0.3, 0.4, 1e-7);
    SR_ASSERT_NEAR(m->finish.specular, 0.5, 1e-7);
    SR_ASSERT_NEAR(m->finish.roughness, 0.1, 1e-7);
    SR_ASSERT_NEAR(m->finish.diffuse, 0.6, 1e-7);
    m = &ctx->materials[1];
    SR_ASSERT_NEAR(m->finish.ambient.g, 0.2, 1e-7);
    SR_ASSERT_NEAR(m->finish.specular, 0.5, 1e-7);
    /* a texture built from declared pieces */
    ok("#declare Pig = pigment { color rgb <0.9,0.8,0.7> }\n#declare Fin = finish { reflection 0.25 }\n"
       "#declare T = texture { pigment { Pig } finish { Fin } }\nplane { y, 0 texture { T } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 0.9, 0.8, 0.7, 1e-7);
    ASSERT_RGB(m->finish.reflection, 0.25, 0.25, 0.25, 0);
    /* declared values are copies: changing the name later does not change
     * what was used */
    ok("#declare R = 2;\nsphere { 0, R }\n#declare R = 5;\nsphere { 0, R }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 2, 0);
    SR_ASSERT_NEAR(ctx->objects[1].g.sphere.radius, 5, 0);
    /* 40 characters is the longest identifier (POV-Ray's limit) */
    ok("#declare A234567890123456789012345678901234567890 = 3;\n"
       "sphere { 0, A234567890123456789012345678901234567890 }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 3, 0);
}

static void test_declare_errors(void **state)
{
    (void)state;
    expect_err("#declare sphere = 1;", SR_ERR_SYNTAX, 1, 10, "cannot #declare the keyword 'sphere'");
    expect_err("#declare torus = 1;", SR_ERR_SYNTAX, 1, 10, "cannot #declare the keyword 'torus'");
    expect_err("#declare S = camera { }", SR_ERR_UNSUPPORTED, 1, 14, "declaring a camera");
    expect_err("#declare A2345678901234567890123456789012345678901 = 3;", SR_ERR_LIMIT, 1, 10, "longer than 40");
    expect_err("#declare = 3;", SR_ERR_SYNTAX, 1, 10, "an identifier after #declare");
    expect_err("#declare X 3;", SR_ERR_SYNTAX, 1, 12, "expected '='");
    expect_err("#declare X =", SR_ERR_SYNTAX, 1, 13, "found end of file");
    expect_err("#declare X = Y;", SR_ERR_SYNTAX, 1, 14, "undeclared identifier 'Y'");
    expect_err("#declare X = torus { 1, 0.5 }", SR_ERR_UNSUPPORTED, 1, 14, "unsupported keyword 'torus'");
    expect_err("sphere { 0, Undeclared_Thing }", SR_ERR_SYNTAX, 1, 13, "undeclared identifier 'Undeclared_Thing'");
}

/* ---- settings, camera, lights, objects: every keyword --------------------- */

static void test_global_settings_and_background(void **state)
{
    (void)state;
    ok("global_settings { assumed_gamma 1.0 ambient_light rgb <0.5,0.6,0.7> max_trace_level 7 adc_bailout 0.01 }\n"
       "background { color rgb <0.1,0.2,0.3> }");
    ASSERT_RGB(ctx->ambient_light, 0.5, 0.6, 0.7, 1e-7);
    assert_int_equal(ctx->max_trace_level, 7);
    SR_ASSERT_NEAR(ctx->adc_bailout, 0.01, 1e-7);
    ASSERT_RGB(ctx->background, 0.1, 0.2, 0.3, 1e-7);
    ok("background { rgb 1 }");
    ASSERT_RGB(ctx->background, 1, 1, 1, 0);
    ok("global_settings { max_trace_level 2.6 }");          /* integers are rounded */
    assert_int_equal(ctx->max_trace_level, 3);
    expect_err("global_settings { assumed_gamma 0 }", SR_ERR_RANGE, 1, 19, "assumed_gamma must be in 0.1..10");
    expect_err("global_settings { assumed_gamma 11 }", SR_ERR_RANGE, 1, 19, "assumed_gamma must be in 0.1..10");
    /* POV-Ray traces max_trace_level 0 or below as 1 (measured) and caps
     * it at 256 with a warning (test_warnings) */
    ok("global_settings { max_trace_level 0 }");
    assert_int_equal(ctx->max_trace_level, 1);
    ok("global_settings { max_trace_level -5 }");
    assert_int_equal(ctx->max_trace_level, 1);
    ok("global_settings { max_trace_level 256 }");
    assert_int_equal(ctx->max_trace_level, 256);
    ok("global_settings { max_trace_level 300 }");
    assert_int_equal(ctx->max_trace_level, 256);
    expect_err("global_settings { max_trace_level 20000 }", SR_ERR_RANGE, 1, 35, "max_trace_level out of range");
    expect_err("global_settings { adc_bailout -1 }", SR_ERR_RANGE, 1, 19, "adc_bailout");
    expect_err("global_settings { radiosity { } }", SR_ERR_UNSUPPORTED, 1, 19, "unsupported keyword 'radiosity'");
    expect_err("global_settings { phong 1 }", SR_ERR_SYNTAX, 1, 19, "keyword 'phong' is not allowed here");
}

static void test_camera_keywords(void **state)
{
    (void)state;
    ok("camera { perspective location <1,2,3> direction <0,0,2> right <1.6,0,0> up <0,1.2,0> }");
    ASSERT_V3(ctx->cam.location, 1, 2, 3, 0);
    ASSERT_V3(ctx->cam.direction, 0, 0, 2, 0);
    ASSERT_V3(ctx->cam.right, 1.6, 0, 0, 1e-7);
    ASSERT_V3(ctx->cam.up, 0, 1.2, 0, 1e-7);
    ok("camera { location <0,0,-5> look_at <0,0,0> sky <0,1,0> angle 90 aperture 0.5 blur_samples 8, 32 "
       "focal_point <0,0,5> confidence 0.95 variance 0.001 }");
    SR_ASSERT_NEAR(ctx->cam.aperture, 0.5, 0);
    assert_int_equal(ctx->cam.blur_samples, 32);            /* "min, max": the max */
    SR_ASSERT_NEAR(ctx->cam.focal_distance, 10, 1e-5);
    SR_ASSERT_NEAR(ctx->cam.direction.z, 0.665, 1e-5);
    ok("camera { blur_samples 4.4 aperture 1 }");
    assert_int_equal(ctx->cam.blur_samples, 4);
    ok("camera { direction <0,0,3> angle 0 }");            /* POV-Ray: angle 0 changes nothing */
    ASSERT_V3(ctx->cam.direction, 0, 0, 3, 0);
    expect_err("camera { angle -1 }", SR_ERR_RANGE, 1, 10, "negative camera angle");
    expect_err("camera { angle 180 }", SR_ERR_RANGE, 1, 10, "angle");
    expect_err("camera { aperture -1 }", SR_ERR_RANGE, 1, 10, "aperture");
    expect_err("camera { blur_samples -1 }", SR_ERR_RANGE, 1, 23, "blur_samples out of range");
    expect_err("camera { blur_samples 70000 }", SR_ERR_RANGE, 1, 23, "blur_samples out of range");
    /* one limit, SR_MAX_BLUR_SAMPLES = 16383, in both maths */
    ok("camera { aperture 1 blur_samples 16383 }");
    assert_int_equal(ctx->cam.blur_samples, 16383);
    ok("camera { aperture 1 blur_samples 16383, 16383 }");
    assert_int_equal(ctx->cam.blur_samples, 16383);
    expect_err("camera { blur_samples 16384 }", SR_ERR_RANGE, 1, 23, "blur_samples out of range (1..16383)");
    expect_err("camera { blur_samples 4, 16384 }", SR_ERR_RANGE, 1, 26, "blur_samples out of range (1..16383)");
    /* POV-Ray: "Illegal number of focal blur samples" for 0; min above max */
    expect_err("camera { blur_samples 0 }", SR_ERR_RANGE, 1, 23, "blur_samples out of range");
    expect_err("camera { blur_samples 8, 4 }", SR_ERR_RANGE, 1, 10, "minimum must not be larger");
    /* POV-Ray: the camera type comes first ("perspective found instead") */
    ok("camera { perspective perspective location <0,0,-1> }");
    expect_err("camera { location <0,0,-1> perspective }", SR_ERR_SYNTAX, 1, 28, "'perspective' must be the first");
    expect_err("camera { right <0,0,0> }", SR_ERR_RANGE, 1, 1, "must not be zero");
    expect_err("camera { }\ncamera { }", SR_ERR_UNSUPPORTED, 2, 1, "more than one camera");
    expect_err("camera { fisheye }", SR_ERR_UNSUPPORTED, 1, 10, "unsupported keyword 'fisheye'");
    /* orthographic: a camera type, so first; angle and focal blur with it refused */
    ok("camera { orthographic location <0,0,-1> right 4*x up 3*y }");
    expect_err("camera { location <0,0,-1> orthographic }", SR_ERR_SYNTAX, 1, 28, "'orthographic' must be the first");
    expect_err("camera { orthographic angle 40 }", SR_ERR_UNSUPPORTED, 1, 1, "angle with an orthographic camera");
    expect_err("camera { orthographic aperture 1 blur_samples 4 }", SR_ERR_UNSUPPORTED, 1, 1,
               "focal blur with an orthographic camera");
    expect_err("camera { location <0,0,0> aperture 1 blur_samples 4 focal_point <0,0,0> }", SR_ERR_RANGE, 1, 1,
               "focal_point");
    expect_err("camera { phong 1 }", SR_ERR_SYNTAX, 1, 10, "keyword 'phong' is not allowed here");
}

static void test_camera_geometry_errors(void **state)
{
    (void)state;
    /* sky parallel to the view direction: POV-Ray warns and keeps the right
     * vector (test_camera_straight_down); with right parallel too, refused */
    expect_err("\n  camera { location <0,0,0> right <0,2,0> look_at <0,5,0> }", SR_ERR_RANGE, 2, 3,
               "sky and right are both parallel");
    expect_err("camera { location <1,1,1> look_at <1,1,2> sky <0,0,-3> right z }", SR_ERR_RANGE, 1, 1,
               "both parallel");
    /* look_at at the location */
    expect_err("camera {\n location <1,2,3>\n look_at <1,2,3>\n}", SR_ERR_RANGE, 1, 1, "look_at equals its location");
    expect_err("camera { look_at 0 }", SR_ERR_RANGE, 1, 1, "look_at equals its location");
}

/* POV-Ray's rules for orient and circular (Parse_Light_Source's end and
 * Post_Process), with the warnings it gives: measured with povray 3.7 on
 * each of these lights. */
static void test_orient_and_circular_rules(void **state)
{
    const sr_light *l;
    (void)state;
    /* orient alone: made circular, warned; equal axes and sizes: no more */
    ok("light_source { <0,10,0> color rgb 1 area_light 2*x, 2*z, 4, 4 orient }");
    l = &ctx->lights[0];
    assert_true(l->orient && l->circular);
    assert_int_equal(l->warned, SR_LIGHT_WARN_ORIENT_CIRCULAR);
    /* circular orient: nothing to say */
    ok("light_source { <0,10,0> color rgb 1 area_light 2*x, 2*z, 4, 4 circular orient }");
    assert_true(ctx->lights[0].circular);
    assert_int_equal(ctx->lights[0].warned, 0);
    /* unequal axes and sizes: two warnings (the light keeps both axes; only
     * axis1's length is used when rendering) */
    ok("light_source { <0,10,0> color rgb 1 area_light x, 2*z, 3, 4 orient circular }");
    l = &ctx->lights[0];
    assert_int_equal(l->warned, SR_LIGHT_WARN_ORIENT_LENGTHS | SR_LIGHT_WARN_ORIENT_SIZES);
    ASSERT_V3(l->axis2, 0, 0, 2, 0);
    /* the same length along other directions is not a difference */
    ok("light_source { <0,10,0> color rgb 1 area_light <3,4,0>, <0,0,5>, 3, 3 orient circular }");
    assert_int_equal(ctx->lights[0].warned, 0);
    /* orient on a 1 x n grid: made circular, then the circle dropped again */
    ok("light_source { <0,10,0> color rgb 1 area_light x, 2*z, 1, 4 orient }");
    l = &ctx->lights[0];
    assert_true(l->orient);
    assert_false(l->circular);
    assert_int_equal(l->warned, SR_LIGHT_WARN_ORIENT_CIRCULAR | SR_LIGHT_WARN_ORIENT_LENGTHS |
                                SR_LIGHT_WARN_ORIENT_SIZES | SR_LIGHT_WARN_CIRCULAR_OFF);
    /* ... but an explicit circular on a 1 x n grid (or a point light) is an
     * error, at the keyword */
    expect_at("light_source { <0,10,0> color rgb 1 area_light x, z, 1, 4 circular }", SR_ERR_RANGE, "circular",
              "more than 1 point per axis");
    expect_at("light_source { <0,10,0> color rgb 1 circular }", SR_ERR_RANGE, "circular",
              "more than 1 point per axis");
    /* the keywords before area_light (or without one) are warned about */
    ok("light_source { <0,10,0> color rgb 1 orient circular area_illumination area_light x, x, 3, 3 }");
    l = &ctx->lights[0];
    assert_true(l->orient && l->circular && l->area_illumination);
    assert_int_equal(l->warned, SR_LIGHT_WARN_ORIENT_NOT_AREA | SR_LIGHT_WARN_CIRCULAR_NOT_AREA |
                                SR_LIGHT_WARN_ILLUM_NOT_AREA);
    ok("light_source { <0,10,0> color rgb 1 area_illumination }");
    assert_int_equal(ctx->lights[0].warned, SR_LIGHT_WARN_ILLUM_NOT_AREA);
}

static void test_light_keywords(void **state)
{
    const sr_light *l;
    (void)state;
    ok("light_source { <1,2,3>, color rgb <0.5,0.6,0.7> translate <1,0,0> }");
    l = &ctx->lights[0];
    ASSERT_V3(l->pos, 2, 2, 3, 0);
    ASSERT_RGB(l->colour, 0.5, 0.6, 0.7, 1e-7);
    assert_false(l->area);
    assert_false(l->shadowless);
    ok("light_source { <0,10,0> rgb 1 area_light <4,0,0>, <0,0,2>, 5, 3 adaptive 1 jitter circular orient "
       "fade_distance 5 fade_power 2 }");
    l = &ctx->lights[0];
    assert_true(l->area);
    assert_int_equal(l->n1, 5);
    assert_int_equal(l->n2, 3);
    ASSERT_V3(l->axis1, 4, 0, 0, 0);
    ASSERT_V3(l->axis2, 0, 0, 2, 0);
    assert_int_equal(l->adaptive, 1);
    assert_true(l->jitter && l->circular && l->orient);
    SR_ASSERT_NEAR(l->fade_distance, 5, 0);
    SR_ASSERT_NEAR(l->fade_power, 2, 0);
    /* area_illumination takes an optional boolean; jitter, circular and
     * orient take none (POV-Ray: "No matching } in 'light_source', float
     * function 'on' found instead") */
    ok("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 2 area_illumination off }");
    l = &ctx->lights[0];
    assert_false(l->jitter || l->circular || l->orient || l->area_illumination);
    ok("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 2 area_illumination }");
    assert_true(ctx->lights[0].area_illumination);
    expect_at("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 2 jitter off }", SR_ERR_SYNTAX, "off",
              "not allowed here");
    expect_at("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 2 circular 0 }", SR_ERR_SYNTAX, "0 }",
              "");
    expect_at("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 2 orient on }", SR_ERR_SYNTAX, "on }",
              "not allowed here");
    assert_int_equal(l->adaptive, -1);                      /* no adaptive: the full grid */
    ok("light_source { <0,10,0> color rgb 1 shadowless }\nlight_source { <0,10,0> color rgb 1 }");
    assert_int_equal(ctx->nlights, 2);
    assert_true(ctx->lights[0].shadowless);
    assert_false(ctx->lights[1].shadowless);
    ok("light_source { <0,10,0> color rgb 1 area_light x, z, 2.5, 2 }");  /* sizes are rounded */
    assert_int_equal(ctx->lights[0].n1, 3);
    ok("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 2 area_illumination }");
    assert_true(ctx->lights[0].area_illumination);
    /* POV-Ray takes area_illumination with adaptive: the shadow fraction is
     * adaptive, the shading uses every sample */
    ok("light_source { <0,10,0> color rgb 1 area_light x, z, 3, 3 adaptive 1 area_illumination }");
    assert_true(ctx->lights[0].area_illumination);
    assert_int_equal(ctx->lights[0].adaptive, 1);
    expect_at("light_source { <0,10,0> color rgb 1 area_light x, z, 0, 2 }", SR_ERR_RANGE, "0, 2",
               "area_light size out of range");
    expect_at("light_source { <0,10,0> color rgb 1 area_light x, z, 2, 258 }", SR_ERR_RANGE, "258",
               "area_light size out of range");
    expect_err("light_source { <0,10,0> color rgb 1 adaptive 17 }", SR_ERR_RANGE, 1, 46, "adaptive level out of range");
    expect_err("light_source { <0,10,0> color rgb 1 area_light x, z, 130, 2 adaptive 0 }", SR_ERR_LIMIT, 0, 0,
               "SR_MAX_ADAPTIVE_SIZE");
    expect_err("light_source { <0,10,0> color rgb 1 fade_power 65 }", SR_ERR_RANGE, 1, 37, "fade_power");
    expect_err("light_source { <0,10,0> color rgb 1 fade_distance -1 }", SR_ERR_RANGE, 1, 37, "fade_distance");
    expect_err("light_source { <0,10,0> color rgb 1 spotlight }", SR_ERR_UNSUPPORTED, 1, 37,
               "unsupported keyword 'spotlight'");
    expect_err("light_source { <0,10,0> }", SR_ERR_SYNTAX, 1, 25, "found '}'");
    {
        size_t n = 0;
        int i;
        for (i = 0; i < SR_MAX_LIGHTS + 1; i++)
            n += (size_t)snprintf(text + n, sizeof text - n, "light_source { <0,%d,0> color rgb 1 }\n", i + 1);
        expect_err(text, SR_ERR_LIMIT, SR_MAX_LIGHTS + 1, 1, "more light sources than SR_MAX_LIGHTS");
    }
}

static void test_object_and_finish_keywords(void **state)
{
    const sr_material *m;
    (void)state;
    ok("sphere { <1,2,3>, 0.5 pigment { color rgb <0.1,0.2,0.3> } "
       "finish { ambient 0.2 diffuse 0.7 brilliance 2 phong 0.8 phong_size 60 specular 0.4 roughness 0.02 "
       "reflection 0.3 } no_shadow }");
    m = &ctx->materials[0];
    ASSERT_V3(ctx->objects[0].g.sphere.centre, 1, 2, 3, 0);
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 0.5, 0);
    assert_int_equal(ctx->objects[0].no_shadow, 1);
    ASSERT_RGB(m->pigment, 0.1, 0.2, 0.3, 1e-7);
    ASSERT_RGB(m->finish.ambient, 0.2, 0.2, 0.2, 1e-7);
    SR_ASSERT_NEAR(m->finish.diffuse, 0.7, 1e-7);
    SR_ASSERT_NEAR(m->finish.brilliance, 2, 0);
    SR_ASSERT_NEAR(m->finish.phong, 0.8, 1e-7);
    SR_ASSERT_NEAR(m->finish.phong_size, 60, 0);
    SR_ASSERT_NEAR(m->finish.specular, 0.4, 1e-7);
    SR_ASSERT_NEAR(m->finish.roughness, 0.02, 1e-7);
    ASSERT_RGB(m->finish.reflection, 0.3, 0.3, 0.3, 1e-7);
    /* ambient and reflection take colours; reflection its 3.5 block form */
    ok("plane { <0,1,0>, -1 finish { ambient rgb <0.1,0.2,0.3> reflection rgb <0.5,0.25,0> } }\n"
       "box { <0,0,0>, <1,1,1> finish { reflection { 0.4 } } }\n"
       "box { <0,0,0>, <1,1,1> texture { pigment { color red 1 } finish { phong 1 } } }");
    ASSERT_RGB(ctx->materials[0].finish.ambient, 0.1, 0.2, 0.3, 1e-7);
    ASSERT_RGB(ctx->materials[0].finish.reflection, 0.5, 0.25, 0, 0);
    SR_ASSERT_NEAR(ctx->objects[0].g.plane.dist, -1, 0);
    ASSERT_RGB(ctx->materials[1].finish.reflection, 0.4, 0.4, 0.4, 1e-7);
    ASSERT_RGB(ctx->materials[2].pigment, 1, 0, 0, 0);
    SR_ASSERT_NEAR(ctx->materials[2].finish.phong, 1, 0);
    assert_int_equal(ctx->nobjects, 3);
    /* later blocks override earlier ones, item by item */
    ok("sphere { 0, 1 pigment { color rgb 1 } finish { phong 1 } pigment { color rgb <0,0.5,0> } "
       "finish { diffuse 0.1 } }");
    ASSERT_RGB(ctx->materials[0].pigment, 0, 0.5, 0, 0);
    SR_ASSERT_NEAR(ctx->materials[0].finish.phong, 1, 0);
    SR_ASSERT_NEAR(ctx->materials[0].finish.diffuse, 0.1, 1e-7);
    /* finish ranges */
    expect_err("sphere { 0, 1 finish { roughness 0 } }", SR_ERR_RANGE, 1, 24, "roughness");
    /* down to finish.inc's Glossy (0.0001, an exponent of 10000) */
    ok("sphere { 0, 1 finish { specular 1 roughness 0.0001 } }");
    SR_ASSERT_NEAR(ctx->materials[0].finish.roughness, 0.0001, 1e-9);
    expect_err("sphere { 0, 1 finish { roughness 0.00009 } }", SR_ERR_RANGE, 1, 24, "at least 0.0001");
    expect_err("sphere { 0, 1 finish { brilliance -1 } }", SR_ERR_RANGE, 1, 24, "brilliance");
    expect_err("sphere { 0, 1 finish { phong_size -1 } }", SR_ERR_RANGE, 1, 24, "phong_size");
    expect_err("sphere { 0, 1 finish { metallic } }", SR_ERR_UNSUPPORTED, 1, 24, "unsupported keyword 'metallic'");
    expect_err("sphere { 0, 1 finish { reflection { 0.5 metallic } } }", SR_ERR_UNSUPPORTED, 1, 41, "metallic");
    expect_err("sphere { 0, 1 pigment { checker turbulence 1 } }", SR_ERR_UNSUPPORTED, 1, 33,
               "supported on the noise patterns only");
    expect_err("sphere { 0, 1 texture { normal { bumps } } }", SR_ERR_UNSUPPORTED, 1, 25, "unsupported keyword 'normal'");
    expect_err("sphere { 0, 1 inverse 2 }", SR_ERR_SYNTAX, 1, 23, "");   /* inverse takes no value */
    expect_err("sphere { 0, 1 look_at 0 }", SR_ERR_SYNTAX, 1, 15, "keyword 'look_at' is not allowed here");
    expect_err("sphere { 0, 1 scale 0 }", SR_ERR_RANGE, 1, 21, "scale by zero");
    expect_err("sphere { 0, 1e14 scale 1e14 }", SR_ERR_RANGE, 0, 0, "out of range");
    expect_err("box { 0, 1e14 translate <1e15,0,0> }", SR_ERR_RANGE, 0, 0, "out of range");
}

/* Each keyword of the subset in a place where it is accepted. */
static void test_every_keyword_is_known(void **state)
{
    static const char *const kw[] = {
        "abs", "adaptive", "adc_bailout", "ambient", "ambient_light", "angle", "aperture", "area_illumination",
        "area_light", "assumed_gamma", "background", "blue", "blur_samples", "box", "brilliance", "camera",
        "circular", "color", "colour", "confidence", "cos", "diffuse", "direction", "fade_distance",
        "fade_power", "false", "filter", "finish", "focal_point", "global_settings", "gray", "green", "grey",
        "image_height", "image_width", "jitter", "light_source", "location", "look_at", "max",
        "matrix", "max_trace_level", "min", "no", "no_shadow", "off", "on", "orient", "perspective", "phong",
        "phong_size", "pi", "pigment", "plane", "pow", "radians", "red", "reflection", "rgb", "rgbf", "rgbft",
        "rgbt", "right", "rotate", "roughness", "scale", "shadowless", "sin", "sky", "specular", "sphere", "sqrt",
        "texture", "transform", "translate", "transmit", "true", "up", "variance", "x", "y", "yes", "z",
        /* shapes (parse_shape.c) */
        "cone", "cylinder", "disc", "inside_vector", "mesh", "open", "smooth_triangle", "triangle",
        /* CSG and objects (parse_csg.c) */
        "union", "merge", "intersection", "difference", "object", "hollow", "inverse",
    };
    static const char *const not_kw[] = { "torus", "Red", "foo", "spheres", "sphere_", "Sphere", "rgbx", "" };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof kw / sizeof kw[0]; i++) {
        assert_true(sr_is_known_keyword(kw[i], strlen(kw[i])));
        assert_false(sr_is_unsupported_keyword(kw[i], strlen(kw[i])));
    }
    for (i = 0; i < sizeof not_kw / sizeof not_kw[0]; i++)
        assert_false(sr_is_known_keyword(not_kw[i], strlen(not_kw[i])));
    /* POV-Ray keywords outside the subset are recognised as such */
    assert_true(sr_is_unsupported_keyword("torus", 5));
    assert_true(sr_is_unsupported_keyword("crackle", 7));
    assert_true(sr_is_known_keyword("turbulence", 10));   /* the noise patterns' */
    assert_true(sr_is_unsupported_keyword("quadric", 7));
    assert_true(sr_is_unsupported_keyword("clipped_by", 10));
    assert_true(sr_is_unsupported_keyword("spotlight", 9));
    assert_false(sr_is_unsupported_keyword("tor", 3));
    /* and one scene that uses all of them */
    ok("#version 3.7;\n#include \"colors.inc\"\n"
       "global_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 5 adc_bailout 1/255 }\n"
       "background { color red 0 green 0 blue 0 }\n"
       "camera { perspective location <0,2,-5> look_at <0,1,0> sky y right x*image_width/image_height up y "
       "direction z angle 60 aperture 0 blur_samples 1 focal_point <0,1,0> confidence 0.9 variance 0 }\n"
       "light_source { <0,5,-5> colour rgb 1 area_light x, z, 2, 2 adaptive 0 jitter circular orient "
       "area_illumination false shadowless fade_distance 10 fade_power 1 translate <0,1,0> }\n"
       "sphere { <0,1,0>, 1 pigment { color rgbf <1,0,0,0> } finish { ambient 0.1 diffuse 0.6 brilliance 1 "
       "phong 0 phong_size 40 specular 0 roughness 0.05 reflection 0 } scale 1 translate 0 no_shadow }\n"
       "box { <-1,0,-1>, <1,0.1,1> texture { pigment { rgbt <1,1,1,0> } finish { } } }\n"
       "plane { y, 0 pigment { rgbft <1,1,1,0,0> color red 0.5 filter 0 transmit 0 } }\n"
       "sphere { <abs(-1), sqrt(4)*sin(0)+cos(0), max(min(1,2),pow(1,2))>, radians(pi) + (true - false) * off }\n"
       "disc { 0, y, 1, 0.5 } cylinder { 0, y, 1 open } cone { 0, 1, y, 0 } triangle { 0, x, y }\n"
       "smooth_triangle { 0, y, x, y, z, y } mesh { triangle { 0, x, z } inside_vector y }\n");
}

/* Every POV-Ray 3.7 reserved word below (object modifiers, spotlight
 * items, 3.7's srgb colours, float/vector functions, built-in identifiers)
 * is either in the subset or known to be outside it (src/keywords.c), so
 * valid POV-Ray outside the subset is SR_ERR_UNSUPPORTED "unsupported
 * keyword '...'", never a typo's SR_ERR_SYNTAX "unknown keyword". */
static void test_povray_keywords_are_recognised(void **state)
{
    static const char *const pov37[] = {
        "bounded_by", "double_illuminate", "no_image", "no_reflection", "no_radiosity", "inverse", "open",
        "sturm", "sphere_sweep", "ovus", "radius", "falloff", "tightness", "srgb", "srgbf", "srgbt", "srgbft",
        "acos", "asin", "degrees", "int", "div", "vlength", "vnormalize", "vdot", "vcross", "vrotate", "clock",
        "frame_number", "max_intersections", "ultra_wide_angle", "uv_mapping", "cutaway_textures",
        "max_gradient", "accuracy", "threshold", "strength",
    };
    size_t i;
    int missing = 0;
    (void)state;
    for (i = 0; i < sizeof pov37 / sizeof pov37[0]; i++) {
        size_t n = strlen(pov37[i]);
        if (!sr_is_known_keyword(pov37[i], n) && !sr_is_unsupported_keyword(pov37[i], n)) {
            print_error("POV-Ray 3.7 keyword '%s' is neither known nor known-unsupported\n", pov37[i]);
            missing++;
        }
    }
    assert_int_equal(missing, 0);
    expect_err("sphere { 0, 1 no_image }", SR_ERR_UNSUPPORTED, 1, 15, "unsupported keyword 'no_image'");
}

/* ---- error paths, with positions -------------------------------------- */

static void test_unsupported_keyword_position(void **state)
{
    (void)state;
    expect_err("#version 3.7;\n"
               "camera { location <0,0,-5> look_at 0 }\n"
               "light_source { <0,5,-5> color rgb 1 }\n"
               "sphere { 0, 1 pigment { color rgb 1 } }\n"
               "// a comment\n"
               "torus { 1, 0.25 }\n",
               SR_ERR_UNSUPPORTED, 6, 1, "unsupported keyword 'torus'");
    expect_err("intersection { sphere { 0, 1 } }", SR_ERR_UNSUPPORTED, 1, 1, "unsupported keyword 'intersection'");
    expect_err("   \n\n\t  lathe { 2, <0, 0>, <1, 1> }", SR_ERR_UNSUPPORTED, 3, 4, "unsupported keyword 'lathe'");   /* cylinder is in the subset now */
    expect_err("sphere { 0, 1 }\nfoo", SR_ERR_SYNTAX, 2, 1, "unknown keyword 'foo'");
    expect_err("phong 1", SR_ERR_SYNTAX, 1, 1, "keyword 'phong' is not allowed here");
    expect_err("sphere { 0, 1 } }", SR_ERR_SYNTAX, 1, 17, "found '}'");
    expect_err("42", SR_ERR_SYNTAX, 1, 1, "expected a statement");
}

static void test_missing_braces(void **state)
{
    (void)state;
    expect_err("sphere { <0,0,0>, 1\n", SR_ERR_SYNTAX, 2, 1, "found end of file");
    expect_at("camera { location <0,0,0>", SR_ERR_SYNTAX, "", "found end of file");
    expect_err("sphere <0,0,0>, 1 }", SR_ERR_SYNTAX, 1, 8, "expected '{', found '<'");
    expect_err("sphere { 0, 1 pigment { color rgb 1 }", SR_ERR_SYNTAX, 1, 38, "found end of file");
    expect_err("sphere { 0, 1 pigment color rgb 1 } }", SR_ERR_SYNTAX, 1, 23, "expected '{'");
    expect_err("background { color rgb 1 ", SR_ERR_SYNTAX, 1, 26, "expected '}'");
    expect_err("global_settings { max_trace_level 5", SR_ERR_SYNTAX, 1, 36, "found end of file");
    expect_err("sphere { 0 1 }", SR_ERR_SYNTAX, 1, 12, "expected ','");
}

static void test_unterminated_comment_and_string(void **state)
{
    (void)state;
    /* the error is at the comment's start or at the end of the file where it
     * was found open - either is a fair place to point */
    expect_err("sphere { 0, 1 }\n/* open\n", SR_ERR_SYNTAX, 0, 0, "unterminated /* comment");
    assert_true((err.line == 2 && err.col == 1) || (err.line == 3 && err.col == 1));
    expect_err("sphere { 0, /* open", SR_ERR_SYNTAX, 0, 0, "unterminated /* comment");
    /* an unterminated string at the statement level: at its quote */
    expect_err("sphere { 0, 1 }\n  \"abc", SR_ERR_SYNTAX, 2, 3, "unterminated string");
}

/* A lexer error (an unterminated string or comment) met where the parser
 * expects something else - #include's file name, #declare's name, inside
 * finish { } and texture { } - keeps the lexer's message and position
 * ("unterminated string" at its quote), not "expected ..., found ''". */
static void test_lexer_errors_keep_their_message(void **state)
{
    (void)state;
    expect_err("#include \"colors.inc\n", SR_ERR_SYNTAX, 1, 10, "unterminated string");
    expect_err("sphere { 0, 1 finish { \"phong\n } }", SR_ERR_SYNTAX, 1, 24, "unterminated string");
    expect_err("sphere { 0, 1 texture { /* open", SR_ERR_SYNTAX, 0, 0, "unterminated /* comment");
    expect_err("#declare /* open", SR_ERR_SYNTAX, 0, 0, "unterminated /* comment");
}

static void test_bad_characters(void **state)
{
    (void)state;
    expect_err("sphere { 0, 1 } @", SR_ERR_SYNTAX, 1, 17, "unexpected character");
    expect_err("sphere { 0, 1 @ }", SR_ERR_SYNTAX, 1, 15, "unexpected character");
    expect_err("sphere { <1,$,3>, 1 }", SR_ERR_SYNTAX, 1, 13, "unexpected character");
    expect_err("sphere { 0, 1 }\n\n   \xc3\xa9", SR_ERR_SYNTAX, 3, 4, "unexpected character");
    expect_err("sphere { 0, 1 finish { @ } }", SR_ERR_SYNTAX, 1, 24, "'@'");
}

static void test_include_and_directives(void **state)
{
    (void)state;
    ok("#include \"colors.inc\"");
    expect_err("#include \"shapes.inc\"", SR_ERR_UNSUPPORTED, 1, 10, "cannot include \"shapes.inc\"");
    expect_err("#include \"colors.inc\"\n#include \"textures.inc\"", SR_ERR_UNSUPPORTED, 2, 10, "textures.inc");
    expect_err("#include colors.inc", SR_ERR_SYNTAX, 1, 10, "a file name in quotes");
    expect_err("\n  #fopen F \"x\" read", SR_ERR_UNSUPPORTED, 2, 3, "unsupported directive '#fopen'");
#if SR_ENABLE_DIRECTIVES
    ok("#if (1) #end #while (0) #end");      /* tests/unit/test_flow.c has the rest */
#else
    expect_err("#if (1) #end", SR_ERR_UNSUPPORTED, 1, 1, "'#if' was compiled out (SR_ENABLE_DIRECTIVES=0)");
    expect_err("#while (0) #end", SR_ERR_UNSUPPORTED, 1, 1, "'#while' was compiled out");
#endif
    expect_err("#default { normal { } }", SR_ERR_UNSUPPORTED, 1, 12, "unsupported keyword 'normal'");
    expect_err("#{", SR_ERR_UNSUPPORTED, 1, 1, "unsupported directive '#'");
    expect_err("# 42", SR_ERR_UNSUPPORTED, 1, 1, "unsupported directive '#42'");
    expect_err("#version", SR_ERR_SYNTAX, 1, 9, "found end of file");
}

static void test_scale_and_transparency(void **state)
{
    (void)state;
    ok("sphere { 0, 1 scale <1,2,1> }");   /* transformed (test_transform.c) */
    assert_int_equal(ctx->objects[0].type, SR_OBJ_TRANSFORMED);
    expect_err("box { 0, 1 scale x }", SR_ERR_RANGE, 1, 18, "scale by zero");
    ok("sphere { 0, 1 scale <2,2,2> }");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 2, 0);
    /* transparency (transparency.c): the plain pigment keeps its filter and transmit */
    ok("sphere { 0, 1 pigment { color rgbf <1,0,0,0.5> } }");
    SR_ASSERT_NEAR(ctx->materials[0].filter, 0.5, 0);
    SR_ASSERT_NEAR(ctx->materials[0].transmit, 0, 0);
    assert_true(ctx->materials[0].transparent);
    ok("sphere { 0, 1 pigment { color red 1 transmit 0.2 } }");
    SR_ASSERT_NEAR(ctx->materials[0].transmit, 0.2, 1e-7);
    SR_ASSERT_NEAR(sr_material_opacity(&ctx->materials[0]), 0.8, 1e-6);
    ok("sphere { 0, 1 texture { pigment { rgbft <1,1,1,0,0.5> } } }");
    SR_ASSERT_NEAR(ctx->materials[0].transmit, 0.5, 0);
    ok("sphere { 0, 1 pigment { rgb 1 } }");
    assert_false(ctx->materials[0].transparent);
}

/* Errors found after a construct was read point into the construct, not at
 * the token after it: a transparent pigment (as colour or in a texture) at
 * its line 2, not 4:1; a scale that takes the object out of range at the
 * object's line or the scale's; an adaptive area light larger than
 * SR_MAX_ADAPTIVE_SIZE (found by sr_create's preparation, src/context.c)
 * at the light's line. */
static void test_late_error_positions(void **state)
{
    (void)state;
    expect_err("sphere { 0, 1\n  texture { pigment { rgb 1 } }\n  texture { pigment { rgbt <1,0,0,0.5> } }\n\n}",
               SR_ERR_UNSUPPORTED, 3, 0, "transparent texture layered");
    expect_err("sphere { 0, 1e14\n  scale 1e14\n\n}", SR_ERR_RANGE, 0, 0, "out of range");
    assert_true(err.line == 1 || err.line == 2);
    expect_err("\n\nlight_source { <0,10,0> color rgb 1 area_light x, z, 130, 2 adaptive 0 }", SR_ERR_LIMIT, 3, 0,
               "SR_MAX_ADAPTIVE_SIZE");
}

/* An undeclared identifier, or a declared one of the wrong kind, inside
 * pigment { }, finish { } or texture { } is SR_ERR_SYNTAX naming it at its
 * position ("undeclared identifier 'Shiny'" at 1:24), never "unsupported
 * keyword" (SR_ERR_UNSUPPORTED, which would read as a missing feature). */
static void test_undeclared_identifier_in_blocks(void **state)
{
    (void)state;
    expect_err("sphere { 0, 1 pigment { Shiny } }", SR_ERR_SYNTAX, 1, 25, "undeclared identifier 'Shiny'");
    expect_err("sphere { 0, 1 finish { Shiny } }", SR_ERR_SYNTAX, 1, 24, "undeclared identifier 'Shiny'");
    expect_err("sphere { 0, 1 texture { Wood_Tex } }", SR_ERR_SYNTAX, 1, 25, "undeclared identifier 'Wood_Tex'");
    /* a declared pigment where a finish belongs: a syntax error, not a
     * missing feature */
    expect_err("#declare P = pigment { color rgb 1 }\nsphere { 0, 1 finish { P } }", SR_ERR_SYNTAX, 2, 24, "'P'");
}

static void test_object_geometry_errors(void **state)
{
    (void)state;
    expect_err("sphere { 0, 0 pigment { color rgb 1 } }\nplane { <0,0,0>, 1 }", SR_ERR_RANGE, 1, 1,
               "sphere radius must be positive");
    expect_err("\n\n   sphere { <1,2,3>, -1 }", SR_ERR_RANGE, 3, 4, "sphere radius must be positive");
    expect_err("sphere { 0, 1 }\n plane { <0,0,0>, 1 }", SR_ERR_RANGE, 2, 2, "plane normal must not be zero");
    expect_err("plane { 0, 1 }", SR_ERR_RANGE, 1, 1, "plane normal must not be zero");
}

/* The first error wins. */
static void test_first_error_wins(void **state)
{
    (void)state;
    expect_err("sphere { 0, -1 }\ntorus { 1, 2 }\n@", SR_ERR_RANGE, 1, 1, "radius");
}

/* 100000 nested parentheses, unary minuses or vector brackets: a clean
 * SR_ERR_LIMIT at the 65th level (SR_MAX_NESTING is 64), no deep recursion. */
static void test_deep_nesting(void **state)
{
    static const char *const openers[] = { "(", "-", "<", "+(" };
    size_t k;
    (void)state;
    for (k = 0; k < sizeof openers / sizeof openers[0]; k++) {
        size_t n = 0, i, ol = strlen(openers[k]);
        n += (size_t)snprintf(text, sizeof text, "sphere { 0, ");
        for (i = 0; i < 100000 && n + ol + 16 < sizeof text; i++) {
            memcpy(text + n, openers[k], ol);
            n += ol;
        }
        memcpy(text + n, "1 }", 4);
        expect_err(text, SR_ERR_LIMIT, 1, 0, "nested too deeply");
        assert_true(err.col > 12 && err.col < 12 + 70 * (int)ol);
    }
    /* 64 levels are fine */
    {
        size_t n = (size_t)snprintf(text, sizeof text, "sphere { 0, ");
        int i;
        for (i = 0; i < 60; i++)
            text[n++] = '(';
        text[n++] = '1';
        for (i = 0; i < 60; i++)
            text[n++] = ')';
        memcpy(text + n, " }", 3);
        ok(text);
        SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 1, 0);
    }
}

/* A chain of 100000 "rgb rgb rgb ... 1" fails cleanly with SR_ERR_SYNTAX
 * "numeric expression" (rgb's operand may not hold another rgb, POV-Ray's
 * parse error too) without deep recursion. Run in a child process, so a
 * stack overflow fails this test, not the runner. */
static void test_deep_rgb_chain(void **state)
{
    pid_t pid;
    int status = 0;
    (void)state;
    fflush(NULL);
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        size_t n = (size_t)snprintf(text, sizeof text, "background { ");
        sr_config cfg = SR_CONFIG_DEFAULT;
        sr_context *c = NULL;
        sr_error e;
        sr_status st;
        int i;
        cfg.width = W;
        cfg.height = H;
        cfg.gamma_milli = 1000u;
        for (i = 0; i < 100000; i++) {
            memcpy(text + n, "rgb ", 4);
            n += 4;
        }
        memcpy(text + n, "1 }", 4);
        st = sr_create(&c, blk.bytes, sizeof blk.bytes, &cfg, text, strlen(text), "deep.pov", &e);
        /* rgb's expression may not hold another rgb (POV-Ray's parse error) */
        _exit(st == SR_ERR_SYNTAX && strstr(e.msg, "numeric expression") ? 0 : 10 + (int)st);
    }
    assert_int_equal(waitpid(pid, &status, 0), pid);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        print_error("rgb chain: %s %d\n", WIFSIGNALED(status) ? "killed by signal" : "exit status",
                    WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
        fail();
    }
}

/* Integer arguments far beyond int32 (-1e10, 1e12, -3e9, 5e9) are
 * SR_ERR_RANGE at their position. The value must be range-checked before
 * it is converted ((int32_t)x beyond 2^31 is undefined behaviour): the
 * SANITIZE=1 build (UBSan, -fno-sanitize-recover) runs this test too and
 * aborts on such a conversion. */
static void test_huge_integer_arguments(void **state)
{
    (void)state;
    expect_err("camera { blur_samples -1e10 }", SR_ERR_RANGE, 1, 23, "blur_samples out of range");
    expect_err("camera { blur_samples 1e12 }", SR_ERR_RANGE, 1, 23, "blur_samples out of range");
    expect_err("global_settings { max_trace_level -3e9 }", SR_ERR_RANGE, 1, 35, "out of range");
    expect_err("light_source { 0, 1 area_light x, z, 5e9, 2 }", SR_ERR_RANGE, 1, 38, "out of range");
}

/* Garbage never crashes the parser: random bytes (and random tokens) fail
 * cleanly with a status, a position inside the text and a message. */
static void test_garbage_input(void **state)
{
    static const char *const pieces[] = { "sphere", "{", "}", "<", ">", ",", "(", ")", "1", "-", "*", "/",
                                          "pigment", "color", "rgb", "#declare", "X", "=", "\"", "/*", "*/",
                                          "finish", "camera", "light_source", "area_light", "0.5", "e", "@" };
    sr_test_rng g = { 4711u };
    int k, failures = 0;
    (void)state;
    for (k = 0; k < 3000; k++) {
        size_t len = (size_t)(sr_test_next(&g) % 400), i, n = 0;
        int lines = 1;
        sr_status st;
        if (k % 2) {
            for (i = 0; i < len; i++)
                text[i] = (char)(sr_test_next(&g) & 0xff);
            n = len;
        } else {
            for (i = 0; i < len / 4; i++) {
                const char *pc = pieces[sr_test_next(&g) % (sizeof pieces / sizeof pieces[0])];
                size_t pl = strlen(pc);
                memcpy(text + n, pc, pl);
                n += pl;
                text[n++] = (sr_test_next(&g) % 8) ? ' ' : '\n';
            }
        }
        for (i = 0; i < n; i++)
            lines += text[i] == '\n';
        st = run_len(text, n);
        if (st != SR_OK) {
            failures++;
            assert_true(st > SR_OK && st < SR_STATUS_COUNT);
            assert_true(err.line >= 0 && err.line <= lines);
            assert_true(err.col >= 0 && err.col <= (int)n + 1);
        }
    }
    assert_true(failures > 2500);
}

/* An error message that quotes the scene (#include's file name, here with
 * ESC and BEL in it) holds printable ASCII only: a scene's control
 * characters never reach the terminal that prints the message. */
static void test_error_messages_are_printable(void **state)
{
    size_t i;
    (void)state;
    expect_err("#include \"\x1b[2J\x07\"", SR_ERR_UNSUPPORTED, 1, 10, "cannot include");
    for (i = 0; err.msg[i]; i++)
        assert_true(err.msg[i] >= 0x20 && err.msg[i] < 0x7f);
}

/* ---- warnings, #version and POV-Ray's other parse rules ----------------- */
/* Every rule here was measured against povray 3.7.0.10 (see
 * tests/parity/parser for the same rules as whole pictures). */

#define MAX_WARN 8
static int nwarn;
static sr_error warns[MAX_WARN];
static int warn_marker;

static void collect_warning(void *user, const sr_error *w)
{
    assert_ptr_equal(user, &warn_marker);
    assert_int_equal(w->status, SR_OK);
    assert_true(memchr(w->msg, '\0', sizeof w->msg) != NULL);
    if (nwarn < MAX_WARN)
        warns[nwarn] = *w;
    nwarn++;
}

/* sr_create with the warning callback: the status, warnings in warns[] */
static sr_status run_warn(const char *src)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = W;
    cfg.height = H;
    cfg.warn = collect_warning;
    cfg.warn_user = &warn_marker;
    nwarn = 0;
    ctx = NULL;
    return sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, src, strlen(src), "test.pov", &err);
}

static sr_context *ok_warn(const char *src, int expected_warnings)
{
    sr_status st = run_warn(src);
    if (st != SR_OK || nwarn != expected_warnings) {
        int i;
        print_error("scene: %s\n  %s (%s), %d warnings, expected %d\n", src, sr_strerror(st),
                    st == SR_OK ? "" : err.msg, nwarn, expected_warnings);
        for (i = 0; i < nwarn && i < MAX_WARN; i++)
            print_error("  warning %d:%d: %s\n", warns[i].line, warns[i].col, warns[i].msg);
        fail();
    }
    return ctx;
}

/* warning i is at line:col (0: not checked) and contains msg */
static void expect_warning(int i, int line, int col, const char *msg)
{
    assert_true(i < nwarn && i < MAX_WARN);
    if ((line && warns[i].line != line) || (col && warns[i].col != col) || !strstr(warns[i].msg, msg)) {
        print_error("warning %d at %d:%d: \"%s\"\n  expected at %d:%d: \"...%s...\"\n", i, warns[i].line,
                    warns[i].col, warns[i].msg, line, col, msg);
        fail();
    }
    assert_string_equal(warns[i].file, "test.pov");
}

#define V37 "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
#define V31 "#version 3.1;\nglobal_settings { assumed_gamma 1.0 }\n"

static void test_warning_channel(void **state)
{
    char big[400];
    (void)state;
    ok_warn(V37 "sphere { 0, 1 }", 0);
    ok_warn("#version 3.6;\nsphere { 0, 1 }", 1);
    expect_warning(0, 1, 1, "assumed_gamma not specified, so gamma_correction is turned off");
    assert_true(ctx->linear_output);
    /* without a callback the same scene is fine, and still linear */
    assert_non_null(ok("#version 3.6;\nsphere { 0, 1 }"));
    assert_true(ctx->linear_output);
    /* sr_warn's format: %s %d %c %%, cut to the message size */
    ok_warn(V37, 0);
    sr_warn(ctx, 3, 4, "a %s b %d c %c %% e", "str", -42, 'x');
    assert_int_equal(nwarn, 1);
    expect_warning(0, 3, 4, "a str b -42 c x % e");
    memset(big, 'w', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    sr_warn(ctx, 0, 0, "%s", big);
    assert_int_equal(nwarn, 2);
    assert_int_equal(strlen(warns[1].msg), sizeof warns[1].msg - 1);
    assert_int_equal(warns[1].line, 0);
}

static void test_version_and_gamma(void **state)
{
    (void)state;
    /* 3.7 without assumed_gamma: a warning, gamma 1.0 (sRGB output) */
    ok_warn("#version 3.7;\nsphere { 0, 1 }", 1);
    expect_warning(0, 1, 1, "not specified in this POV-Ray 3.7 or later scene");
    assert_false(ctx->linear_output);
    /* no #version: pre-3.7 gamma, and POV-Ray's reminder */
    ok_warn("sphere { 0, 1 }", 2);
    expect_warning(0, 1, 1, "gamma_correction is turned off");
    expect_warning(1, 1, 1, "did not contain a #version directive");
    assert_true(ctx->linear_output);
    /* assumed_gamma 1.0 makes the version irrelevant to gamma */
    ok_warn("#version 3.6;\nglobal_settings { assumed_gamma 1.0 }", 0);
    assert_false(ctx->linear_output);
    /* the last #version decides */
    ok_warn("#version 3.6;\n#version 3.7;\n", 1);
    expect_warning(0, 2, 1, "3.7 or later");
    assert_false(ctx->linear_output);
    ok_warn("#version 3.7;\n#version 3.6;\n", 1);
    assert_true(ctx->linear_output);
    /* a statement before the first #version */
    ok_warn("#declare A = 1;\n#version 3.7;\nglobal_settings { assumed_gamma 1.0 }", 1);
    expect_warning(0, 2, 1, "other declarations preceding the first #version");
    /* colors.inc before any #version sets 3.7 and counts as a declaration */
    ok_warn("#include \"colors.inc\"\nbackground { Red }", 2);
    expect_warning(0, 1, 1, "3.7 or later");
    expect_warning(1, 1, 1, "preceding the first #version");
    assert_false(ctx->linear_output);
    ok_warn("#version 3.6;\n#include \"colors.inc\"\nbackground { Red }", 1);
    assert_true(ctx->linear_output);           /* the include restores 3.6 */
    /* `version` is the language version in effect (3.7 before any #version):
     * the include-file idiom saves and restores it */
    ok_warn("#declare Saved = version;\n#version 3.6;\n#version Saved;\nglobal_settings { assumed_gamma 1.0 }", 1);
    expect_warning(0, 2, 1, "preceding the first #version");
    SR_ASSERT_NEAR(float_of("version"), 3.7, 1e-6);
    ok_warn("#version 3.6;\n#declare Saved = version;\n#version 3.7;\n#version Saved;\n", 1);
    assert_true(ctx->linear_output);
    /* 3.1 or earlier */
    ok_warn(V31, 1);
    expect_warning(0, 1, 1, "3.1 or earlier");
    /* versions POV-Ray 3.7 refuses, rounded to x100 as POV-Ray does */
    ok_warn("#version 3.704;\nglobal_settings { assumed_gamma 1.0 }", 0);
    expect_err("#version 3.706;", SR_ERR_UNSUPPORTED, 1, 1, "requires POV-Ray version 3.71 or later");
    expect_err("\n#version 3.8;", SR_ERR_UNSUPPORTED, 2, 1, "requires POV-Ray version 3.8 or later");
    expect_err("#version 0.5;", SR_ERR_RANGE, 1, 1, "#version must be between 1.0 and 3.7");
}

static void test_declare_semicolon(void **state)
{
    (void)state;
    /* from 3.5 on (and with no #version) a float, vector or colour needs ';' */
    expect_err(V37 "#declare A = 1\nsphere { 0, A }", SR_ERR_SYNTAX, 4, 1, "needs ';'");
    expect_err(V37 "#declare V = <1,2,3>\nsphere { V, 1 }", SR_ERR_SYNTAX, 4, 1, "needs ';'");
    expect_err(V37 "#declare C = rgb 1\nbackground { C }", SR_ERR_SYNTAX, 4, 1, "needs ';'");
    expect_err("#declare A = 1\nsphere { 0, A }", SR_ERR_SYNTAX, 2, 1, "needs ';'");
    /* pigments, finishes and textures do not */
    ok_warn(V37 "#declare P = pigment { rgb 1 }\n#declare F = finish { phong 1 }\n"
            "#declare T = texture { pigment { P } }\nsphere { 0, 1 texture { T } }", 0);
    /* before 3.5 a missing ';' is a warning, at the token that should be it */
    ok_warn(V31 "#declare A = 2\nsphere { 0, A }", 2);
    expect_warning(0, 4, 1, "require semi-colon");
    SR_ASSERT_NEAR(ctx->objects[0].g.sphere.radius, 2, 0);
    /* #version's own ';': always a warning */
    ok_warn("#version 3.7\nglobal_settings { assumed_gamma 1.0 }", 1);
    expect_warning(0, 2, 1, "require semi-colon");
}

static void test_camera_rules(void **state)
{
    sr_camera down, skyz;
    (void)state;
    /* straight down with the default sky: a warning, and the picture of sky z */
    ok_warn(V37 "\n  camera { location <0,5,0> look_at 0 }", 1);
    expect_warning(0, 4, 3, "look_at direction and sky direction should be different");
    down = ctx->cam;
    ok_warn(V37 "camera { location <0,5,0> look_at 0 sky z }", 0);
    skyz = ctx->cam;
    ASSERT_V3(down.right, skyz.right.x, skyz.right.y, skyz.right.z, 1e-6);
    ASSERT_V3(down.up, skyz.up.x, skyz.up.y, skyz.up.z, 1e-6);
    ASSERT_V3(down.direction, skyz.direction.x, skyz.direction.y, skyz.direction.z, 1e-6);
    ASSERT_V3(down.right, 1.33, 0, 0, 1e-6);
    /* up z: still warned; (up x direction).right = 0 counts as left-handed */
    ok_warn(V37 "camera { location <0,5,0> up z look_at 0 }", 1);
    ASSERT_V3(ctx->cam.right, -1.33, 0, 0, 1e-6);
    ASSERT_V3(ctx->cam.up, 0, 0, 1, 1e-6);
    /* vectors that are not perpendicular */
    ok_warn(V37 "camera { up <0.3,1,0> }", 1);
    expect_warning(0, 3, 1, "camera vectors are not perpendicular");
    ok_warn(V37 "camera { location <0,2,-5> look_at <1,0,2> sky <0.2,1,0> angle 70 }", 0);
    /* confidence and variance out of range: warned, default used */
    ok_warn(V37 "camera { confidence 2 variance 3 }", 2);
    expect_warning(0, 3, 10, "illegal confidence value");
    expect_warning(1, 3, 23, "illegal variance value");
    /* max_trace_level above 256 */
    ok_warn(V37 "global_settings { max_trace_level 300 }", 1);
    expect_warning(0, 3, 19, "maximum max_trace_level is 256 but 300 was specified");
    assert_int_equal(ctx->max_trace_level, 256);
}

/* Below 3.5 camera items apply in file order. */
static void test_legacy_camera_order(void **state)
{
    (void)state;
    /* sky after look_at changes nothing below 3.5, rolls the view from 3.5 on */
    ok_warn(V31 "camera { location <0,0,-5> look_at 0 sky <1,1,0> }", 1);
    ASSERT_V3(ctx->cam.right, 1.33, 0, 0, 1e-6);
    ok_warn(V37 "camera { location <0,0,-5> look_at 0 sky <1,1,0> }", 0);
    assert_true(fabs(ctx->cam.right.y) > 0.5);
    /* angle before right uses the default right's length (1.33) */
    ok_warn(V31 "camera { angle 90 right <2,0,0> }", 1);
    SR_ASSERT_NEAR(ctx->cam.direction.z, 0.665, 1e-5);
    ASSERT_V3(ctx->cam.right, 2, 0, 0, 0);
    ok_warn(V37 "camera { angle 90 right <2,0,0> }", 0);
    SR_ASSERT_NEAR(ctx->cam.direction.z, 1.0, 1e-5);
    /* look_at uses the location given before it */
    ok_warn(V31 "camera { look_at <0,0,1> location <0,0,-5> }", 1);
    ASSERT_V3(ctx->cam.location, 0, 0, -5, 0);
    ASSERT_V3(ctx->cam.direction, 0, 0, 1, 1e-6);
    /* the camera type may come anywhere below 3.5 */
    ok_warn(V31 "camera { location <0,0,-1> perspective }", 1);
    /* errors still point at the item */
    expect_err(V31 "camera { location <1,1,1>\n look_at <1,1,1> }", SR_ERR_RANGE, 4, 2, "look_at equals");
}

/* The camera basis is built in camera.c, where POV-Ray builds it: its
 * warnings come before the end-of-file ones (#version, assumed_gamma), and
 * below 3.5 an item's error is found as it is read, so it wins over a
 * later one (both measured against the parser before the move). */
static void test_camera_diagnostics_order(void **state)
{
    (void)state;
    ok_warn("camera { location <0,5,0> look_at 0 }\nsphere { 0, 1 }", 3);
    expect_warning(0, 1, 1, "sky direction should be different");
    expect_warning(1, 1, 1, "assumed_gamma not specified");
    expect_warning(2, 1, 1, "did not contain a #version directive");
    expect_err(V31 "camera { location <0,5,0> look_at <0,5,0> }\nsphere { 0, 1 pigment { foo 1 } }",
               SR_ERR_RANGE, 3, 27, "look_at equals its location");
    /* from 3.5 on the basis is built at the end: the later error wins */
    expect_err(V37 "camera { location <0,5,0> look_at <0,5,0> }\nsphere { 0, 1 pigment { foo 1 } }",
               SR_ERR_SYNTAX, 4, 25, "undeclared identifier 'foo'");
}

static void test_layered_textures(void **state)
{
    const sr_material *m;
    (void)state;
    /* texture { } starts from the default texture: the pigment before it is gone */
    ok("sphere { 0, 1 pigment { rgb 1 } texture { finish { ambient 1 } } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 0, 0, 0, 0);
    ASSERT_RGB(m->finish.ambient, 1, 1, 1, 0);
    /* so is the finish before it */
    ok("sphere { 0, 1 finish { phong 1 ambient 0.5 } texture { pigment { rgb <1,0,0> } } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 1, 0, 0, 0);
    SR_ASSERT_NEAR(m->finish.phong, 0, 0);
    ASSERT_RGB(m->finish.ambient, 0.1, 0.1, 0.1, 1e-7);
    /* an opaque second layer hides the first */
    ok("sphere { 0, 1 texture { pigment { rgb <1,0,0> } finish { phong 1 } }\n"
       "  texture { pigment { rgb <0,1,0> } } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 0, 1, 0, 0);
    SR_ASSERT_NEAR(m->finish.phong, 0, 0);
    /* pigment and finish after a texture change its top layer */
    ok("sphere { 0, 1 texture { pigment { rgb <1,0,0> } finish { phong 1 } } pigment { rgb <0,0,1> } }");
    m = &ctx->materials[0];
    ASSERT_RGB(m->pigment, 0, 0, 1, 0);
    SR_ASSERT_NEAR(m->finish.phong, 1, 0);
    /* a transparent layer would show the one below: refused, never merged */
    expect_err("sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbt <0,1,0,0.5> } } }",
               SR_ERR_UNSUPPORTED, 1, 45, "transparent texture layered over another");
}

/* Issue 9: the #declare table is sized from the scene, so a few hundred
 * thousand declares parse in bounded time. This asserts only that the parse
 * completes and every name resolves to its own value; it prints the time
 * (never asserted). Before the fix, 64 buckets made it quadratic. */
static void test_many_declares(void **state)
{
    enum { N = 300000 };
    size_t cap = (size_t)N * 64 + 256, len = 0, mem = (size_t)256 << 20;
    char *src = malloc(cap);
    void *block = malloc(mem);
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *c = NULL;
    sr_error e;
    sr_status st;
    struct timespec t0, t1;
    int i;
    (void)state;
    assert_non_null(src);
    assert_non_null(block);
    len += (size_t)snprintf(src + len, cap - len, V37);
    for (i = 0; i < N; i++)
        len += (size_t)snprintf(src + len, cap - len, "#declare Value_%d = %d;\n", i, i % 1000);
    /* every 1000th one read back: Value_k is k % 1000 */
    for (i = 0; i < N; i += 1000)
        len += (size_t)snprintf(src + len, cap - len, "sphere { <Value_%d, Value_%d, 0>, 1 }\n", i + 7, N - 1 - i);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    st = sr_create(&c, block, mem, &cfg, src, len, "declares.pov", &e);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (st != SR_OK)
        print_error("%s at %d:%d: %s\n", sr_strerror(st), e.line, e.col, e.msg);
    assert_int_equal(st, SR_OK);
    assert_int_equal(c->nobjects, N / 1000);
    for (i = 0; i < N / 1000; i++) {
        SR_ASSERT_NEAR(c->objects[i].g.sphere.centre.x, (i * 1000 + 7) % 1000, 0);
        SR_ASSERT_NEAR(c->objects[i].g.sphere.centre.y, (N - 1 - i * 1000) % 1000, 0);
    }
    printf("    many declares: %d declares, %zu bytes parsed in %.3f s\n", N, len,
           (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_nsec - t0.tv_nsec) * 1e-9);
    free(block);
    free(src);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_empty_file_is_ok),
        cmocka_unit_test(test_default_material),
        cmocka_unit_test(test_arithmetic_and_precedence),
        cmocka_unit_test(test_functions_and_constants),
        cmocka_unit_test(test_vectors),
        cmocka_unit_test(test_expression_errors),
        cmocka_unit_test(test_colours),
        cmocka_unit_test(test_colors_inc),
        cmocka_unit_test(test_colors_inc_is_the_file),
        cmocka_unit_test(test_declare_and_reuse),
        cmocka_unit_test(test_declare_errors),
        cmocka_unit_test(test_global_settings_and_background),
        cmocka_unit_test(test_camera_keywords),
        cmocka_unit_test(test_camera_geometry_errors),
        cmocka_unit_test(test_light_keywords),
        cmocka_unit_test(test_orient_and_circular_rules),
        cmocka_unit_test(test_object_and_finish_keywords),
        cmocka_unit_test(test_every_keyword_is_known),
        cmocka_unit_test(test_povray_keywords_are_recognised),
        cmocka_unit_test(test_unsupported_keyword_position),
        cmocka_unit_test(test_missing_braces),
        cmocka_unit_test(test_unterminated_comment_and_string),
        cmocka_unit_test(test_lexer_errors_keep_their_message),
        cmocka_unit_test(test_bad_characters),
        cmocka_unit_test(test_include_and_directives),
        cmocka_unit_test(test_scale_and_transparency),
        cmocka_unit_test(test_late_error_positions),
        cmocka_unit_test(test_undeclared_identifier_in_blocks),
        cmocka_unit_test(test_object_geometry_errors),
        cmocka_unit_test(test_first_error_wins),
        cmocka_unit_test(test_deep_nesting),
        cmocka_unit_test(test_deep_rgb_chain),
        cmocka_unit_test(test_garbage_input),
        cmocka_unit_test(test_error_messages_are_printable),
        cmocka_unit_test(test_warning_channel),
        cmocka_unit_test(test_version_and_gamma),
        cmocka_unit_test(test_declare_semicolon),
        cmocka_unit_test(test_camera_rules),
        cmocka_unit_test(test_legacy_camera_order),
        cmocka_unit_test(test_camera_diagnostics_order),
        cmocka_unit_test(test_layered_textures),
        cmocka_unit_test(test_many_declares),
        /* last: under SANITIZE=1 it aborts the program */
        cmocka_unit_test(test_huge_integer_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
