/* test_fixed_ops.c - the Q16.16 operations of sr_fixed.h, built with
 * SR_FIXED=1 SR_FIXED_TRAP=1 (the Makefile builds it so): exact rounding,
 * saturation where asked for, and a trap - not a wrapped value - when a
 * checked operation overflows. The trap is observed in a forked child. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <signal.h>
#include <stdint.h>
#include <sys/wait.h>
#include <unistd.h>

#include "scanray/sr_real.h"
#include "encode.h"

#if !SR_FIXED || !SR_FIXED_TRAP
#error "build with -DSR_FIXED=1 -DSR_FIXED_TRAP=1"
#endif

/* volatile: keep the compiler from folding the operations at build time */
static volatile sr_real sr_big = 30000 * 65536, sr_small = 3, sr_zero = 0;

static int sr_dies(void (*fn)(void))
{
    int status;
    pid_t pid = fork();
    if (pid == 0) {
        /* cmocka catches SIGILL to report a crash: the child must die of it */
        signal(SIGILL, SIG_DFL);
        signal(SIGTRAP, SIG_DFL);
        fn();
        _exit(0);
    }
    waitpid(pid, &status, 0);
    return WIFSIGNALED(status) && (WTERMSIG(status) == SIGILL || WTERMSIG(status) == SIGTRAP);
}

static void sr_do_mul_overflow(void) { (void)sr_mul(sr_big, sr_big); }
static void sr_do_div_overflow(void) { (void)sr_div(sr_big, sr_small); }
static void sr_do_div_zero(void) { (void)sr_div(sr_big, sr_zero); }
static void sr_do_wto_overflow(void) { (void)sr_wto(sr_wmul(sr_big, sr_big)); }
static void sr_do_int_overflow(void) { (void)sr_from_int(40000); }
static void sr_do_saturating(void)
{
    if (sr_smul(sr_big, sr_big) != INT32_MAX || sr_sdiv(sr_big, sr_small) != INT32_MAX ||
        sr_sdiv(-sr_big, sr_zero) != INT32_MIN)
        _exit(3);
}

static void test_checked_ops_trap(void **state)
{
    (void)state;
    assert_true(sr_dies(sr_do_mul_overflow));
    assert_true(sr_dies(sr_do_div_overflow));
    assert_true(sr_dies(sr_do_div_zero));
    assert_true(sr_dies(sr_do_wto_overflow));
    assert_true(sr_dies(sr_do_int_overflow));
}

static void test_saturating_ops_do_not_trap(void **state)
{
    int status;
    pid_t pid;
    (void)state;
    pid = fork();
    if (pid == 0) {
        sr_do_saturating();
        _exit(0);
    }
    waitpid(pid, &status, 0);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
}

static void test_rounding(void **state)
{
    (void)state;
    assert_int_equal(SR_R(1.5), 98304);
    assert_int_equal(SR_R(-0.5), -32768);
    assert_int_equal(sr_mul(SR_R(1.5), SR_R(2)), SR_R(3));
    assert_int_equal(sr_mul(1, 1), 0);            /* 2^-32 rounds to 0 */
    assert_int_equal(sr_mul(1, 32768), 1);        /* exactly half a step rounds up */
    assert_int_equal(sr_div(SR_R(1), SR_R(3)), 21845);   /* 0.333328 (21845.33 -> 21845) */
    assert_int_equal(sr_div(SR_R(2), SR_R(3)), 43691);   /* 43690.67 -> 43691 */
    assert_int_equal(sr_div(SR_R(-2), SR_R(3)), -43691);
    assert_int_equal(sr_floor_int(SR_R(-0.25)), -1);
    assert_int_equal(sr_sqrt(SR_R(2)), 92682);     /* 1.414215 */
    assert_int_equal(sr_wsqrt(sr_wmul(SR_R(300), SR_R(300))), SR_R(300)); /* past 181^2 */
}

/* issue 9: the wide helpers the range argument rests on */
static void test_wide_ratio_and_accumulator(void **state)
{
    sr_acc acc = 0;
    int i;
    (void)state;
    /* ratios of Q32.32 values far past Q16.16, never overflowing */
    assert_int_equal(sr_wratio((int64_t)1 << 60, (int64_t)1 << 61), SR_R(0.5));
    assert_int_equal(sr_wratio(sr_wfrom(SR_R(3)), sr_wfrom(SR_R(3))), SR_R(1));
    assert_int_equal(sr_wratio(0, (int64_t)1 << 62), 0);
    assert_int_equal(sr_wratio(sr_wfrom(SR_R(1)), (int64_t)16383 << 46), 0);  /* 2^-44: below a step */
    assert_int_equal(sr_wratio(sr_wfrom(SR_R(0.001)), sr_wfrom(SR_R(16000))), 0);
    assert_int_equal(sr_wratio(sr_wfrom(SR_R(1)), sr_wfrom(SR_R(4))), SR_R(0.25));
    /* 65536 samples of 30000 sum to ~2^47 raw; their mean is 30000 again */
    for (i = 0; i < 65536; i++)
        acc = sr_acc_add(acc, SR_R(30000));
    assert_int_equal(sr_acc_mean(acc, 65536), SR_R(30000));
    acc = sr_acc_add(sr_acc_add(0, SR_R(-32768)), SR_R(32767));
    assert_int_equal(sr_acc_mean(acc, 2), SR_R(-0.5));
}

/* The output table keeps each threshold in 16 bits (encode.h): every byte
 * must still be the one the full Q16.16 thresholds give, for each curve,
 * including gamma 0.001, whose top thresholds round to exactly 1.0 (65536
 * steps, one more than 16 bits hold), and gamma 10, whose lowest round to
 * 0. The reference is encode.c's formula in 32 bits and a linear search. */
static sr_real ref_curve(int b, int linear, unsigned gamma_milli)
{
    sr_real v = sr_div(sr_from_int(2 * b - 1), SR_R(510));
    if (linear || gamma_milli == 1000)
        return v;
    if (gamma_milli == 0)
        return v <= SR_R(0.04045) ? sr_div(v, SR_R(12.92))
                                  : sr_pow(sr_div(v + SR_R(0.055), SR_R(1.055)), SR_R(2.4));
    return sr_pow(v, sr_div(sr_from_int((int32_t)gamma_milli), SR_R(1000)));
}

/* with the scene's assumed_gamma G (0: none): the value whose light v^G is it */
static sr_real ref_threshold(int b, int linear, unsigned gamma_milli, sr_real assumed)
{
    sr_real lin = ref_curve(b, linear, gamma_milli);
    if (!linear && assumed > 0 && assumed != SR_R(1))
        lin = sr_pow(lin, sr_div(SR_R(1), assumed));
    return lin;
}

static void test_encoding_16_bit_table_is_exact(void **state)
{
    static const unsigned gammas[] = { 0, 1000, 2200, 1, 450, 10000 };
    static const sr_real assumed[] = { 0, SR_R(2.2), SR_R(0.5) };
    size_t g, a;
    int linear, reached_one = 0, reached_zero = 0;
    (void)state;
    for (a = 0; a < sizeof assumed / sizeof assumed[0]; a++)
    for (linear = 0; linear < 2; linear++)
        for (g = 0; g < sizeof gammas / sizeof gammas[0]; g++) {
            sr_encoding e;
            sr_real t[256];
            int32_t c;
            int b;
            sr_encoding_build(&e, linear, gammas[g], assumed[a]);
            for (b = 1; b < 256; b++) {
                t[b] = ref_threshold(b, linear, gammas[g], assumed[a]);
                reached_one |= t[b] >= SR_FX_ONE;
                reached_zero |= t[b] == 0;
            }
            /* every threshold, one step either side, and a stride between */
            for (b = 1; b < 256; b++)
                for (c = t[b] - 1; c <= t[b] + 1; c++) {
                    int want = 0, k;
                    for (k = 1; k < 256; k++)
                        if (t[k] <= c)
                            want = k;
                    assert_int_equal(sr_encode(&e, c), want);
                }
            for (c = -SR_FX_ONE; c <= 2 * SR_FX_ONE; c += 97) {
                int want = 0, k;
                for (k = 1; k < 256; k++)
                    if (t[k] <= c)
                        want = k;
                assert_int_equal(sr_encode(&e, c), want);
            }
        }
    assert_true(reached_one);   /* the premises: some threshold needed the 17th bit, */
    assert_true(reached_zero);  /* and some were 0 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_checked_ops_trap),
        cmocka_unit_test(test_saturating_ops_do_not_trap),
        cmocka_unit_test(test_rounding),
        cmocka_unit_test(test_wide_ratio_and_accumulator),
        cmocka_unit_test(test_encoding_16_bit_table_is_exact),
    };
    return cmocka_run_group_tests_name("fixed-point operations", tests, NULL, NULL);
}
