/* test_fixed_prims.c - fixed point's division and square root (real_fixed.c,
 * fixed_arith.h) return exactly what the straightforward forms they replaced
 * returned: a bit-by-bit square root and a 64-bit signed division with its
 * remainder, kept here as the references. Each primitive is compared with
 * its reference on exhaustive ranges, on the edges where the corrections of
 * each algorithm act (perfect squares and their neighbours, quotients at
 * 2^32, ties of the rounding), and on millions of random inputs from a fixed
 * seed (reproducible). Both forms of the 64/32 division are checked on any
 * host: the hardware's and the base-2^16 one of 32-bit targets. Built with
 * SR_FIXED=1, linked with the fixed core (its sr_fx_wsqrt, sr_fx_div64). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "scanray/sr_real.h"
#include "fixed_arith.h"
#include "fixed_native.h"

#if !SR_FIXED
#error "build with -DSR_FIXED=1"
#endif

/* ---- references: the forms the primitives replaced ---------------------- */

/* round(sqrt(w)) bit by bit: the square root fixed point used before */
static sr_real ref_wsqrt(int64_t w)
{
    uint64_t v = (uint64_t)w, res = 0, bit;
    if (w <= 0)
        return 0;
    bit = (uint64_t)1 << ((63 - __builtin_clzll(v)) & ~1);
    while (bit) {
        if (v >= res + bit) {
            v -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    if (v > res)
        res++;
    return res > (uint64_t)INT32_MAX ? INT32_MAX : (sr_real)res;
}

static uint64_t ref_isqrt_floor(uint64_t v)
{
    uint64_t res = 0, bit = (uint64_t)1 << 62;
    while (bit) {
        if (v >= res + bit) {
            v -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return res;
}

/* the division fixed point used before (sr_fixed.h's inline form) */
static int64_t ref_div64(int64_t num, int64_t den)
{
    int64_t q, r;
    if (den == 0)
        return num > 0 ? INT64_MAX / 4 : num < 0 ? -INT64_MAX / 4 : 0;
    q = num / den;
    r = num % den;
    if (r < 0)
        r = -r;
    if (2 * r >= (den < 0 ? -den : den))
        q += ((num < 0) != (den < 0)) ? -1 : 1;
    return q;
}

/* xorshift64*: the same sequence on every run */
static uint64_t sr_rng = 0x9E3779B97F4A7C15ull;
static uint64_t rnd64(void)
{
    sr_rng ^= sr_rng >> 12;
    sr_rng ^= sr_rng << 25;
    sr_rng ^= sr_rng >> 27;
    return sr_rng * 0x2545F4914F6CDD1Dull;
}
/* a random value of a random bit length (1..bits): every magnitude is hit */
static uint64_t rnd_bits(int bits)
{
    int n = 1 + (int)(rnd64() % (uint64_t)bits);
    uint64_t v = rnd64();
    return n >= 64 ? v : (v & (((uint64_t)1 << n) - 1)) | ((uint64_t)1 << (n - 1));
}

/* ---- the 64/32 division -------------------------------------------------- */

static long n_div_checked;

static void check_udiv(uint64_t n, uint32_t d)
{
    uint32_t r1, r2, q1, q2;
    uint64_t q = n / d, r = n % d;
    q1 = sr_fxa_udiv64_32_d16(n, d, &r1);
    q2 = sr_fxa_udiv64_32(n, d, &r2);
    if (q1 != q || r1 != r || q2 != q || r2 != r) {
        printf("udiv64_32(%llu, %u): d16 %u r %u, used %u r %u, want %llu r %llu\n",
               (unsigned long long)n, d, q1, r1, q2, r2, (unsigned long long)q, (unsigned long long)r);
        fail();
    }
    n_div_checked++;
}

static void test_udiv64_32_matches_hardware(void **state)
{
    long i;
    uint32_t d, k;
    (void)state;
    /* every divisor up to 2^16 with numerators at the top of the range */
    for (d = 1; d <= 65536; d++) {
        uint64_t top = (uint64_t)d << 32;
        check_udiv(top - 1, d);
        check_udiv(top - d, d);
        check_udiv(top / 2, d);
        check_udiv(rnd64() % top, d);
    }
    /* divisors near powers of two and near 2^32, numerators near q d */
    for (k = 0; k < 32; k++) {
        for (i = -3; i <= 3; i++) {
            uint64_t dd = ((uint64_t)1 << k) + (uint64_t)i;
            uint64_t q;
            if (dd == 0 || dd > 0xFFFFFFFFu)
                continue;
            d = (uint32_t)dd;
            for (q = 0; q < 40; q++) {
                uint64_t qq = q < 20 ? q : ((uint64_t)d << 32) / d - (q - 20) - 1;
                uint64_t base = qq * d;
                check_udiv(base, d);
                if (base + d - 1 < ((uint64_t)d << 32))
                    check_udiv(base + d - 1, d);
            }
        }
    }
    for (d = 0xFFFFFFFFu; d > 0xFFFFFF00u; d--) {
        check_udiv(((uint64_t)d << 32) - 1, d);
        check_udiv(rnd64() % ((uint64_t)d << 32), d);
    }
    /* random divisors of every bit length, random numerators below d 2^32 */
    for (i = 0; i < 8000000; i++) {
        uint64_t dd = rnd_bits(32);
        d = (uint32_t)dd;
        check_udiv(rnd64() % (dd << 32), d);
    }
    /* the square root's Newton division by y 2^15 */
    for (i = 0; i < 4000000; i++) {
        uint32_t y = 32768u + (uint32_t)(rnd64() % 32769u);
        uint64_t x = i < 1000 ? ((uint64_t)1 << 62) - 1 - (uint64_t)i : rnd64() >> 2;
        if (sr_fxa_div_by_shifted(x, y) != x / ((uint64_t)y << 15))
            fail_msg("div_by_shifted(%llu, %u)", (unsigned long long)x, y);
    }
    printf("udiv64_32: %ld divisions checked\n", n_div_checked);
}

/* ---- the square root ----------------------------------------------------- */

static void check_norm(uint64_t x)
{
    uint32_t t = sr_fxa_isqrt_norm(x);
    uint64_t want = ref_isqrt_floor(x);
    if (t != want) {
        printf("isqrt_norm(%llu) = %u, want %llu\n", (unsigned long long)x, t, (unsigned long long)want);
        fail();
    }
}

static void test_isqrt_norm_is_floor_sqrt(void **state)
{
    long i;
    uint64_t s;
    (void)state;
    /* perfect squares and their neighbours at each end of the range */
    for (s = (uint64_t)1 << 30; s < ((uint64_t)1 << 30) + 300000; s++) {
        check_norm(s * s);
        check_norm(s * s - 1 < ((uint64_t)1 << 60) ? s * s : s * s - 1);
        check_norm(s * s + 2 * s);
    }
    for (s = ((uint64_t)1 << 31) - 300000; s < ((uint64_t)1 << 31); s++) {
        check_norm(s * s);
        check_norm(s * s - 1);
        check_norm(s * s + 2 * s);
    }
    check_norm(((uint64_t)1 << 62) - 1);
    /* each seed interval's ends, where the seed is farthest from the root */
    for (i = 64; i < 256; i++) {
        uint64_t lo = (uint64_t)i << 54;
        check_norm(lo);
        check_norm(lo + ((uint64_t)1 << 54) - 1);
    }
    /* random roots, squared, with a random offset below 2s + 1 */
    for (i = 0; i < 4000000; i++) {
        s = ((uint64_t)1 << 30) + rnd64() % ((uint64_t)1 << 30);
        check_norm(s * s + rnd64() % (2 * s + 1));
        check_norm(((uint64_t)1 << 60) + rnd64() % ((uint64_t)3 << 60));
    }
}

static long n_sqrt_checked;

static void check_wsqrt(int64_t w)
{
    sr_real got = sr_fx_wsqrt(w), want = ref_wsqrt(w);
    if (got != want) {
        printf("sr_fx_wsqrt(%lld) = %d, want %d\n", (long long)w, got, want);
        fail();
    }
    n_sqrt_checked++;
}

static void test_wsqrt_matches_bit_by_bit(void **state)
{
    int64_t w;
    long i;
    uint64_t s;
    (void)state;
    for (w = -1000; w <= (1 << 22); w++)        /* exhaustive, small */
        check_wsqrt(w);
    /* squares, and the rounding points s^2 + s, s^2 + s + 1, at every size */
    for (i = 0; i < 3000000; i++) {
        s = rnd_bits(32) & 0xFFFFFFFFu;
        if (s > 3037000499u)                    /* s^2 + 2s would pass 2^63 */
            s >>= 1;
        check_wsqrt((int64_t)(s * s));
        check_wsqrt((int64_t)(s * s - 1));
        check_wsqrt((int64_t)(s * s + s));
        check_wsqrt((int64_t)(s * s + s + 1));
    }
    for (i = 0; i < 4000000; i++)
        check_wsqrt((int64_t)(rnd_bits(63) & INT64_MAX));
    check_wsqrt(INT64_MAX);
    check_wsqrt(((int64_t)1 << 62) - 1);
    check_wsqrt((int64_t)1 << 62);
    check_wsqrt((int64_t)INT32_MAX * INT32_MAX);
    /* sr_fx_sqrt of Q16.16 values: all of [0, 2^20), then one in every 251 */
    for (i = 0; i < (1 << 20); i++)
        if (sr_fx_sqrt((sr_real)i) != ref_wsqrt((int64_t)i << 16))
            fail_msg("sr_fx_sqrt(%ld)", i);
    for (i = 0; i <= INT32_MAX - 251; i += 251)
        if (sr_fx_sqrt((sr_real)i) != ref_wsqrt((int64_t)i << 16))
            fail_msg("sr_fx_sqrt(%ld)", i);
    printf("wsqrt: %ld roots checked (+ %ld of sr_fx_sqrt)\n", n_sqrt_checked, (1L << 20) + INT32_MAX / 251);
}

/* ---- the rounded division ------------------------------------------------ */

static long n_q_checked;

static sr_real sat32(int64_t v) { return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (sr_real)v; }

/* sr_fx_div64 exactly; sr_fx_div_to32 (32-bit den) once saturated, and
 * exactly while the quotient is under 2^32 */
static void check_div(int64_t num, int64_t den)
{
    int64_t got = sr_fx_div64(num, den), want = ref_div64(num, den);
    if (got != want) {
        printf("sr_fx_div64(%lld, %lld) = %lld, want %lld\n", (long long)num, (long long)den,
               (long long)got, (long long)want);
        fail();
    }
    if (den >= INT32_MIN && den <= INT32_MAX) {
        int64_t g32 = sr_fx_div_to32(num, (int32_t)den);
        int64_t aw = want < 0 ? -want : want;
        if (sat32(g32) != sat32(want) || (aw < ((int64_t)1 << 32) && g32 != want)) {
            printf("sr_fx_div_to32(%lld, %lld) = %lld, want %lld\n", (long long)num, (long long)den,
                   (long long)g32, (long long)want);
            fail();
        }
    }
    n_q_checked++;
}

static int64_t rnd_sign(int64_t v) { return (rnd64() & 1) ? -v : v; }

static void test_div64_matches_signed_division(void **state)
{
    long i;
    int64_t d, k;
    (void)state;
    check_div(5, 0);
    check_div(-5, 0);
    check_div(0, 0);
    for (d = -300; d <= 300; d++)               /* small: every tie and sign */
        for (k = -2000; k <= 2000; k++)
            check_div(k, d);
    /* quotients at the 32-bit edge of the fast path, ties, both signs */
    for (i = 0; i < 2000000; i++) {
        int64_t dd = (int64_t)rnd_bits(30);   /* q dd < 2^63 */
        int64_t q = (int64_t)((uint64_t)0xFFFFFFFFu - rnd64() % 4 + (rnd64() % 4));
        int64_t base = q * dd;
        int64_t off[5] = { 0, dd / 2, (dd + 1) / 2, dd - 1, -(dd / 2) };
        check_div(rnd_sign(base + off[rnd64() % 5]), rnd_sign(dd));
    }
    /* Q16.16 divisions: a 2^16 / b for any a, b */
    for (i = 0; i < 6000000; i++) {
        int32_t a = (int32_t)rnd64(), b = (int32_t)rnd_bits(32);
        b = (rnd64() & 1) && b != INT32_MIN ? -b : b;
        check_div((int64_t)a * SR_FX_ONE, b);
    }
    /* a Q16.16 value over a whole number (k 2^16), and whole over whole */
    for (i = 0; i < 2000000; i++) {
        int32_t a = (int32_t)rnd64(), w = (int32_t)rnd_bits(15) * ((rnd64() & 1) ? -1 : 1);
        check_div((int64_t)a * SR_FX_ONE, w * SR_FX_ONE);
        check_div((int64_t)(a >> 16) * SR_FX_ONE * SR_FX_ONE, w * SR_FX_ONE);
    }
    /* wide numerators and divisors (sr_wdiv, sr_wratio: den up to 2^46) */
    for (i = 0; i < 3000000; i++)
        check_div(rnd_sign((int64_t)(rnd_bits(62))), rnd_sign((int64_t)rnd_bits(47)));
    check_div(INT64_MAX / 2, 1);
    check_div(-(INT64_MAX / 2), 3);
    check_div((int64_t)1 << 47, -(int64_t)0xFFFFFFFFll);
    printf("div64: %ld divisions checked\n", n_q_checked);
}

/* ---- the rounding and saturation of a product ------------------------------ */

static void test_round16_sat_matches_saturate_round16(void **state)
{
    long n;
    (void)state;
    for (n = 0; n < 20000000; n++) {
        int64_t p = (int64_t)rnd_bits(63) * ((rnd64() & 1) ? -1 : 1);
        sr_real want;
        if (n < 1000000)                     /* around the limits of the range */
            p = (int64_t)INT32_MAX * SR_FX_ONE + (int64_t)(rnd64() % 200000) - 100000;
        else if (n < 2000000)
            p = (int64_t)INT32_MIN * SR_FX_ONE + (int64_t)(rnd64() % 200000) - 100000;
        want = sr_fx_saturate(sr_fx_round16(p));
        if (sr_fx_round16_sat(p, 0) != want)
            fail_msg("round16_sat(%lld) = %d, want %d", (long long)p, sr_fx_round16_sat(p, 0), want);
        if (sr_fx_round16(p) == want && sr_fx_round16_sat(p, 1) != want)
            fail_msg("round16_sat(%lld, trap) = %d", (long long)p, sr_fx_round16_sat(p, 1));
    }
}

/* ---- three divisions by one den ------------------------------------------ */

static void check_div3(sr_real x, sr_real y, sr_real z, sr_real den)
{
    sr_real q[3];
    const sr_real a[3] = { x, y, z };
    int i;
#if SR_FIXED_TRAP
    /* the trapping build traps where sr_fx_div would: leave those out */
    if (den == 0)
        return;
    for (i = 0; i < 3; i++)
        if (sat32(ref_div64((int64_t)a[i] * SR_FX_ONE, den)) != ref_div64((int64_t)a[i] * SR_FX_ONE, den))
            return;
#endif
    sr_fx_div3(q, x, y, z, den);
    for (i = 0; i < 3; i++)
        if (q[i] != sat32(ref_div64((int64_t)a[i] * SR_FX_ONE, den)))
            fail_msg("sr_fx_div3: %d / %d = %d, want %d", a[i], den, q[i],
                     sat32(ref_div64((int64_t)a[i] * SR_FX_ONE, den)));
}

static void test_div3_matches_three_divisions(void **state)
{
    static const sr_real edge[] = { 0, 1, -1, 2, 3, 65535, 65536, -65536, 65537, INT32_MAX, INT32_MIN,
                                    INT32_MIN + 1, 1 << 30, -(1 << 30), 0x7FFF, 46341, 1 << 16 | 1 };
    size_t i, j;
    long n;
    (void)state;
    for (i = 0; i < sizeof edge / sizeof edge[0]; i++)
        for (j = 0; j < sizeof edge / sizeof edge[0]; j++)
            check_div3(edge[i], edge[j], edge[(i + 1) % (sizeof edge / sizeof edge[0])], edge[j]);
    for (n = 0; n < 3000000; n++) {
        /* a vector over its length (sr_v3_norm: |a| <= den), then anything */
        sr_real den = (sr_real)rnd_bits(31);
        sr_real x = (sr_real)(rnd64() % ((uint64_t)den + 1)), y = (sr_real)(rnd64() % ((uint64_t)den + 1));
        check_div3((rnd64() & 1) ? -x : x, y, (sr_real)(rnd64() % ((uint64_t)den + 1)), den);
        check_div3((sr_real)rnd64(), (sr_real)rnd_bits(32), -(sr_real)rnd_bits(31),
                   (sr_real)rnd_bits(31) * ((rnd64() & 1) ? -1 : 1));
    }
}

/* Random cases of the tests below: SR_PRIMS_RANDOM in the environment
 * sets their count (10^8 for the check by hand), else the default. */
static long prims_random(long dflt)
{
    const char *e = getenv("SR_PRIMS_RANDOM");
    long n = e ? atol(e) : 0;
    return n > 0 ? n : dflt;
}

/* the reciprocal under div3's common case: below 2^63 / dn, by under 2^-28 */
static void check_recip63(uint32_t dn)
{
    uint64_t want = (((uint64_t)1 << 63) - 1) / dn + 1;   /* ceil: 2^63 / dn itself <= want */
    uint64_t v = sr_fxa_recip63_div(dn);
    /* v <= 2^63 / dn  <=>  v dn <= 2^63;  V - v < 2^-28 V  <=>  v > want (1 - 2^-28) - 1 */
    if (v * dn > ((uint64_t)1 << 63) || v + 1 + (want >> 28) < want)
        fail_msg("recip63(%u) = %llu, 2^63 / dn = %llu", dn, (unsigned long long)v, (unsigned long long)want);
}

static void test_recip63_is_just_below(void **state)
{
    long i, n = prims_random(4000000);
    uint32_t k;
    (void)state;
    for (k = 0; k < 65536; k++) {            /* each 16-bit head at both ends */
        check_recip63(0x80000000u | (k << 15));
        check_recip63(0x80000000u | (k << 15) | 0x7FFFu);
    }
    check_recip63(0x80000000u);
    check_recip63(0xFFFFFFFFu);
    for (i = 0; i < n; i++)
        check_recip63(0x80000000u | (uint32_t)rnd64());
}

/* div3's common case at its edges: |a| up to 2 |den|, ties of the
 * rounding (a 2^17 = (2k + 1) den) and their neighbours, den near 2^31 */
static void test_div3_unit_vectors_and_ties(void **state)
{
    long i, n = prims_random(4000000);
    (void)state;
    for (i = 0; i < n; i++) {
        uint32_t t = (uint32_t)rnd_bits(14), o = 2u * (uint32_t)(rnd64() % 65536u) + 1u;
        sr_real den = (sr_real)(t << 17), a = (sr_real)(o * t);   /* a / den = (k + 1/2) 2^-16 */
        sr_real sg = (rnd64() & 1) ? -1 : 1;
        check_div3(a, a - 1, a + 1, den * sg);
        check_div3(-a, 1 - a, -a - 1, den * sg);
        {
            sr_real d2 = (sr_real)rnd_bits(31), lim = d2 > INT32_MAX / 2 ? INT32_MAX : 2 * d2;
            sr_real x = (sr_real)(rnd64() % ((uint64_t)lim + 1)), y = lim - (sr_real)(rnd64() % 4);
            check_div3(x * sg, -y, lim, d2);
            check_div3((sr_real)(INT32_MAX - (sr_real)(rnd64() % 1000)), x, -x,
                       (sr_real)(INT32_MAX - (sr_real)(rnd64() % 1000)) * sg);
        }
    }
    check_div3(INT32_MIN, INT32_MAX, 0, INT32_MAX);
    check_div3(INT32_MIN, INT32_MAX, 1, INT32_MIN);
    check_div3(INT32_MIN, INT32_MIN + 1, -1, INT32_MIN + 1);
    printf("div3 unit vectors and ties: %ld x 4 cases\n", n);
}

/* ---- products that skip the rounding or the call ------------------------ */

/* sr_mul(a, sr_from_int(i)) the straightforward way: a times i 2^16 in 64
 * bits, rounded back and saturated */
static sr_real ref_mul(sr_real a, sr_real b)
{
    return sr_fx_saturate(sr_fx_round16((int64_t)a * b));
}

static void check_mul_int(sr_real a, int32_t i)
{
    sr_real b = (sr_real)(i * SR_FX_ONE), want = ref_mul(a, b);
#if SR_FIXED_TRAP
    /* the trapping build traps where the product leaves the range */
    if (sr_fx_round16((int64_t)a * b) != want)
        return;
#endif
    if (sr_fx_mul_int(a, i) != want)
        fail_msg("sr_fx_mul_int(%d, %d) = %d, want %d", a, i, sr_fx_mul_int(a, i), want);
    if (sr_mul_hot(a, b) != want)
        fail_msg("sr_mul_hot(%d, %d) = %d, want %d", a, b, sr_mul_hot(a, b), want);
}

static void test_mul_int_and_mul_hot_match_rounded_product(void **state)
{
    static const sr_real edge[] = { 0, 1, -1, 2, 65535, 65536, -65536, INT32_MAX, INT32_MIN, INT32_MIN + 1,
                                    1 << 30, -(1 << 30), 0x7FFF, 46341, 1 << 16 | 1 };
    static const int32_t whole[] = { 0, 1, -1, 2, 3, 255, 256, 1024, 16384, 32767, -32768 };
    size_t i, j;
    long n;
    (void)state;
    for (i = 0; i < sizeof edge / sizeof edge[0]; i++)
        for (j = 0; j < sizeof whole / sizeof whole[0]; j++)
            check_mul_int(edge[i], whole[j]);
    for (n = 0; n < 3000000; n++) {
        uint64_t r = rnd64();
        /* small grid indices on any value, then any whole number */
        check_mul_int((sr_real)r, (int32_t)((r >> 32) % 1025u));
        check_mul_int((sr_real)(r >> 16), (int32_t)(rnd64() % 65536u) - 32768);
        {
            /* and sr_mul_hot on any two values */
            sr_real a = (sr_real)rnd64(), b = (sr_real)(rnd64() >> (rnd64() % 32u));
#if SR_FIXED_TRAP
            if (sr_fx_round16((int64_t)a * b) != ref_mul(a, b))
                continue;
#endif
            if (sr_mul_hot(a, b) != ref_mul(a, b))
                fail_msg("sr_mul_hot(%d, %d) = %d, want %d", a, b, sr_mul_hot(a, b), ref_mul(a, b));
        }
    }
}

/* ---- the 32x32->64 multiply from 16-bit halves (Cortex-M0) --------------- */

static void test_mul_h16_matches_wide_multiply(void **state)
{
    static const int32_t edge[] = { 0, 1, -1, 2, -2, 65535, 65536, -65536, -65535, 32767, 32768,
                                    -32768, INT32_MAX, INT32_MIN, INT32_MIN + 1, 0x7FFF0000, -0x7FFF0000,
                                    0x0000FFFF, 0x00010001, -0x00010001 };
    size_t i, j;
    long n;
    (void)state;
    for (i = 0; i < sizeof edge / sizeof edge[0]; i++)
        for (j = 0; j < sizeof edge / sizeof edge[0]; j++) {
            assert_true(sr_fx_lmul_h16(edge[i], edge[j]) == (int64_t)edge[i] * edge[j]);
            assert_true(sr_fxa_umul_h16((uint32_t)edge[i], (uint32_t)edge[j]) ==
                        (uint64_t)(uint32_t)edge[i] * (uint32_t)edge[j]);
        }
    for (n = 0; n < 10000000; n++) {
        uint64_t r = rnd64();
        int32_t a = (int32_t)r, b = (int32_t)(r >> 32);
        if (sr_fx_lmul_h16(a, b) != (int64_t)a * b ||
            sr_fxa_umul_h16((uint32_t)a, (uint32_t)b) != (uint64_t)(uint32_t)a * (uint32_t)b)
            fail_msg("mul_h16(%d, %d)", a, b);
    }
}

/* ARMv6-M's rounded product without the 64-bit one: the same bits as
 * rounding and saturating the exact product, inside and outside the range */
static void check_mulr(int32_t a, int32_t b)
{
    sr_real want = sr_fx_saturate(sr_fx_round16((int64_t)a * b));
    if (sr_fx_mulr_h16(a, b, 0) != want)
        fail_msg("mulr_h16(%d, %d) = %d, want %d", a, b, sr_fx_mulr_h16(a, b, 0), want);
#if SR_FIXED_TRAP
    if (sr_fx_round16((int64_t)a * b) != want)
        return;                              /* the trapping form traps here */
#endif
    if (sr_fx_mulr_h16(a, b, 1) != want)
        fail_msg("mulr_h16(%d, %d, trap)", a, b);
}

static void test_mulr_h16_matches_rounded_product(void **state)
{
    static const int32_t edge[] = { 0, 1, -1, 2, -2, 0x7FFF, 0x8000, -0x8000, 65535, 65536, -65536, -65535,
                                    46340 << 8, 46341 << 8, -(46341 << 8), INT32_MAX, INT32_MIN,
                                    INT32_MIN + 1, 0x7FFF0000, -0x7FFF0000, 0x00010001, -0x00010001 };
    size_t i, j;
    long n, count = prims_random(10000000);
    (void)state;
    for (i = 0; i < sizeof edge / sizeof edge[0]; i++)
        for (j = 0; j < sizeof edge / sizeof edge[0]; j++)
            check_mulr(edge[i], edge[j]);
    for (n = 0; n < count; n++) {
        uint64_t r = rnd64();
        /* any two values, then two of random lengths (most products in range) */
        check_mulr((int32_t)r, (int32_t)(r >> 32));
        uint32_t x = (uint32_t)rnd_bits(32);
        check_mulr((int32_t)((r & 1) ? 0u - x : x), (int32_t)(rnd_bits(32) >> (r >> 59)));
    }
    printf("mulr_h16: %ld x 2 products checked\n", count);
}

/* ---- the FPU forms of 64-bit hosts (fixed_native.h) ---------------------- */

#if SR_FX_NATIVE
/* round(sqrt(x)) and the rounded n / d from the double square root and
 * divide, against the bit-by-bit root and the integer division, over every
 * magnitude and at the points where the estimate can be one off: whole
 * roots and half-way points s^2 + s, s^2 + s + 1 (sqrt_round); exact
 * multiples, ties 2r = d and n / d just under a whole number (udiv_round).
 * sr_fx_wsqrt and sr_fx_div3 use them on this host: the tests above check
 * those entry points too. */
static void test_native_forms_match_integer_ones(void **state)
{
    long i;
    (void)state;
    for (i = 1; i < (1L << 22); i++)
        if (sr_fxn_sqrt_round((uint64_t)i) != (uint32_t)ref_wsqrt(i))
            fail_msg("sr_fxn_sqrt_round(%ld)", i);
    for (i = 0; i < 4000000; i++) {
        uint64_t s = rnd_bits(31), x;
        int k;
        for (k = 0; k < 5; k++) {
            x = k == 0 ? s * s : k == 1 ? s * s - 1 : k == 2 ? s * s + s : k == 3 ? s * s + s + 1
                                                                          : rnd_bits(62);
            if (x == 0 || x >= ((uint64_t)1 << 62))
                continue;
            if (sr_fxn_sqrt_round(x) != (uint32_t)ref_wsqrt((int64_t)x))
                fail_msg("sr_fxn_sqrt_round(%llu) = %u, want %d", (unsigned long long)x, sr_fxn_sqrt_round(x),
                         ref_wsqrt((int64_t)x));
        }
    }
    for (i = 0; i < 6000000; i++) {
        uint32_t d = (uint32_t)rnd_bits(32);
        uint64_t q = rnd_bits(53) / d, n, want;
        int k;
        for (k = 0; k < 5; k++) {
            n = k == 0 ? q * d : k == 1 ? q * d + d / 2 : k == 2 ? q * d + (d - 1) / 2
                : k == 3 ? q * d + d - 1 : rnd_bits(53);
            if (n >= ((uint64_t)1 << 53))
                continue;
            want = n / d + (n % d >= d - n % d);
            if (sr_fxn_udiv_round(n, d) != want)
                fail_msg("sr_fxn_udiv_round(%llu, %u) = %llu, want %llu", (unsigned long long)n, d,
                         (unsigned long long)sr_fxn_udiv_round(n, d), (unsigned long long)want);
        }
    }
    printf("native: the FPU forms are in use on this host\n");
}
#else
static void test_native_forms_match_integer_ones(void **state)
{
    (void)state;
    printf("native: this target uses the integer forms only (tested above)\n");
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_udiv64_32_matches_hardware),
        cmocka_unit_test(test_isqrt_norm_is_floor_sqrt),
        cmocka_unit_test(test_wsqrt_matches_bit_by_bit),
        cmocka_unit_test(test_div64_matches_signed_division),
        cmocka_unit_test(test_round16_sat_matches_saturate_round16),
        cmocka_unit_test(test_div3_matches_three_divisions),
        cmocka_unit_test(test_recip63_is_just_below),
        cmocka_unit_test(test_div3_unit_vectors_and_ties),
        cmocka_unit_test(test_mul_h16_matches_wide_multiply),
        cmocka_unit_test(test_mulr_h16_matches_rounded_product),
        cmocka_unit_test(test_mul_int_and_mul_hot_match_rounded_product),
        cmocka_unit_test(test_native_forms_match_integer_ones),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
