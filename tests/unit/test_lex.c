/* test_lex.c - src/lex.c: tokens of the POV-Ray scene language with their
 * line:col, numbers as exact decimal mantissa/exponent, comments (nested
 * block comments, as POV-Ray has them), strings, directives and the error
 * tokens for what the language does not have.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "sr_test.h"
#include "lex.h"

typedef struct want_tok {
    sr_tok_kind kind;
    const char *text;
    int line, col;
} want_tok;

static void check_tokens(const char *src, size_t len, const want_tok *want, size_t n)
{
    sr_lexer lx;
    sr_token t;
    size_t i;
    sr_lex_init(&lx, src, len);
    for (i = 0; i < n; i++) {
        sr_lex_next(&lx, &t);
        if (t.kind != want[i].kind || t.line != want[i].line || t.col != want[i].col ||
            t.len != strlen(want[i].text) || memcmp(t.text, want[i].text, t.len) != 0) {
            print_error("token %u: kind %d '%.*s' at %d:%d, expected kind %d '%s' at %d:%d\n", (unsigned)i,
                        (int)t.kind, (int)t.len, t.text, t.line, t.col, (int)want[i].kind, want[i].text,
                        want[i].line, want[i].col);
            fail();
        }
    }
}

#define CHECK(src, ...)                                                                    \
    do {                                                                                   \
        static const want_tok w_[] = { __VA_ARGS__ };                                      \
        check_tokens((src), strlen(src), w_, sizeof w_ / sizeof w_[0]);                    \
    } while (0)

static void test_statement_tokens(void **state)
{
    (void)state;
    CHECK("camera {\n  location <1, 2.5, -3>\n}\n",
          { SR_TOK_WORD, "camera", 1, 1 }, { SR_TOK_PUNCT, "{", 1, 8 },
          { SR_TOK_WORD, "location", 2, 3 }, { SR_TOK_PUNCT, "<", 2, 12 },
          { SR_TOK_NUMBER, "1", 2, 13 }, { SR_TOK_PUNCT, ",", 2, 14 },
          { SR_TOK_NUMBER, "2.5", 2, 16 }, { SR_TOK_PUNCT, ",", 2, 19 },
          { SR_TOK_PUNCT, "-", 2, 21 }, { SR_TOK_NUMBER, "3", 2, 22 },
          { SR_TOK_PUNCT, ">", 2, 23 }, { SR_TOK_PUNCT, "}", 3, 1 },
          { SR_TOK_EOF, "", 4, 1 });
}

static void test_punctuation(void **state)
{
    (void)state;
    CHECK("{}<>(),;+-*/=",
          { SR_TOK_PUNCT, "{", 1, 1 }, { SR_TOK_PUNCT, "}", 1, 2 }, { SR_TOK_PUNCT, "<", 1, 3 },
          { SR_TOK_PUNCT, ">", 1, 4 }, { SR_TOK_PUNCT, "(", 1, 5 }, { SR_TOK_PUNCT, ")", 1, 6 },
          { SR_TOK_PUNCT, ",", 1, 7 }, { SR_TOK_PUNCT, ";", 1, 8 }, { SR_TOK_PUNCT, "+", 1, 9 },
          { SR_TOK_PUNCT, "-", 1, 10 }, { SR_TOK_PUNCT, "*", 1, 11 }, { SR_TOK_PUNCT, "/", 1, 12 },
          { SR_TOK_PUNCT, "=", 1, 13 }, { SR_TOK_EOF, "", 1, 14 });
}

static void test_words(void **state)
{
    (void)state;
    CHECK("_a1b2 Foo_Bar x y2 2abc",
          { SR_TOK_WORD, "_a1b2", 1, 1 }, { SR_TOK_WORD, "Foo_Bar", 1, 7 }, { SR_TOK_WORD, "x", 1, 15 },
          { SR_TOK_WORD, "y2", 1, 17 }, { SR_TOK_NUMBER, "2", 1, 20 }, { SR_TOK_WORD, "abc", 1, 21 },
          { SR_TOK_EOF, "", 1, 24 });
}

/* ---- numbers ------------------------------------------------------------ */

static void check_number(const char *src, uint64_t mant, int32_t exp10, size_t len)
{
    sr_lexer lx;
    sr_token t;
    sr_lex_init(&lx, src, strlen(src));
    sr_lex_next(&lx, &t);
    if (t.kind != SR_TOK_NUMBER || t.mant != mant || t.exp10 != exp10 || t.len != len || t.overflow) {
        print_error("'%s': kind %d mant %llu exp10 %d len %u overflow %d, expected %llue%d len %u\n", src,
                    (int)t.kind, (unsigned long long)t.mant, (int)t.exp10, (unsigned)t.len, t.overflow,
                    (unsigned long long)mant, (int)exp10, (unsigned)len);
        fail();
    }
}

static void test_numbers(void **state)
{
    (void)state;
    check_number("12", 12, 0, 2);
    check_number("0", 0, 0, 1);
    check_number("007", 7, 0, 3);
    check_number("1.5", 15, -1, 3);
    check_number(".5", 5, -1, 2);
    check_number("1.", 1, 0, 2);              /* POV-Ray accepts a trailing point */
    check_number("2e-3", 2, -3, 4);
    check_number("1.25E+2", 125, 0, 7);
    check_number("3E2", 3, 2, 3);
    check_number("0.000", 0, -3, 5);
    check_number("1.e5", 1, 5, 4);
    check_number("0.001", 1, -3, 5);
    check_number("1.33", 133, -2, 4);
    check_number("4294967296", UINT64_C(4294967296), 0, 10);
}

/* 19 significant digits are kept; beyond that digits are dropped and only
 * the scale is kept (mant * 10^exp10 stays the value, truncated). */
static void test_long_numbers(void **state)
{
    (void)state;
    check_number("1234567890123456789012345", UINT64_C(1234567890123456789), 6, 25);
    check_number("0.1234567890123456789012", UINT64_C(1234567890123456789), -19, 24);
    check_number("0.000000000000000000000000001", 1, -27, 29);
    check_number("99999999999999999999", UINT64_C(9999999999999999999), 1, 20);
    check_number("12345678901234567890.5e-10", UINT64_C(1234567890123456789), 1 - 10, 26);
}

/* 'e' not followed by digits is not an exponent. */
static void test_exponent_boundaries(void **state)
{
    (void)state;
    CHECK("1e", { SR_TOK_NUMBER, "1", 1, 1 }, { SR_TOK_WORD, "e", 1, 2 }, { SR_TOK_EOF, "", 1, 3 });
    CHECK("1e+x", { SR_TOK_NUMBER, "1", 1, 1 }, { SR_TOK_WORD, "e", 1, 2 }, { SR_TOK_PUNCT, "+", 1, 3 },
          { SR_TOK_WORD, "x", 1, 4 });
    CHECK("2*x", { SR_TOK_NUMBER, "2", 1, 1 }, { SR_TOK_PUNCT, "*", 1, 2 }, { SR_TOK_WORD, "x", 1, 3 });
    CHECK("1.5.5", { SR_TOK_NUMBER, "1.5", 1, 1 }, { SR_TOK_NUMBER, ".5", 1, 4 });
    CHECK("3-2", { SR_TOK_NUMBER, "3", 1, 1 }, { SR_TOK_PUNCT, "-", 1, 2 }, { SR_TOK_NUMBER, "2", 1, 3 });
}

static void test_exponent_overflow_flag(void **state)
{
    sr_lexer lx;
    sr_token t;
    const char *big = "1e123456789";
    (void)state;
    sr_lex_init(&lx, big, strlen(big));
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_NUMBER);
    assert_int_equal(t.len, strlen(big));      /* the whole exponent is consumed */
    assert_true(t.overflow);
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_EOF);
    /* a large but bounded exponent is kept as written */
    sr_lex_init(&lx, "1e999", 5);
    sr_lex_next(&lx, &t);
    assert_false(t.overflow);
    assert_int_equal(t.exp10, 999);
    sr_lex_init(&lx, "5e-999", 6);
    sr_lex_next(&lx, &t);
    assert_false(t.overflow);
    assert_int_equal(t.exp10, -999);
}

/* ---- comments, directives, strings -------------------------------------- */

static void test_comments(void **state)
{
    (void)state;
    CHECK("a // line comment\nb", { SR_TOK_WORD, "a", 1, 1 }, { SR_TOK_WORD, "b", 2, 1 });
    CHECK("a /* block\n comment */ b", { SR_TOK_WORD, "a", 1, 1 }, { SR_TOK_WORD, "b", 2, 13 });
    /* POV-Ray nests block comments */
    CHECK("/* a /* b */ c */ x", { SR_TOK_WORD, "x", 1, 19 }, { SR_TOK_EOF, "", 1, 20 });
    CHECK("// only a comment", { SR_TOK_EOF, "", 1, 18 });
    CHECK("1/2", { SR_TOK_NUMBER, "1", 1, 1 }, { SR_TOK_PUNCT, "/", 1, 2 }, { SR_TOK_NUMBER, "2", 1, 3 });
    CHECK("a/**/b", { SR_TOK_WORD, "a", 1, 1 }, { SR_TOK_WORD, "b", 1, 6 });
    CHECK("/* // */ z", { SR_TOK_WORD, "z", 1, 10 });
}

static void test_unterminated_comment(void **state)
{
    sr_lexer lx;
    sr_token t;
    const char *src = "a /* never\nclosed";
    const char *nested = "/* a /* b */ still open";
    (void)state;
    sr_lex_init(&lx, src, strlen(src));
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_WORD);
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_ERROR);
    assert_non_null(lx.error);
    SR_ASSERT_CONTAINS(lx.error, "unterminated");
    SR_ASSERT_CONTAINS(lx.error, "comment");
    /* nested: one close is not enough */
    sr_lex_init(&lx, nested, strlen(nested));
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_ERROR);
}

static void test_directives(void **state)
{
    (void)state;
    CHECK("#declare X = 1;",
          { SR_TOK_DIRECTIVE, "declare", 1, 1 }, { SR_TOK_WORD, "X", 1, 10 }, { SR_TOK_PUNCT, "=", 1, 12 },
          { SR_TOK_NUMBER, "1", 1, 14 }, { SR_TOK_PUNCT, ";", 1, 15 });
    /* POV-Ray allows blanks after '#'; the token's position is the '#' */
    CHECK("  # \tinclude \"colors.inc\"",
          { SR_TOK_DIRECTIVE, "include", 1, 3 }, { SR_TOK_STRING, "colors.inc", 1, 14 }, { SR_TOK_EOF, "", 1, 26 });
    CHECK("#version 3.7;", { SR_TOK_DIRECTIVE, "version", 1, 1 }, { SR_TOK_NUMBER, "3.7", 1, 10 });
}

static void test_strings(void **state)
{
    sr_lexer lx;
    sr_token t;
    (void)state;
    CHECK("\"a b\" \"\"", { SR_TOK_STRING, "a b", 1, 1 }, { SR_TOK_STRING, "", 1, 7 }, { SR_TOK_EOF, "", 1, 9 });
    /* unterminated: at the end of the line or of the file */
    sr_lex_init(&lx, "\"colors.inc\nx", 13);
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_ERROR);
    assert_int_equal(t.line, 1);
    assert_int_equal(t.col, 1);
    SR_ASSERT_CONTAINS(lx.error, "unterminated string");
    sr_lex_init(&lx, "\"abc", 4);
    sr_lex_next(&lx, &t);
    assert_int_equal(t.kind, SR_TOK_ERROR);
    SR_ASSERT_CONTAINS(lx.error, "unterminated string");
}

/* ---- errors and the edges of the input ---------------------------------- */

static void test_bad_characters(void **state)
{
    sr_lexer lx;
    sr_token t;
    /* '[' and ']' are punctuation now (color_map entries) */
    static const char *bad[] = { "@", "$", "`", "~", "\\", "%", "^",
                                 "'", "\x01", "\x7f", "\xc3\xa9", "\xff" };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        sr_lex_init(&lx, bad[i], strlen(bad[i]));
        sr_lex_next(&lx, &t);
        assert_int_equal(t.kind, SR_TOK_ERROR);
        assert_int_equal(t.col, 1);
        SR_ASSERT_CONTAINS(lx.error, "unexpected character");
    }
    /* the lexer moves past a bad character: the next token follows it */
    CHECK("a @ b", { SR_TOK_WORD, "a", 1, 1 }, { SR_TOK_ERROR, "@", 1, 3 }, { SR_TOK_WORD, "b", 1, 5 });
}

static void test_embedded_nul_and_length(void **state)
{
    static const char src[] = { 'a', '\0', 'b' };
    (void)state;
    /* the text need not be NUL-terminated and may hold NUL bytes */
    check_tokens(src, 3, (const want_tok[]){ { SR_TOK_WORD, "a", 1, 1 }, { SR_TOK_ERROR, "", 1, 2 } }, 1);
    {
        sr_lexer lx;
        sr_token t;
        sr_lex_init(&lx, src, 3);
        sr_lex_next(&lx, &t);
        sr_lex_next(&lx, &t);
        assert_int_equal(t.kind, SR_TOK_ERROR);
        assert_int_equal(t.col, 2);
        sr_lex_next(&lx, &t);
        assert_int_equal(t.kind, SR_TOK_WORD);
        assert_int_equal(t.col, 3);
    }
    /* only len bytes are read: "abc" with len 2 is the word "ab" */
    check_tokens("abcdef", 2, (const want_tok[]){ { SR_TOK_WORD, "ab", 1, 1 }, { SR_TOK_EOF, "", 1, 3 } }, 2);
    check_tokens("12345", 3, (const want_tok[]){ { SR_TOK_NUMBER, "123", 1, 1 }, { SR_TOK_EOF, "", 1, 4 } }, 2);
    check_tokens("\"abc\"", 4, (const want_tok[]){ { SR_TOK_ERROR, "", 1, 1 } }, 1);
    {
        sr_lexer lx;
        sr_token t;
        sr_lex_init(&lx, "/* x */", 6);     /* the closing '/' is past len */
        sr_lex_next(&lx, &t);
        assert_int_equal(t.kind, SR_TOK_ERROR);
    }
    check_tokens("", 0, (const want_tok[]){ { SR_TOK_EOF, "", 1, 1 } }, 1);
}

static void test_eof_is_sticky(void **state)
{
    sr_lexer lx;
    sr_token t;
    int i;
    (void)state;
    sr_lex_init(&lx, "x", 1);
    sr_lex_next(&lx, &t);
    for (i = 0; i < 5; i++) {
        sr_lex_next(&lx, &t);
        assert_int_equal(t.kind, SR_TOK_EOF);
        assert_int_equal(t.line, 1);
        assert_int_equal(t.col, 2);
    }
}

static void test_line_and_column_counting(void **state)
{
    (void)state;
    /* CRLF counts one line; tabs and form feeds one column each */
    CHECK("a\r\nb\n\n\tc\f\vd",
          { SR_TOK_WORD, "a", 1, 1 }, { SR_TOK_WORD, "b", 2, 1 }, { SR_TOK_WORD, "c", 4, 2 },
          { SR_TOK_WORD, "d", 4, 5 });
    /* newlines inside a block comment are counted */
    CHECK("/*\n\n\n*/ q", { SR_TOK_WORD, "q", 4, 4 });
}

/* Random bytes never crash the lexer, every token lies inside the text,
 * positions never go backwards, and it reaches EOF. */
static void test_random_bytes(void **state)
{
    static char buf[4096];
    sr_test_rng g = { 9u };
    int k;
    (void)state;
    for (k = 0; k < 500; k++) {
        size_t len = (size_t)(sr_test_next(&g) % sizeof buf), i, steps = 0;
        sr_lexer lx;
        sr_token t;
        int line = 1, col = 1;
        for (i = 0; i < len; i++) {
            uint64_t r = sr_test_next(&g);
            /* half printable, half anything: more tokens of every kind */
            buf[i] = (char)((r & 1) ? (int)(32 + (r >> 8) % 95) : (int)((r >> 8) & 0xff));
        }
        sr_lex_init(&lx, buf, len);
        do {
            sr_lex_next(&lx, &t);
            assert_true(t.text >= buf && t.text + t.len <= buf + len);
            assert_true(t.line > line || (t.line == line && t.col >= col));
            line = t.line;
            col = t.col;
            assert_true(++steps <= len + 1);
        } while (t.kind != SR_TOK_EOF);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_statement_tokens),
        cmocka_unit_test(test_punctuation),
        cmocka_unit_test(test_words),
        cmocka_unit_test(test_numbers),
        cmocka_unit_test(test_long_numbers),
        cmocka_unit_test(test_exponent_boundaries),
        cmocka_unit_test(test_exponent_overflow_flag),
        cmocka_unit_test(test_comments),
        cmocka_unit_test(test_unterminated_comment),
        cmocka_unit_test(test_directives),
        cmocka_unit_test(test_strings),
        cmocka_unit_test(test_bad_characters),
        cmocka_unit_test(test_embedded_nul_and_length),
        cmocka_unit_test(test_eof_is_sticky),
        cmocka_unit_test(test_line_and_column_counting),
        cmocka_unit_test(test_random_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
