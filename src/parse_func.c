/* parse_func.c - the built-in functions beyond sqrt/abs/sin/cos/radians/
 * pow/min/max (those stay in parse_expr.c), with POV-Ray's meaning:
 *
 *   mod(a,b)  fmod: a - b*int(a/b), the sign of a     int(a)   toward zero
 *   div(a,b)  int(a/b)                                floor(a) ceil(a)
 *   tan atan atan2(y,x) asin acos (radians)           degrees(a)
 *   exp(a) ln(a) log(a) (base 10)
 *   vlength(v) vnormalize(v) vdot(a,b) vcross(a,b) vrotate(v,<deg x,y,z>)
 *
 * mod, div, int, floor and ceil are exact in both maths (float: binary long
 * division by exact subtractions; fixed point: integer operations on the
 * Q16.16 steps), so a scene computing integers with them gets the same
 * numbers as POV-Ray's doubles. The others are series on sr_real (fixed
 * point keeps its range: arguments whose result would leave the parse range
 * are refused at the function's line:col, before any overflow).
 */
#include "parse.h"
#include "util.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

#define SR_FN_SQRT3 SR_R(1.7320508075688772)
#define SR_FN_TAN_PI_12 SR_R(0.2679491924311227)   /* tan(15 degrees) */
#define SR_FN_LN2 SR_R(0.6931471805599453)
#define SR_FN_INV_LN10 SR_R(0.4342944819032518)
#define SR_FN_DEG_PER_RAD SR_R(57.29577951308232)
#define SR_FN_SQRT2 SR_R(1.4142135623730951)
#if SR_FIXED
#define SR_FN_EXP_MAX SR_R(9.70)      /* e^9.70 < 16383 */
#else
#define SR_FN_EXP_MAX SR_R(34.5)      /* e^34.5 < 1e15 */
#endif

/* toward zero */
static sr_real sr_fn_trunc(sr_real a)
{
#if SR_FIXED
    return a >= 0 ? (sr_real)(a & ~(SR_FX_ONE - 1)) : -(sr_real)((-a) & ~(SR_FX_ONE - 1));
#else
    if (!(sr_abs(a) < SR_R(8388608)))   /* 2^23: a float this large is an integer */
        return a;
    return (sr_real)(int32_t)a;
#endif
}

static sr_real sr_fn_floor(sr_real a)
{
    sr_real t = sr_fn_trunc(a);
    return t > a ? t - SR_R(1) : t;
}

static sr_real sr_fn_ceil(sr_real a)
{
    sr_real t = sr_fn_trunc(a);
    return t < a ? t + SR_R(1) : t;
}

/* fmod(a, b), b != 0, exactly. Float: subtract b*2^k from |a| for k from the
 * largest that fits down to 0; each difference lies within a factor 2 of
 * its operands, so it is exact (Sterbenz). The loops are bounded by the
 * exponent range (< 300 doublings). */
static sr_real sr_fn_fmod(sr_real a, sr_real b)
{
#if SR_FIXED
    return (sr_real)(a % b);
#else
    sr_real r = sr_abs(a), d = sr_abs(b), t = d;
    int k = 0, i;
    while (t <= r * SR_R(0.5) && k < 300) {
        t *= SR_R(2);
        k++;
    }
    for (i = 0; i <= k; i++) {
        if (r >= t)
            r -= t;
        t *= SR_R(0.5);
    }
    return a < 0 ? -r : r;
#endif
}

/* atan(x) for 0 <= x <= 1: above tan(15 deg), atan(x) = 30 deg +
 * atan((x*sqrt3 - 1)/(x + sqrt3)); then |x| <= 0.268 and the series to x^11
 * is within 2e-8. */
static sr_real sr_fn_atan_unit(sr_real x)
{
    int shifted = x > SR_FN_TAN_PI_12;
    sr_real s, r;
    if (shifted)
        x = sr_div(sr_mul(x, SR_FN_SQRT3) - SR_R(1), x + SR_FN_SQRT3);
    s = sr_mul(x, x);
    r = SR_R(1) - sr_mul(s, SR_R(1.0 / 3) - sr_mul(s, SR_R(0.2) - sr_mul(s, SR_R(1.0 / 7)
                        - sr_mul(s, SR_R(1.0 / 9) - sr_mul(s, SR_R(1.0 / 11))))));
    r = sr_mul(x, r);
    return shifted ? r + SR_PI / 6 : r;
}

/* atan2(y, x) in (-pi, pi]; atan2(0, 0) = 0 as C's */
static sr_real sr_fn_atan2(sr_real y, sr_real x)
{
    sr_real ax = sr_abs(x), ay = sr_abs(y), t;
    if (ax == 0 && ay == 0)
        return 0;
    t = ay <= ax ? sr_fn_atan_unit(sr_div(ay, ax)) : SR_PI / 2 - sr_fn_atan_unit(sr_div(ax, ay));
    if (x < 0)
        t = SR_PI - t;
    return y < 0 ? -t : t;
}

/* ln(a), a > 0: a = m 2^k with m in [sqrt(1/2), sqrt(2)), then
 * ln m = 2 atanh(s), s = (m-1)/(m+1), |s| < 0.172 (series to s^11). */
static sr_real sr_fn_ln(sr_real a)
{
    int k = 0;
    sr_real s, s2, r;
    while (a >= SR_FN_SQRT2 && k < 200) {
        a = a / 2;
        k++;
    }
    while (a < SR_FN_SQRT2 / 2 && k > -200) {
        a = a * 2;
        k--;
    }
    s = sr_div(a - SR_R(1), a + SR_R(1));
    s2 = sr_mul(s, s);
    r = SR_R(1) + sr_mul(s2, SR_R(1.0 / 3) + sr_mul(s2, SR_R(0.2) + sr_mul(s2, SR_R(1.0 / 7)
                        + sr_mul(s2, SR_R(1.0 / 9) + sr_mul(s2, SR_R(1.0 / 11))))));
    return sr_mul(SR_FN_LN2, sr_from_int(k)) + 2 * sr_mul(s, r);
}

static int sr_fn_range(sr_parser *p, sr_real x, int line, int col)
{
    if (!(x <= SR_PARSE_VALUE_MAX && x >= -SR_PARSE_VALUE_MAX))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "value out of range", SR_PARSE_RANGE_TEXT, "");
    return 0;
}

/* a wide value (a dot product's sum) back to sr_real, range-checked first */
static int sr_fn_from_wide(sr_parser *p, sr_wide w, int line, int col, sr_real *out)
{
    sr_wide lim = sr_wfrom(SR_PARSE_VALUE_MAX);
    if (!(w <= lim && w >= -lim))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "value out of range", SR_PARSE_RANGE_TEXT, "");
    *out = sr_wto(w);
    return 0;
}

static sr_wide sr_fn_wdot(const sr_real *a, const sr_real *b)
{
    return sr_wmul(a[0], b[0]) + sr_wmul(a[1], b[1]) + sr_wmul(a[2], b[2]);
}

/* '(' arg (',' arg)* ')': floats, or vectors (a float is promoted to
 * <f,f,f>, as POV-Ray does; a colour is refused) */
static int sr_fn_args(sr_parser *p, sr_value *args, int n, int vectors)
{
    int i, j;
    SR_TRY(sr_expect_punct(p, '('));
    for (i = 0; i < n; i++) {
        int line, col;
        if (i)
            SR_TRY(sr_expect_punct(p, ','));
        line = p->tok.line;
        col = p->tok.col;
        if (!vectors) {
            sr_memzero(&args[i], sizeof args[i]);
            args[i].kind = SR_V_FLOAT;
            SR_TRY(sr_parse_float(p, &args[i].v[0]));
            continue;
        }
        SR_TRY(sr_parse_expression(p, &args[i]));
        if (args[i].kind == SR_V_FLOAT) {
            for (j = 1; j < 3; j++)
                args[i].v[j] = args[i].v[0];
            args[i].kind = SR_V_VECTOR;
        }
        if (args[i].kind != SR_V_VECTOR)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "expected a vector", "", "");
    }
    return sr_expect_punct(p, ')');
}

static void sr_fn_result_float(sr_value *out, sr_real x)
{
    sr_memzero(out, sizeof *out);
    out->kind = SR_V_FLOAT;
    out->v[0] = x;
}

static void sr_fn_result_vector(sr_value *out, sr_real x, sr_real y, sr_real z)
{
    sr_memzero(out, sizeof *out);
    out->kind = SR_V_VECTOR;
    out->v[0] = x;
    out->v[1] = y;
    out->v[2] = z;
}

/* v rotated by r degrees about x, then y, then z (POV-Ray's rotate: the
 * left-handed sense, as its Compute_Rotation_Transform) */
static int sr_fn_vrotate(sr_parser *p, const sr_real *v, const sr_real *r, int line, int col, sr_value *out)
{
    sr_real c[3];
    int axis;
    c[0] = v[0];
    c[1] = v[1];
    c[2] = v[2];
    for (axis = 0; axis < 3; axis++) {
        int a = (axis + 1) % 3, b = (axis + 2) % 3;   /* x: y,z  y: z,x  z: x,y */
        sr_real rad, cs, sn, ca, cb;
        if (sr_abs(r[axis]) > SR_R(1.0e6))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "angle out of range", "", "");
        if (r[axis] == 0)
            continue;
        rad = sr_mul(sr_div(r[axis], SR_R(180)), SR_PI);
        cs = sr_cos(rad);
        sn = sr_sin(rad);
        /* a' = a cos - b sin, b' = a sin + b cos; |a'|,|b'| <= the length */
        ca = sr_mul(c[a], cs) - sr_mul(c[b], sn);
        cb = sr_mul(c[a], sn) + sr_mul(c[b], cs);
        c[a] = ca;
        c[b] = cb;
    }
    sr_fn_result_vector(out, c[0], c[1], c[2]);
    for (axis = 0; axis < 3; axis++)
        SR_TRY(sr_fn_range(p, c[axis], line, col));
    return 0;
}

int sr_parse_function(sr_parser *p, int fn, sr_value *out)
{
    sr_value a[2];
    sr_real x, y;
    int line = p->tok.line, col = p->tok.col;
    int nargs = (fn == SR_FN_MOD || fn == SR_FN_DIV || fn == SR_FN_ATAN2 || fn == SR_FN_VDOT ||
                 fn == SR_FN_VCROSS || fn == SR_FN_VROTATE) ? 2 : 1;
    int vectors = fn >= SR_FN_VLENGTH;
    sr_next(p);
    SR_TRY(sr_fn_args(p, a, nargs, vectors));
    x = a[0].v[0];
    y = a[1].v[0];
    switch (fn) {
    case SR_FN_MOD:
    case SR_FN_DIV: {
        sr_real m, q;
        if (y == 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "division by zero", "", "");
        m = sr_fn_fmod(x, y);
        if (fn == SR_FN_MOD) {
            sr_fn_result_float(out, m);
            return 0;
        }
#if SR_FIXED
        {
            int32_t qi = x / y;       /* the steps' quotient, truncated */
            if (qi > SR_FX_SCENE_MAX || qi < -SR_FX_SCENE_MAX)
                return sr_fn_range(p, SR_REAL_MAX, line, col);
            q = sr_from_int(qi);
        }
#else
        /* a - mod(a,b) is an exact multiple of b: the quotient is that integer */
        if (sr_parse_arith('/', x - m, y, &q) < 0)
            return sr_fn_range(p, SR_REAL_MAX, line, col);
        q = sr_fn_trunc(q);
#endif
        sr_fn_result_float(out, q);
        return 0;
    }
    case SR_FN_INT:
        sr_fn_result_float(out, sr_fn_trunc(x));
        return 0;
    case SR_FN_FLOOR:
        sr_fn_result_float(out, sr_fn_floor(x));
        return sr_fn_range(p, out->v[0], line, col);
    case SR_FN_CEIL:
        sr_fn_result_float(out, sr_fn_ceil(x));
        return sr_fn_range(p, out->v[0], line, col);
    case SR_FN_TAN: {
        sr_real c, t;
        if (sr_abs(x) > SR_R(1.0e6))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "angle out of range", "", "");
        c = sr_cos(x);
        if (c == 0 || sr_parse_arith('/', sr_sin(x), c, &t) < 0)
            return sr_fn_range(p, SR_REAL_MAX, line, col);
        sr_fn_result_float(out, t);
        return 0;
    }
    case SR_FN_ATAN:
        sr_fn_result_float(out, sr_fn_atan2(x, SR_R(1)));
        return 0;
    case SR_FN_ATAN2:
        sr_fn_result_float(out, sr_fn_atan2(x, y));
        return 0;
    case SR_FN_ASIN:
    case SR_FN_ACOS: {
        sr_real c;
        if (x > SR_R(1) || x < SR_R(-1))
            return sr_fail_at(p, SR_ERR_RANGE, line, col,
                              fn == SR_FN_ASIN ? "asin" : "acos", " of a number beyond -1..1", "");
        c = sr_sqrt(sr_mul(SR_R(1) - x, SR_R(1) + x));
        sr_fn_result_float(out, fn == SR_FN_ASIN ? sr_fn_atan2(x, c) : sr_fn_atan2(c, x));
        return 0;
    }
    case SR_FN_DEGREES:
        if (sr_parse_arith('*', x, SR_FN_DEG_PER_RAD, &x) < 0)
            return sr_fn_range(p, SR_REAL_MAX, line, col);
        sr_fn_result_float(out, x);
        return 0;
    case SR_FN_EXP:
        if (x > SR_FN_EXP_MAX)
            return sr_fn_range(p, SR_REAL_MAX, line, col);
#if SR_FIXED
        if (x < SR_R(-12))            /* e^-12 < 2^-17: below the format's step */
            x = SR_R(-12);
#endif
        sr_fn_result_float(out, sr_pow(SR_R(2.718281828459045), x));
        return sr_fn_range(p, out->v[0], line, col);
    case SR_FN_LN:
    case SR_FN_LOG:
        if (x <= 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, fn == SR_FN_LN ? "ln" : "log",
                              " of a number <= 0", "");
        x = sr_fn_ln(x);
        sr_fn_result_float(out, fn == SR_FN_LN ? x : sr_mul(x, SR_FN_INV_LN10));
        return 0;
    case SR_FN_VLENGTH:
    case SR_FN_VNORMALIZE: {
        sr_real len = sr_wsqrt(sr_fn_wdot(a[0].v, a[0].v));
        int i;
        if (fn == SR_FN_VLENGTH) {
            sr_fn_result_float(out, len);
            return sr_fn_range(p, len, line, col);
        }
        if (len == 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "vnormalize of a zero-length vector", "", "");
        *out = a[0];
        for (i = 0; i < 3; i++)   /* |v_i| <= len: the quotient stays within 1 */
            out->v[i] = sr_div(a[0].v[i], len);
        return 0;
    }
    case SR_FN_VDOT:
        sr_fn_result_float(out, 0);
        return sr_fn_from_wide(p, sr_fn_wdot(a[0].v, a[1].v), line, col, &out->v[0]);
    case SR_FN_VCROSS: {
        const sr_real *u = a[0].v, *v = a[1].v;
        int i;
        sr_fn_result_vector(out, 0, 0, 0);
        for (i = 0; i < 3; i++) {
            int j = (i + 1) % 3, k = (i + 2) % 3;
            SR_TRY(sr_fn_from_wide(p, sr_wmul(u[j], v[k]) - sr_wmul(u[k], v[j]), line, col, &out->v[i]));
        }
        return 0;
    }
    case SR_FN_VROTATE:
        return sr_fn_vrotate(p, a[0].v, a[1].v, line, col, out);
    }
    return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "unknown function", "", "");
}

#else
typedef int sr_parse_func_compiled_out;   /* ISO C: no empty translation unit */
#endif
