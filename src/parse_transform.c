/* parse_transform.c - rotate, scale, translate, matrix and transform { }
 * on objects, and #declare'd transforms.
 *
 * POV-Ray's meaning: each item is applied after the ones before it, to the
 * object as it stands (p' = M p + t). rotate <x,y,z> turns about x, then y,
 * then z, by degrees, in POV-Ray's (left-handed) sense; matrix <a,...,l> is
 * x' = a x + d y + g z + j, y' = b x + e y + h z + k, z' = c x + f y + i z + l;
 * transform { ... } composes its items, inverse anywhere in it inverts the
 * whole block (as POV-Ray's Parse_Transform_Block does), transform NAME
 * applies a declared one.
 *
 * As in POV-Ray, an object keeps its own cheap form while it can: translate
 * and uniform scale move and size a sphere, box or plane; rotate turns a
 * sphere's centre; a non-uniform scale sizes a box's corners; a plane takes
 * every transform into its normal and distance. Anything else (a rotated
 * box, a non-uniformly scaled sphere, a matrix) makes the object
 * SR_OBJ_TRANSFORMED: its shape as parsed so far, and the transform from
 * there on, kept both ways (rays go in through the inverse: transform.c).
 * Every product and sum is checked against the parse range (fixed point).
 */
#include "parse.h"
#include "util.h"

#if SR_ENABLE_PARSER   /* sr_config.h: 0 leaves the parser out */

static void sr_m3_identity(sr_real m[3][3])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            m[i][j] = i == j ? SR_R(1) : SR_R(0);
}

void sr_xf_identity(sr_xf *x)
{
    sr_m3_identity(x->m);
    sr_m3_identity(x->mi);
    x->t = x->ti = sr_v3(0, 0, 0);
}

static int sr_range(sr_parser *p, int line, int col)
{
    return sr_fail_at(p, SR_ERR_RANGE, line, col, "transform out of range", SR_PARSE_RANGE_TEXT, "");
}

/* out = a b (3x3), checked */
static int sr_m3_mul(sr_parser *p, sr_real a[3][3], sr_real b[3][3], sr_real out[3][3], int line, int col)
{
    sr_real r[3][3];
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            sr_real s = 0, q;
            for (k = 0; k < 3; k++)
                if (sr_parse_arith('*', a[i][k], b[k][j], &q) < 0 || sr_parse_arith('+', s, q, &s) < 0)
                    return sr_range(p, line, col);
            r[i][j] = s;
        }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            out[i][j] = r[i][j];
    return 0;
}

/* out = m v + t, checked */
static int sr_m3_apply(sr_parser *p, sr_real m[3][3], sr_vec3 v, sr_vec3 t, sr_vec3 *out, int line, int col)
{
    const sr_real *vv = &v.x, *tt = &t.x;
    sr_real r[3];
    int i, k;
    for (i = 0; i < 3; i++) {
        sr_real s = tt[i], q;
        for (k = 0; k < 3; k++)
            if (sr_parse_arith('*', m[i][k], vv[k], &q) < 0 || sr_parse_arith('+', s, q, &s) < 0)
                return sr_range(p, line, col);
        r[i] = s;
    }
    *out = sr_v3(r[0], r[1], r[2]);
    return 0;
}

/* x = a after x */
int sr_xf_compose(sr_parser *p, sr_xf *x, const sr_xf *after, int line, int col)
{
    sr_xf a = *after;
    SR_TRY(sr_m3_mul(p, a.m, x->m, x->m, line, col));
    SR_TRY(sr_m3_apply(p, a.m, x->t, a.t, &x->t, line, col));
    /* p = mi (a.mi (p'' - a.t)) + ti: ti takes mi before it changes */
    SR_TRY(sr_m3_apply(p, x->mi, a.ti, x->ti, &x->ti, line, col));
    return sr_m3_mul(p, x->mi, a.mi, x->mi, line, col);
}

#if SR_ENABLE_TRANSFORMS
static void sr_xf_invert(sr_xf *x)
{
    sr_xf c = *x;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            x->m[i][j] = c.mi[i][j];
            x->mi[i][j] = c.m[i][j];
        }
    x->t = c.ti;
    x->ti = c.t;
}

/* rotate <x,y,z> degrees: about x, then y, then z (sr_fn_vrotate's sense) */
static int sr_xf_rotate(sr_parser *p, sr_xf *x, sr_vec3 deg, int line, int col)
{
    const sr_real *r = &deg.x;
    int axis;
    sr_xf_identity(x);
    for (axis = 0; axis < 3; axis++) {
        int a = (axis + 1) % 3, b = (axis + 2) % 3;   /* x: y,z  y: z,x  z: x,y */
        sr_real rad, cs, sn, m[3][3];
        if (sr_abs(r[axis]) > SR_R(1.0e6))
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "rotation angle out of range", "", "");
        if (r[axis] == 0)
            continue;
        rad = sr_mul(sr_div(r[axis], SR_R(180)), SR_PI);
        cs = sr_cos(rad);
        sn = sr_sin(rad);
        /* a' = a cos - b sin, b' = a sin + b cos */
        sr_m3_identity(m);
        m[a][a] = cs;
        m[a][b] = -sn;
        m[b][a] = sn;
        m[b][b] = cs;
        SR_TRY(sr_m3_mul(p, m, x->m, x->m, line, col));
    }
    {
        int i, j;                /* a rotation's inverse is its transpose */
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++)
                x->mi[i][j] = x->m[j][i];
    }
    return 0;
}

/* matrix <a..l>: the 3x3 part's inverse by cofactors; a singular one is
 * refused (POV-Ray: "Singular matrix in MInvers") */
static int sr_xf_matrix(sr_parser *p, sr_xf *x, const sr_real v[12], int line, int col)
{
    sr_real (*m)[3] = x->m, (*mi)[3] = x->mi;
    sr_wide det;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            m[i][j] = v[j * 3 + i];   /* row j of POV-Ray's (row-vector) matrix is column j */
    x->t = sr_v3(v[9], v[10], v[11]);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            /* cofactor of m[j][i]: the adjugate's entry (i, j) */
            int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
            sr_wide cof = sr_wmul(m[r0][c0], m[r1][c1]) - sr_wmul(m[r0][c1], m[r1][c0]);
            mi[i][j] = sr_wto(cof);
        }
    det = sr_wmul(m[0][0], mi[0][0]) + sr_wmul(m[0][1], mi[1][0]) + sr_wmul(m[0][2], mi[2][0]);
    {
        sr_real d = sr_wto(det);
#if SR_FIXED
        if (sr_abs(d) < 16)          /* 16 steps: the inverse would keep no bits */
#else
        if (!(sr_abs(d) > SR_R(1e-30)))
#endif
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "singular matrix (it has no inverse)", "", "");
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++)
                if (sr_parse_arith('/', mi[i][j], d, &mi[i][j]) < 0)
                    return sr_range(p, line, col);
    }
    SR_TRY(sr_m3_apply(p, mi, sr_v3(-x->t.x, -x->t.y, -x->t.z), sr_v3(0, 0, 0), &x->ti, line, col));
    return 0;
}

#endif

static int sr_xf_scale(sr_parser *p, sr_xf *x, sr_vec3 s, int line, int col)
{
    const sr_real *sv = &s.x;
    int i;
    sr_xf_identity(x);
    for (i = 0; i < 3; i++) {
        if (sv[i] == 0)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "scale by zero", "", "");
        x->m[i][i] = sv[i];
        if (sr_parse_arith('/', SR_R(1), sv[i], &x->mi[i][i]) < 0)
            return sr_range(p, line, col);
    }
    return 0;
}

int sr_is_transform_word(const sr_parser *p)
{
    return sr_is_word(p, "translate") || sr_is_word(p, "scale") || sr_is_word(p, "rotate") ||
           sr_is_word(p, "matrix") || sr_is_word(p, "transform");
}

static int sr_parse_transform_block(sr_parser *p, sr_xf *x);

/* One item (its word is current) into x, with what it is (SR_XI_*, parse.h) */

int sr_parse_transform_item(sr_parser *p, sr_xf *x, int *kind, sr_vec3 *arg)
{
    int line = p->tok.line, col = p->tok.col;
    sr_xf_identity(x);
    *kind = SR_XI_OTHER;
    if (sr_is_word(p, "translate")) {
        sr_vec3 t;
        sr_next(p);
        SR_TRY(sr_parse_vector(p, &t));
        x->t = t;
        x->ti = sr_v3(-t.x, -t.y, -t.z);
        *kind = SR_XI_TRANSLATE;
        *arg = t;
        return 0;
    }
    if (sr_is_word(p, "scale")) {
        sr_value v;
        sr_next(p);
        line = p->tok.line;          /* its errors point at the value */
        col = p->tok.col;
        SR_TRY(sr_parse_expression(p, &v));
        if (v.kind == SR_V_FLOAT)
            v.v[1] = v.v[2] = v.v[0];
        else if (v.kind != SR_V_VECTOR)
            return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "scale takes a number or a vector", "", "");
        *kind = SR_XI_SCALE;
        *arg = sr_v3(v.v[0], v.v[1], v.v[2]);
#if !SR_ENABLE_TRANSFORMS
        if (!(v.v[0] == v.v[1] && v.v[1] == v.v[2]))
            return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                              "non-uniform scale was compiled out (SR_ENABLE_TRANSFORMS=0)", "", "");
#endif
        return sr_xf_scale(p, x, *arg, line, col);
    }
#if !SR_ENABLE_TRANSFORMS
    return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "transforms were compiled out (SR_ENABLE_TRANSFORMS=0)",
                      "", "");
#else
    if (sr_is_word(p, "rotate")) {
        sr_vec3 r;
        sr_next(p);
        SR_TRY(sr_parse_vector(p, &r));
        *kind = SR_XI_ROTATE;
        *arg = r;
        return sr_xf_rotate(p, x, r, line, col);
    }
    if (sr_is_word(p, "matrix")) {
        sr_real v[12];
        int i;
        sr_next(p);
        SR_TRY(sr_expect_punct(p, '<'));
        for (i = 0; i < 12; i++) {
            if (i)
                SR_TRY(sr_expect_punct(p, ','));
            SR_TRY(sr_parse_float(p, &v[i]));
        }
        SR_TRY(sr_expect_punct(p, '>'));
        return sr_xf_matrix(p, x, v, line, col);
    }
    /* transform NAME | transform { ... } */
    sr_next(p);
    if (p->tok.kind == SR_TOK_WORD && !sr_is_punct(p, '{')) {
        const sr_decl *d = sr_lookup(p, p->tok.text, p->tok.len);
        if (!d || d->value.kind != SR_V_TRANSFORM || !d->xf)
            return sr_fail_token(p, "'{' or a declared transform after transform");
        *x = *d->xf;
        sr_next(p);
        return 0;
    }
    return sr_parse_transform_block(p, x);
#endif
}

#if SR_ENABLE_TRANSFORMS
/* { items [inverse] } (the '{' is current); nesting is bounded by sr_enter */
static int sr_parse_transform_block(sr_parser *p, sr_xf *x)
{
    int inverse = 0;
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    sr_xf_identity(x);
    while (!sr_is_punct(p, '}')) {
        int line = p->tok.line, col = p->tok.col, kind;
        sr_vec3 arg;
        sr_xf a;
        if (sr_is_word(p, "inverse")) {
            sr_next(p);
            inverse = 1;
            continue;
        }
        if (p->tok.kind == SR_TOK_WORD) {     /* a declared transform by name */
            const sr_decl *d = sr_lookup(p, p->tok.text, p->tok.len);
            if (d && d->value.kind == SR_V_TRANSFORM && d->xf) {
                sr_next(p);
                SR_TRY(sr_xf_compose(p, x, d->xf, line, col));
                continue;
            }
        }
        if (!sr_is_transform_word(p))
            return sr_fail_token(p, "translate, rotate, scale, matrix, transform, inverse or '}'");
        SR_TRY(sr_parse_transform_item(p, &a, &kind, &arg));
        SR_TRY(sr_xf_compose(p, x, &a, line, col));
    }
    sr_next(p);
    sr_leave(p);
    if (inverse)
        sr_xf_invert(x);
    return 0;
}

int sr_parse_declared_transform(sr_parser *p, sr_xf *x)
{
    return sr_parse_transform_block(p, x);
}
#else
static int sr_parse_transform_block(sr_parser *p, sr_xf *x)
{
    (void)x;
    return sr_fail(p, SR_ERR_UNSUPPORTED, "transforms were compiled out (SR_ENABLE_TRANSFORMS=0)", "", "");
}

int sr_parse_declared_transform(sr_parser *p, sr_xf *x)
{
    return sr_parse_transform_block(p, x);
}
#endif

int sr_xf_point(sr_parser *p, const sr_xf *x, sr_vec3 v, sr_vec3 *out, int line, int col)
{
    sr_real m[3][3];
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            m[i][j] = x->m[i][j];
    return sr_m3_apply(p, m, v, x->t, out, line, col);
}

int sr_xf_normal(sr_parser *p, const sr_xf *x, sr_vec3 n, sr_vec3 *out, int line, int col)
{
    sr_real mt[3][3];
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            mt[i][j] = x->mi[j][i];
    SR_TRY(sr_m3_apply(p, mt, n, sr_v3(0, 0, 0), out, line, col));
    if (!(sr_v3_len(*out) > 0))
        return sr_range(p, line, col);
    return 0;
}

/* A plane under x: n.p = d becomes (mi^T n).p' = d + (mi^T n).t, made unit. */
static int sr_plane_transform(sr_parser *p, sr_object *o, const sr_xf *x, int line, int col)
{
    sr_real mt[3][3];
    sr_vec3 n;
    sr_real len, d, nt;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            mt[i][j] = x->mi[j][i];
    SR_TRY(sr_m3_apply(p, mt, o->g.plane.normal, sr_v3(0, 0, 0), &n, line, col));
    len = sr_v3_len(n);
    if (!(len > 0))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, "transform flattens the plane", "", "");
    nt = sr_v3_dot(n, x->t);
    if (sr_parse_arith('+', o->g.plane.dist, nt, &d) < 0 || sr_parse_arith('/', d, len, &d) < 0)
        return sr_range(p, line, col);
    o->g.plane.normal = sr_v3_norm(n);
    o->g.plane.dist = d;
    return 0;
}

/* The modifier item at the current word, applied to n's object. */
int sr_parse_object_transform(sr_parser *p, sr_obj_node *n, int *item_kind, sr_vec3 *item_arg)
{
    int line = p->tok.line, col = p->tok.col;
    sr_xf a;
    SR_TRY(sr_parse_transform_item(p, &a, item_kind, item_arg));
    return sr_apply_object_xf(p, n, &a, *item_kind, *item_arg, line, col);
}

int sr_parse_transform_item_xf(sr_parser *p, sr_xf *x, int *kind, sr_vec3 *arg)
{
    return sr_parse_transform_item(p, x, kind, arg);
}

/* An object finished earlier (a union's child, a declared object's copy)
 * under one more item: a transformed one is opened again (its base and
 * the pending transform, as while it was parsed), takes the item, and is
 * closed into the same sr_xform. */
int sr_node_transform(sr_parser *p, sr_obj_node *n, const sr_xf *a, int kind, sr_vec3 arg, int line, int col)
{
    sr_xform *keep = 0;
    if (n->obj.type == SR_OBJ_TRANSFORMED) {
        int i, j;
        keep = n->obj.g.xf;
        n->xf = (sr_xf *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n->xf);
        if (!n->xf)
            return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                n->xf->mi[i][j] = keep->inv[i][j];
                n->xf->m[i][j] = keep->fwd[i][j];
            }
        n->xf->t = keep->t;
        SR_TRY(sr_m3_apply(p, n->xf->mi, sr_v3(-keep->t.x, -keep->t.y, -keep->t.z), sr_v3(0, 0, 0), &n->xf->ti,
                           line, col));
        {
            int ln = n->obj.line;
            uint8_t ns = n->obj.no_shadow;
            n->obj = keep->base;
            n->obj.line = ln;
            n->obj.no_shadow = ns;
        }
    }
    SR_TRY(sr_apply_object_xf(p, n, a, kind, arg, line, col));
    if (!n->xf)
        return 0;
    if (keep) {
        int i, j;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                keep->inv[i][j] = n->xf->mi[i][j];
                keep->fwd[i][j] = n->xf->m[i][j];
            }
        keep->t = n->xf->t;
        keep->base = n->obj;
        n->obj.type = SR_OBJ_TRANSFORMED;
        n->obj.g.xf = keep;
        n->xf = 0;
        return 0;
    }
    SR_TRY(sr_finish_object_transform(p, n));
    n->xf = 0;
    return 0;
}

/* The item a, applied to n's object (being parsed: n->xf is its pending
 * transform, or NULL while it keeps its own form). */
int sr_apply_object_xf(sr_parser *p, sr_obj_node *n, const sr_xf *ap, int kind, sr_vec3 arg, int line, int col)
{
    sr_xf a = *ap;
    sr_object *o = &n->obj;
    if (n->xf)
        return sr_xf_compose(p, n->xf, &a, line, col);
    if (kind == SR_XI_TRANSLATE)
        return sr_apply_translate(p, o, arg);
    if (kind == SR_XI_SCALE && arg.x == arg.y && arg.y == arg.z)
        return sr_apply_scale(p, o, arg.x);
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_PLANE:
        return sr_plane_transform(p, o, &a, line, col);
    case SR_OBJ_SPHERE:
        if (kind == SR_XI_ROTATE)   /* POV-Ray turns the centre: it stays a sphere */
            return sr_m3_apply(p, a.m, o->g.sphere.centre, sr_v3(0, 0, 0), &o->g.sphere.centre, line, col);
        break;
    case SR_OBJ_BOX:
        if (kind == SR_XI_SCALE) {  /* POV-Ray scales the corners (then sorts them) */
            sr_vec3 lo, hi;
            SR_TRY(sr_m3_apply(p, a.m, o->g.box.lo, sr_v3(0, 0, 0), &lo, line, col));
            SR_TRY(sr_m3_apply(p, a.m, o->g.box.hi, sr_v3(0, 0, 0), &hi, line, col));
            o->g.box.lo = sr_v3(sr_min(lo.x, hi.x), sr_min(lo.y, hi.y), sr_min(lo.z, hi.z));
            o->g.box.hi = sr_v3(sr_max(lo.x, hi.x), sr_max(lo.y, hi.y), sr_max(lo.z, hi.z));
            return 0;
        }
        break;
    case SR_OBJ_DISC:              /* the shapes: the generic wrapper below */
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED:       /* made only below, at the object's end */
        break;
    }
    n->xf = (sr_xf *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n->xf);
    if (!n->xf)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    *n->xf = a;
    return 0;
}

/* At the object's end: one with a transform becomes SR_OBJ_TRANSFORMED. */
int sr_finish_object_transform(sr_parser *p, sr_obj_node *n)
{
    sr_xform *xf;
    int i, j;
    if (!n->xf)
        return 0;
    xf = (sr_xform *)sr_arena_alloc(&p->ctx->arena, sizeof *xf);
    if (!xf)
        return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            xf->inv[i][j] = n->xf->mi[i][j];
            xf->fwd[i][j] = n->xf->m[i][j];
        }
    xf->t = n->xf->t;
    xf->base = n->obj;
    n->obj.type = SR_OBJ_TRANSFORMED;
    n->obj.g.xf = xf;
    return 0;
}

#else
typedef int sr_parse_transform_compiled_out;   /* ISO C: no empty translation unit */
#endif
