/* test_leds_spec.c - port/gpiod: the spec parser, the LED sequence of a
 * render (through the sim backend) and the no-libgpiod stub.
 * Link: port/gpiod/sr_leds.c port/gpiod/sr_leds_spec.c port/gpiod/sr_leds_sim.c
 *       port/gpiod/sr_leds_nogpiod.c port/common/sr_errf.c  (-Iport/gpiod -Iport/common -lcmocka) */
// links: port/gpiod/sr_leds.c port/gpiod/sr_leds_spec.c port/gpiod/sr_leds_sim.c port/gpiod/sr_leds_nogpiod.c port/common/sr_errf.c
#define _DEFAULT_SOURCE 1   /* mkstemp */

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "sr_leds.h"
#include "sr_leds_spec.h"

static char err[256];

static int parse(const char *spec, sr_leds_spec *s)
{
    err[0] = '\0';
    return sr_leds_spec_parse(spec, s, err, sizeof err);
}

static void test_chip_offsets(void **state)
{
    sr_leds_spec s;
    (void)state;
    assert_int_equal(parse("gpiochip0:busy=17,done=27,error=22", &s), 0);
    assert_int_equal(s.kind, SR_LEDS_KIND_CHIP);
    assert_string_equal(s.path, "/dev/gpiochip0");
    assert_int_equal(s.line[SR_LED_BUSY].used, 1);
    assert_int_equal(s.line[SR_LED_BUSY].offset, 17);
    assert_int_equal(s.line[SR_LED_DONE].offset, 27);
    assert_int_equal(s.line[SR_LED_ERROR].offset, 22);
    assert_int_equal(s.every, SR_LEDS_EVERY_DEFAULT);
}

static void test_chip_names_path_every(void **state)
{
    sr_leds_spec s;
    (void)state;
    assert_int_equal(parse("/dev/gpiochip3:error=led-red,every=8,busy=0", &s), 0);
    assert_string_equal(s.path, "/dev/gpiochip3");
    assert_int_equal(s.line[SR_LED_BUSY].offset, 0);
    assert_int_equal(s.line[SR_LED_DONE].used, 0);
    assert_int_equal(s.line[SR_LED_ERROR].offset, -1);
    assert_string_equal(s.line[SR_LED_ERROR].name, "led-red");
    assert_int_equal(s.every, 8);
}

static void test_chip_one_led(void **state)
{
    sr_leds_spec s;
    (void)state;
    assert_int_equal(parse("gpiochip1:done=GPIO27", &s), 0);
    assert_int_equal(s.line[SR_LED_DONE].offset, -1);
    assert_string_equal(s.line[SR_LED_DONE].name, "GPIO27");
    assert_int_equal(s.line[SR_LED_BUSY].used + s.line[SR_LED_ERROR].used, 0);
}

static void test_sim_forms(void **state)
{
    sr_leds_spec s;
    (void)state;
    assert_int_equal(parse("sim", &s), 0);
    assert_int_equal(s.kind, SR_LEDS_KIND_SIM);
    assert_string_equal(s.path, "");
    assert_int_equal(parse("sim:/tmp/leds.log", &s), 0);
    assert_string_equal(s.path, "/tmp/leds.log");
    assert_int_equal(parse("sim,every=4", &s), 0);
    assert_string_equal(s.path, "");
    assert_int_equal(s.every, 4);
    assert_int_equal(parse("sim:/tmp/a,b.log,every=2", &s), 0);
    assert_string_equal(s.path, "/tmp/a,b.log");
    assert_int_equal(s.every, 2);
    /* "simple" is a chip name, not the sim */
    assert_int_equal(parse("simple:busy=1", &s), 0);
    assert_int_equal(s.kind, SR_LEDS_KIND_CHIP);
    assert_string_equal(s.path, "/dev/simple");
}

static void bad(const char *spec, const char *needle)
{
    sr_leds_spec s;
    assert_int_equal(parse(spec, &s), SR_LEDS_BADSPEC);
    assert_non_null(strstr(err, "bad LED spec"));
    if (strstr(err, needle) == NULL)
        fail_msg("'%s': message '%s' lacks '%s'", spec, err, needle);
}

static void test_bad_specs(void **state)
{
    (void)state;
    bad("", "empty");
    bad("gpiochip0", "no ':'");
    bad(":busy=1", "no chip");
    bad("gpiochip0:", "no LED");
    bad("gpiochip0:every=4", "no LED");
    bad("gpiochip0:bsy=1", "unknown key 'bsy'");
    bad("gpiochip0:busy", "not KEY=VALUE");
    bad("gpiochip0:busy=", "busy needs");
    bad("gpiochip0:busy=1,busy=2", "given twice");
    bad("gpiochip0:busy=1,done=1", "both line 1");
    bad("gpiochip0:busy=1,", "trailing comma");
    bad("gpiochip0:busy=99999999", "out of range");
    bad("gpiochip0:busy=1,every=0", "every needs");
    bad("gpiochip0:busy=1,every=x", "every needs");
    bad("gpiochip0:busy=a_name_that_is_much_longer_than_31", "busy needs");
    bad("dev/gpiochip0:busy=1", "absolute path");
    bad("sim:", "needs a file");
    bad("sim,busy=1", "unknown key 'busy'");
    assert_int_equal(sr_leds_spec_parse("sim", NULL, err, sizeof err), SR_LEDS_BADSPEC);
    /* the syntax is spelled out */
    bad("x", "CHIP:busy=LINE");
}

static void test_open_bad_spec(void **state)
{
    sr_leds *leds = (sr_leds *)&leds;
    (void)state;
    assert_int_equal(sr_leds_open(&leds, "nonsense", err, sizeof err), SR_LEDS_BADSPEC);
    assert_null(leds);
}

/* Run a render of `rows` rows through a sim log; return the log text. */
static char *sim_run(const char *opts, int rows, int ok, int twice)
{
    static char text[4096];
    char path[] = "/tmp/sr_leds_testXXXXXX", spec[128];
    sr_leds *leds;
    size_t n;
    FILE *f;
    int fd = mkstemp(path), y, run;

    assert_true(fd >= 0);
    close(fd);
    snprintf(spec, sizeof spec, "sim:%s%s", path, opts);
    assert_int_equal(sr_leds_open(&leds, spec, err, sizeof err), SR_LEDS_OK);
    for (run = 0; run < (twice ? 2 : 1); run++) {
        sr_leds_begin(leds);
        for (y = 1; y <= rows; y++)
            sr_leds_line(leds, y);
        sr_leds_end(leds, run == 0 ? ok : !ok);
    }
    sr_leds_close(leds);
    f = fopen(path, "r");
    assert_non_null(f);
    n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    unlink(path);
    return text;
}

static void test_sequence_ok(void **state)
{
    (void)state;
    /* every=4: rows 4..7 off, 8..11 on; 10 rows end at 10 (on) */
    assert_string_equal(sim_run(",every=4", 10, 1, 0),
                        "busy=1\nbusy=0\nbusy=1\nbusy=0\ndone=1\n");
}

static void test_sequence_error(void **state)
{
    (void)state;
    assert_string_equal(sim_run("", 3, 0, 0), "busy=1\nbusy=0\nerror=1\n");
}

static void test_sequence_default_every(void **state)
{
    (void)state;
    /* default 16: off at 16, on at 32, 40 rows end on */
    assert_string_equal(sim_run("", 40, 1, 0),
                        "busy=1\nbusy=0\nbusy=1\nbusy=0\ndone=1\n");
}

static void test_second_render_clears(void **state)
{
    (void)state;
    assert_string_equal(sim_run(",every=100", 2, 1, 1),
                        "busy=1\nbusy=0\ndone=1\n"
                        "done=0\nbusy=1\nbusy=0\nerror=1\n");
}

static void test_line_outside_render(void **state)
{
    char path[] = "/tmp/sr_leds_testXXXXXX", spec[64], text[64];
    sr_leds *leds;
    size_t n;
    FILE *f;
    int fd = mkstemp(path);
    (void)state;
    assert_true(fd >= 0);
    close(fd);
    snprintf(spec, sizeof spec, "sim:%s,every=1", path);
    assert_int_equal(sr_leds_open(&leds, spec, err, sizeof err), SR_LEDS_OK);
    sr_leds_line(leds, 1);        /* before begin: nothing */
    sr_leds_begin(leds);
    sr_leds_line(leds, -5);       /* nonsense count: nothing */
    sr_leds_end(leds, 1);
    sr_leds_line(leds, 2);        /* after end: nothing */
    sr_leds_close(leds);
    f = fopen(path, "r");
    assert_non_null(f);
    n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    unlink(path);
    assert_string_equal(text, "busy=1\nbusy=0\ndone=1\n");
}

static void test_null_is_ignored(void **state)
{
    (void)state;
    sr_leds_begin(NULL);
    sr_leds_line(NULL, 3);
    sr_leds_end(NULL, 1);
    sr_leds_close(NULL);
    assert_int_equal(sr_leds_open(NULL, "sim", err, sizeof err), SR_LEDS_BADSPEC);
}

static void test_sim_unwritable_warns(void **state)
{
    sr_leds *leds = (sr_leds *)&leds;
    (void)state;
    assert_int_equal(sr_leds_open(&leds, "sim:/nonexistent-dir/x.log", err, sizeof err),
                     SR_LEDS_WARN);
    assert_null(leds);
    assert_non_null(strstr(err, "/nonexistent-dir/x.log"));
}

/* Linked with sr_leds_nogpiod.c: a chip spec warns, clearly. */
static void test_stub_backend(void **state)
{
    sr_leds *leds = (sr_leds *)&leds;
    (void)state;
    assert_int_equal(sr_leds_open(&leds, "gpiochip0:busy=17", err, sizeof err),
                     SR_LEDS_WARN);
    assert_null(leds);
    assert_non_null(strstr(err, "LED support was not built (install libgpiod-dev and rebuild)"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chip_offsets),
        cmocka_unit_test(test_chip_names_path_every),
        cmocka_unit_test(test_chip_one_led),
        cmocka_unit_test(test_sim_forms),
        cmocka_unit_test(test_bad_specs),
        cmocka_unit_test(test_open_bad_spec),
        cmocka_unit_test(test_sequence_ok),
        cmocka_unit_test(test_sequence_error),
        cmocka_unit_test(test_sequence_default_every),
        cmocka_unit_test(test_second_render_clears),
        cmocka_unit_test(test_line_outside_render),
        cmocka_unit_test(test_null_is_ignored),
        cmocka_unit_test(test_sim_unwritable_warns),
        cmocka_unit_test(test_stub_backend),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
