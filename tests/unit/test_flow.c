/* test_flow.c - POV-Ray's control directives (src/parse_flow.c) and the
 * comparison / logic / conditional operators (src/parse_expr.c): what each
 * builds, counted in the scene the parser leaves (objects, declared values),
 * every error with its status, line:col and message, the work bounds
 * (loop passes, tokens, nesting), random directive soup that must end in a
 * clean result or a clean error, and #include through sr_config.include.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "sr_test.h"
#include "parse.h"

#define W 32
#define H 24

static sr_test_block blk;
static sr_error err;
static sr_context *ctx;
static char text[1 << 16];
static char warnings[2048];
static int nwarnings;

static void record_warning(void *user, const sr_error *w)
{
    size_t n = strlen(warnings);
    (void)user;
    nwarnings++;
    snprintf(warnings + n, sizeof warnings - n, "%d:%d:%s|", w->line, w->col, w->msg);
}

/* In-memory include files: name -> text. */
static const struct {
    const char *name, *text;
} files[] = {
    { "a.inc", "#declare A = 3;\n#include \"b.inc\"\nsphere { 0, A }\n" },
    { "b.inc", "#declare B = A + 1; sphere { 0, B }" },
    { "self.inc", "#include \"self.inc\"" },
    { "bad.inc", "\n\n  sphere { 0, -1 }" },
    { "open_if.inc", "#if (1) sphere { 0, 1 }" },
    { "end.inc", "#end" },
    { "ball.inc", "sphere { 0, 1 }" },
    { "macros.inc", "#macro Two() sphere { 0, 1 } sphere { 0, 2 } #end" },
};
static int include_calls;
static int use_includes = 1;

static int serve(void *user, const char *name, const char *from, const char **txt, size_t *len,
                 const char **path, char *msg, size_t msg_size)
{
    size_t i;
    (void)user;
    (void)from;
    include_calls++;
    for (i = 0; i < sizeof files / sizeof files[0]; i++)
        if (!strcmp(name, files[i].name)) {
            *txt = files[i].text;
            *len = strlen(files[i].text);
            *path = files[i].name;
            return 0;
        }
    snprintf(msg, msg_size, "no such test file");
    return -1;
}

static sr_status run(const char *src)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    cfg.width = W;
    cfg.height = H;
    cfg.gamma_milli = 1000u;
    cfg.warn = record_warning;
    cfg.include = use_includes ? serve : NULL;
    warnings[0] = '\0';
    nwarnings = 0;
    memset(&err, 0, sizeof err);
    return sr_create(&ctx, blk.bytes, sizeof blk.bytes, &cfg, src, strlen(src), "test.pov", &err);
}

/* objects the scene makes (a camera is implied) */
static int objects(const char *src)
{
    sr_status st = run(src);
    if (st != SR_OK) {
        print_error("unexpected %s at %d:%d: %s\nscene: %s\n", sr_strerror(st), err.line, err.col, err.msg, src);
        fail();
    }
    return ctx->nobjects;
}

static void expect_err(const char *src, sr_status st, int line, int col, const char *msg)
{
    sr_status got = run(src);
    if (got != st || err.line != line || err.col != col || !strstr(err.msg, msg)) {
        print_error("scene: %s\n  got %s at %d:%d: \"%s\"\n  expected %s at %d:%d: \"...%s...\"\n", src,
                    sr_strerror(got), err.line, err.col, got == SR_OK ? "" : err.msg, sr_strerror(st), line, col,
                    msg);
        fail();
    }
}

#define S "sphere { 0, 1 }\n"

static void test_while_and_for(void **state)
{
    (void)state;
    assert_int_equal(objects("#declare I = 0;\n#while (I < 7) " S " #declare I = I + 1;\n#end"), 7);
    assert_int_equal(objects("#declare I = 0; #while (I) " S " #end"), 0);
    assert_int_equal(objects("#for (I, 1, 5) " S " #end"), 5);
    assert_int_equal(objects("#for (I, 1, 5, 2) " S " #end"), 3);        /* 1 3 5 */
    assert_int_equal(objects("#for (I, 0, 1, 0.1) " S " #end"), 11);     /* as POV-Ray */
    assert_int_equal(objects("#for (I, 0, 1, 0.3) " S " #end"), 4);      /* 0 .3 .6 .9 */
    assert_int_equal(objects("#for (I, 3, 1, -1) " S " #end"), 3);
    assert_int_equal(objects("#for (I, 5, 1) " S " #end"), 0);
    assert_int_equal(objects("#for (I, 1, 3) #for (J, 1, 4) " S " #end #end"), 12);
    /* the loop variable is a declared float: usable in the body and after */
    assert_int_equal(objects("#for (I, 0, 2) sphere { <I, 0, 0>, 0.5 } #end #if (I = 3) " S " #end"), 4);
    /* the body may change the counter: POV-Ray adds the step to what it holds */
    assert_int_equal(objects("#for (I, 0, 10) " S " #declare I = I + 4; #end"), 3);   /* 0, 5, 10 */
    /* a sum built by a loop, used after it */
    {
        sr_status st = run("#declare Sum = 0; #for (I, 1, 4) #declare Sum = Sum + I; #end\n"
                           "sphere { <Sum, 0, 0>, 1 }");
        assert_int_equal(st, SR_OK);
        assert_true(ctx->objects[0].g.sphere.centre.x == SR_R(10));
    }
}

static void test_if_family(void **state)
{
    (void)state;
    assert_int_equal(objects("#if (1) " S " #end"), 1);
    assert_int_equal(objects("#if (0) " S " #end"), 0);
    assert_int_equal(objects("#if (0) " S " #else " S S " #end"), 2);
    assert_int_equal(objects("#if (0) " S " #elseif (0) " S S " #elseif (1) " S S S " #else " S " #end"), 3);
    assert_int_equal(objects("#if (1) " S " #elseif (1) " S S " #else " S S S " #end"), 1);
    assert_int_equal(objects("#if (0) #if (1) " S " #end #while (1) #end " S " #else " S S " #end"), 2);
    assert_int_equal(objects("#declare A = 1; #ifdef (A) " S " #end #ifndef (A) " S S " #end"), 1);
    assert_int_equal(objects("#ifdef (B) " S " #else " S S " #end"), 2);
    assert_int_equal(objects("#declare A = 1; #undef A #ifdef (A) " S " #end"), 0);
    /* a directive inside an object */
    assert_int_equal(objects("sphere { 0, 1 #if (0) pigment { rgb 1 } #end }"), 1);
    /* #undef of an unknown name warns, as POV-Ray */
    assert_int_equal(objects("#undef Nothing " S), 1);
    SR_ASSERT_CONTAINS(warnings, "1:1:attempt to #undef an unknown identifier|");
}

static void test_switch(void **state)
{
    (void)state;
    assert_int_equal(objects("#switch (2) #case (1) " S " #break #case (2) " S S " #break #else " S " #end"), 2);
    /* no #break: a running case falls through the next #case and #else */
    assert_int_equal(objects("#switch (1) #case (1) " S " #case (2) " S " #else " S " #end"), 3);
    assert_int_equal(objects("#switch (5) #case (1) " S " #range (4, 6) " S S " #break #else " S " #end"), 2);
    assert_int_equal(objects("#switch (9) #case (1) " S " #else " S S S " #end"), 3);
    assert_int_equal(objects("#switch (9) #case (1) " S " #end"), 0);
    /* #break leaves the innermost loop too, through open #ifs */
    assert_int_equal(objects("#for (I, 1, 10) " S " #if (I = 3) #break #end #end"), 3);
    assert_int_equal(objects("#declare I = 0; #while (1) #declare I = I + 1; #if (I > 4) #break #end " S " #end"), 4);
}

static void test_operators(void **state)
{
    static const struct {
        const char *cond;
        int truth;
    } cases[] = {
        { "1 < 2", 1 }, { "2 < 1", 0 }, { "1 <= 1", 1 }, { "2 <= 1", 0 }, { "1 = 1", 1 },
        { "1 = 2", 0 }, { "1 != 2", 1 }, { "1 != 1", 0 }, { "2 >= 2", 1 }, { "1 >= 2", 0 },
        { "2 > 1", 1 }, { "1 > 1", 0 }, { "1 & 0", 0 }, { "1 & 2", 1 }, { "0 | 0", 0 },
        { "0 | 3", 1 }, { "!0", 1 }, { "!5", 0 }, { "!(1 < 2)", 0 }, { "1 + 1 = 2", 1 },
        { "2 * 3 > 5 & 1 < 2", 1 }, { "(1 ? 0 : 1)", 0 }, { "(0 ? 0 : 7) = 7", 1 },
        { "1 < 2 < 3", 1 },        /* (1 < 2) < 3 */
        { "-1 < -0.5", 1 }, { "0.1 + 0.2 = 0.3", 1 },
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(text, sizeof text, "#if (%s) " S " #end", cases[i].cond);
        if (objects(text) != cases[i].truth) {
            print_error("#if (%s) should be %s\n", cases[i].cond, cases[i].truth ? "true" : "false");
            fail();
        }
    }
    /* comparisons need brackets outside conditions: the vector's '>' closes it */
    assert_int_equal(run("#declare V = <1, 2, (3 > 2)>; sphere { V, 1 }"), SR_OK);
    assert_true(ctx->objects[0].g.sphere.centre.z == SR_R(1));
    assert_int_equal(run("#declare F = (2 < 3) + (4 = 4); sphere { <F, 0, 0>, 1 }"), SR_OK);
    assert_true(ctx->objects[0].g.sphere.centre.x == SR_R(2));
    assert_int_equal(run("sphere { <(1 ? 5 : 6), 0, 0>, 1 }"), SR_OK);
    assert_true(ctx->objects[0].g.sphere.centre.x == SR_R(5));
    /* the dot operator */
    assert_int_equal(run("#declare V = <1, 2, 3>; #declare C = rgbft <0.25, 0.5, 0.75, 0, 0>;\n"
                         "sphere { <V.z, V.y + C.green, (C.red + C.blue) * 4>, V.x }"), SR_OK);
    assert_true(ctx->objects[0].g.sphere.centre.x == SR_R(3));
    assert_true(ctx->objects[0].g.sphere.centre.y == SR_R(2.5));
    assert_true(ctx->objects[0].g.sphere.centre.z == SR_R(4));
    assert_true(ctx->objects[0].g.sphere.radius == SR_R(1));
    assert_int_equal(run("sphere { <1, 2, 3>.y, 1 }"), SR_OK);
    assert_true(ctx->objects[0].g.sphere.centre.x == SR_R(2));
    expect_err("#declare V = <1, 2, 3>; sphere { 0, V.filter }", SR_ERR_SYNTAX, 1, 38, "no such component");
    expect_err("#declare V = <1, 2, 3>; sphere { 0, V.w }", SR_ERR_SYNTAX, 1, 39, "a component after '.'");
}

static void test_messages(void **state)
{
    (void)state;
    assert_int_equal(objects("#warning \"careful\"\n  #debug concat(\"n=\", str(12.5, 0, 1), \"!\") " S), 1);
    SR_ASSERT_CONTAINS(warnings, "1:1:careful|");
    SR_ASSERT_CONTAINS(warnings, "2:3:#debug: n=12.5!|");
    assert_int_equal(objects("#debug str(-3, -5, 0) #debug str(2.25, 6, -1) #debug str(7, 0, 2)"), 0);
    SR_ASSERT_CONTAINS(warnings, "#debug: -0003|");
    SR_ASSERT_CONTAINS(warnings, "#debug:   2.25|");
    SR_ASSERT_CONTAINS(warnings, "#debug: 7.00|");
    expect_err(S "#error concat(\"stop \", str(3, 0, 0))", SR_ERR_SYNTAX, 2, 1, "parse halted by #error: stop 3");
}

static void test_errors(void **state)
{
    (void)state;
    expect_err(S "#end", SR_ERR_SYNTAX, 2, 1, "#end without #if");
    expect_err("#else " S, SR_ERR_SYNTAX, 1, 1, "#else without #if");
    expect_err("#while (1) " S, SR_ERR_SYNTAX, 1, 1, "#while has no matching #end");
    expect_err("\n  #if (1) " S, SR_ERR_SYNTAX, 2, 3, "#if has no matching #end");
    expect_err("#if (0) " S, SR_ERR_SYNTAX, 1, 1, "#if has no matching #end");
    expect_err("#for (I, 1, 2) " S, SR_ERR_SYNTAX, 1, 1, "#for has no matching #end");
    expect_err("#for (I, 1, 5, 0) #end", SR_ERR_RANGE, 1, 1, "the step must not be 0");
    expect_err("#for (I, 1, 5) #declare I = <1, 2, 3>; #end", SR_ERR_SYNTAX, 1, 1, "must stay a number");
    expect_err("#for (sphere, 1, 5) #end", SR_ERR_SYNTAX, 1, 7, "loop variable");
    expect_err("#if 1 " S " #end", SR_ERR_SYNTAX, 1, 5, "'(' after #if");
    expect_err("#if (1 " S " #end", SR_ERR_SYNTAX, 1, 8, "')'");
    expect_err("#if (<1, 2, 3>) #end", SR_ERR_SYNTAX, 1, 6, "expected a number");
    expect_err("#if (1 #if (1) #end) #end", SR_ERR_SYNTAX, 1, 8, "#if inside another directive");
    expect_err("#break", SR_ERR_SYNTAX, 1, 1, "#break outside");
    expect_err("#if (1) #break #end", SR_ERR_SYNTAX, 1, 9, "#break outside");
    expect_err("#switch (1) " S " #end", SR_ERR_SYNTAX, 1, 13, "#switch not followed by #case");
    expect_err("#case (1) " S, SR_ERR_SYNTAX, 1, 1, "#case without #switch");
    expect_err("#if (1 < <1, 2, 3>) #end", SR_ERR_UNSUPPORTED, 1, 10, "comparison");
    expect_err("#if (1 ! 2) #end", SR_ERR_SYNTAX, 1, 10, "'=' after '!'");
    expect_err("#debug 5", SR_ERR_SYNTAX, 1, 8, "a string");
    expect_err("#undef 5", SR_ERR_SYNTAX, 1, 8, "an identifier after #undef");
    expect_err("#if (1) /* never closed", SR_ERR_SYNTAX, 1, 24, "unterminated /* comment");
    expect_err("#if (0) /* never closed", SR_ERR_SYNTAX, 1, 24, "unterminated /* comment");
    /* an error inside a loop stops at the first pass */
    expect_err("#for (I, 1, 100) sphere { 0, I - 3 } #end", SR_ERR_RANGE, 1, 18, "radius");
}

/* Work bounds: each a clear error, quickly. */
static void test_bounds(void **state)
{
    int i;
    char *q = text;
    (void)state;
    expect_err("\n#while (1)\n#end", SR_ERR_LIMIT, 2, 1, "SR_MAX_LOOP_PASSES");
    expect_err("#declare I = 0;\n #for (J, 0, 1e9) #declare I = I + 1; #end", SR_ERR_LIMIT, 2, 2,
               "SR_MAX_LOOP_PASSES");
    /* a loop whose body is long: the token budget ends it */
    q += sprintf(q, "#while (1)\n");
    for (i = 0; i < 300; i++)
        q += sprintf(q, "#declare A = %d;\n", i);
    sprintf(q, "#end\n");
    assert_int_equal(run(text), SR_ERR_LIMIT);
    SR_ASSERT_CONTAINS(err.msg, "SR_MAX_PARSE_TOKENS");
    /* nesting deeper than the frame table */
    q = text;
    for (i = 0; i <= SR_MAX_FLOW_DEPTH; i++)
        q += sprintf(q, "#if (1) ");
    for (i = 0; i <= SR_MAX_FLOW_DEPTH; i++)
        q += sprintf(q, "#end ");
    assert_int_equal(run(text), SR_ERR_LIMIT);
    SR_ASSERT_CONTAINS(err.msg, "nested too deeply");
    /* skipped nesting is not bounded by the table: it is only counted */
    q = text;
    q += sprintf(q, "#if (0) ");
    for (i = 0; i < 1000; i++)
        q += sprintf(q, "#if (1) ");
    for (i = 0; i < 1001; i++)
        q += sprintf(q, "#end ");
    sprintf(q, S);
    assert_int_equal(objects(text), 1);
}

/* Random directive soup: any mix of directives, conditions and statements
 * ends in SR_OK or an error with a message and a position, never a crash
 * (this file also runs under ASan and UBSan). */
static void test_random_soup(void **state)
{
    static const char *parts[] = {
        "#if (1) ", "#if (0) ", "#else ", "#elseif (1) ", "#end ", "#while (N < 3) ", "#declare N = N + 1; ",
        "#for (K, 0, 2) ", "#switch (N) ", "#case (1) ", "#range (0, 2) ", "#break ", "#ifdef (N) ",
        "#ifndef (Q) ", "#undef N ", "#declare N = 0; ", S, "#debug \"x\" ", "(", ")", "1 < ", "& ", "| ",
        "! ", "? ", ": ", "#", "#for (K, 5, 1, -1) ", "#error \"e\" ", "\"s\" ",
    };
    sr_test_rng rng = { 12345 };
    int round;
    (void)state;
    for (round = 0; round < 3000; round++) {
        char *q = text;
        int n = 1 + (int)(sr_test_next(&rng) % 24), i;
        q += sprintf(q, "#declare N = 0;\n");
        for (i = 0; i < n; i++)
            q += sprintf(q, "%s", parts[sr_test_next(&rng) % (sizeof parts / sizeof parts[0])]);
        if (run(text) != SR_OK) {
            if (!(err.msg[0] && err.line >= 0 && err.status != SR_OK)) {
                print_error("bad error for: %s\n", text);
                fail();
            }
        }
    }
}

static void test_macros(void **state)
{
    (void)state;
    assert_int_equal(objects("#macro Ball(R) sphere { 0, R } #end Ball(1) Ball(2)"), 2);
    assert_true(ctx->objects[1].g.sphere.radius == SR_R(2));
    /* a macro as an expression; arguments read in the caller's scope */
    assert_int_equal(run("#macro Sq(X) (X * X) #end #declare A = 3; #declare B = Sq(A + 1); sphere { 0, B }"),
                     SR_OK);
    assert_true(ctx->objects[0].g.sphere.radius == SR_R(16));
    /* recursion, bounded by the frame table */
    assert_int_equal(run("#macro F(N) #if (N <= 1) 1 #else N * F(N - 1) #end #end sphere { 0, F(5) }"), SR_OK);
    assert_true(ctx->objects[0].g.sphere.radius == SR_R(120));
    expect_err("#macro F(N) F(N + 1) #end\nF(1)", SR_ERR_LIMIT, 1, 13, "nested too deeply");
    /* #local stays in the call, a parameter shadows a global, #declare is global */
    assert_int_equal(run("#declare X = 5; #declare Y = 1;\n"
                         "#macro M(X) #local Z = X * 2; #declare Y = Z + X; #end\n"
                         "M(1) sphere { <X, Y, 0>, 1 } #ifdef (Z) sphere { 0, 9 } #end"), SR_OK);
    assert_int_equal(ctx->nobjects, 1);
    assert_true(ctx->objects[0].g.sphere.centre.x == SR_R(5));
    assert_true(ctx->objects[0].g.sphere.centre.y == SR_R(3));
    /* loops and conditions inside a body; a #for counter local to the call */
    assert_int_equal(objects("#macro Row(N) #for (I, 1, N) sphere { <I, 0, 0>, 0.4 } #end #end Row(3) Row(2)"), 5);
    /* the body runs from its file: a macro from an include, called in the scene */
    assert_int_equal(objects("#include \"macros.inc\" Two() Two()"), 4);
    /* errors */
    expect_err("#macro M(A) #end\nM(1, 2)", SR_ERR_SYNTAX, 2, 1, "called with too many arguments");
    expect_err("#macro M(A, B) #end\nM(1)", SR_ERR_SYNTAX, 2, 1, "called with too few arguments");
    expect_err("#macro M(A) #end\nM", SR_ERR_SYNTAX, 2, 2, "'(' after a macro's name");
    expect_err("#macro M(A) sphere { 0, 1 }", SR_ERR_SYNTAX, 1, 1, "#macro has no matching #end");
    expect_err("#macro M() 1 #end #if (M()) #end", SR_ERR_UNSUPPORTED, 1, 24, "macro call inside");
    expect_err("#macro M() #end #declare M = 1;", SR_ERR_SYNTAX, 1, 26, "names a #macro");
    expect_err("#macro M() #end\n#macro N() #if (1) #end #end\n#macro O() #end #end", SR_ERR_SYNTAX, 3, 17,
               "#end without");
    /* a macro's body cannot close a directive of its caller */
    expect_err("#macro E() #end #end\n#if (1) E() ", SR_ERR_SYNTAX, 1, 17, "#end without");
}

static void test_includes(void **state)
{
    (void)state;
    assert_int_equal(objects("#include \"a.inc\"\nsphere { 0, B }"), 3);
    assert_true(ctx->objects[0].g.sphere.radius == SR_R(4));
    assert_true(ctx->objects[1].g.sphere.radius == SR_R(3));
    /* errors name the file they are in */
    expect_err("#include \"bad.inc\"", SR_ERR_RANGE, 3, 3, "radius");
    assert_string_equal(err.file, "bad.inc");
    expect_err("sphere { 0, 1 }\n#include \"nope.inc\"", SR_ERR_IO, 2, 10,
               "cannot include \"nope.inc\": no such test file");
    assert_string_equal(err.file, "test.pov");
    expect_err("#include \"self.inc\"", SR_ERR_LIMIT, 1, 10, "nested too deeply (more than");
    /* a directive must end in the file where it began */
    expect_err("#include \"open_if.inc\" #end", SR_ERR_SYNTAX, 1, 1, "#if has no matching #end");
    assert_string_equal(err.file, "open_if.inc");
    expect_err("#if (1) #include \"end.inc\"", SR_ERR_SYNTAX, 1, 1, "#end without");
    /* an include inside a loop is read each pass */
    include_calls = 0;
    assert_int_equal(objects("#for (I, 1, 4) #include \"ball.inc\" #end"), 4);
    assert_int_equal(include_calls, 4);
    /* colors.inc stays built in; without a callback nothing else can be included */
    include_calls = 0;
    assert_int_equal(objects("#include \"colors.inc\" sphere { 0, 1 pigment { Red } }"), 1);
    assert_int_equal(include_calls, 0);
    use_includes = 0;
    expect_err("#include \"a.inc\"", SR_ERR_UNSUPPORTED, 1, 10, "only \"colors.inc\" is built in");
    use_includes = 1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_while_and_for),
        cmocka_unit_test(test_if_family),
        cmocka_unit_test(test_switch),
        cmocka_unit_test(test_operators),
        cmocka_unit_test(test_messages),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_bounds),
        cmocka_unit_test(test_random_soup),
        cmocka_unit_test(test_includes),
        cmocka_unit_test(test_macros),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
