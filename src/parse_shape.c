/* parse_shape.c - disc, cylinder, cone, triangle, smooth_triangle and mesh
 * (shape.h): their syntax, POV-Ray's checks, and translate and scale.
 * Their parameters go to the block's kept end at once (the object points
 * at them); the object node, as for every object, to the parse's end. */
#include "parse.h"
#include "shape.h"
#include "warn.h"

#if SR_ENABLE_PARSER

typedef enum sr_shape_kind {
    SR_SHAPE_DISC, SR_SHAPE_CYLINDER, SR_SHAPE_CONE, SR_SHAPE_TRIANGLE, SR_SHAPE_SMOOTH, SR_SHAPE_MESH,
    SR_SHAPE_TORUS
} sr_shape_kind;

static const char *const sr_shape_words[] = {
    "disc", "cylinder", "cone", "triangle", "smooth_triangle", "mesh", "torus"
};

static int sr_shape_kind_of(const sr_parser *p)
{
    int i;
    for (i = 0; i < (int)(sizeof sr_shape_words / sizeof sr_shape_words[0]); i++)
        if (sr_is_word(p, sr_shape_words[i]))
            return i;
    return -1;
}

/* Asked of every statement and #declare value: the first letter first. */
int sr_is_shape_word(const sr_parser *p)
{
    if (p->tok.kind != SR_TOK_WORD || p->tok.len < 4)
        return 0;
    switch (p->tok.text[0]) {
    case 'c': case 'd': case 'm': case 's': case 't':
        return sr_shape_kind_of(p) >= 0;
    default:
        return 0;
    }
}

#if SR_ENABLE_SHAPES || SR_ENABLE_TRIANGLES   /* both off: the keywords are only refused */
/* A new object node of the type with its data block; NULL after an error. */
static sr_obj_node *sr_shape_node(sr_parser *p, sr_obj_type type, int line)
{
    sr_obj_node *n;
    size_t bytes = type == SR_OBJ_DISC ? sizeof(sr_disc) : type == SR_OBJ_CONE ? sizeof(sr_cone) : sizeof(sr_tri);
    void *data;
    if (p->nobjects >= 65535) {
        sr_fail(p, SR_ERR_LIMIT, "more than 65535 objects (a mesh's triangles count one each)", "", "");
        return 0;
    }
    n = (sr_obj_node *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n);
    data = sr_arena_alloc(&p->ctx->arena, bytes);
    if (!n || !data) {
        sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
        return 0;
    }
    n->obj.type = (uint8_t)type;
    n->obj.line = line;
    if (type == SR_OBJ_DISC)
        n->obj.g.disc = (sr_disc *)data;
    else if (type == SR_OBJ_CONE)
        n->obj.g.cone = (sr_cone *)data;
    else
        n->obj.g.tri = (sr_tri *)data;
    n->mat.pigment = sr_rgb3(0, 0, 0);   /* POV-Ray's default pigment is black */
    sr_default_finish(&n->mat.finish);
    return n;
}

static int sr_parse_unit(sr_parser *p, sr_vec3 *v, int line, int col, const char *what)
{
    SR_TRY(sr_parse_vector(p, v));
    if (!(sr_v3_len(*v) > 0))
        return sr_fail_at(p, SR_ERR_RANGE, line, col, what, " must not be zero", "");
    *v = sr_v3_norm(*v);
    return 0;
}

/* A flat triangle (its vertices on a line) is dropped with a warning, as
 * POV-Ray drops it. */
static int sr_tri_degenerate(const sr_tri *tr)
{
    sr_vec3 c = sr_v3_cross(sr_v3_sub(tr->v[1], tr->v[0]), sr_v3_sub(tr->v[2], tr->v[0]));
    return c.x == 0 && c.y == 0 && c.z == 0;
}

/* The parameters of the kind, after its '{'. */
static int sr_parse_shape_params(sr_parser *p, sr_shape_kind kind, sr_obj_node *n, int line, int col)
{
    (void)p, (void)n, (void)line, (void)col;   /* a kind compiled out uses none */
    switch (kind) {
#if SR_ENABLE_SHAPES
    case SR_SHAPE_DISC: {
        sr_disc *dc = n->obj.g.disc;
        SR_TRY(sr_parse_vector(p, &dc->centre));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_unit(p, &dc->normal, line, col, "disc normal"));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_float(p, &dc->radius));
        if (sr_accept_punct(p, ','))
            SR_TRY(sr_parse_float(p, &dc->hole));
        /* POV-Ray keeps their squares */
        dc->radius = sr_abs(dc->radius);
        dc->hole = sr_abs(dc->hole);
        return 0;
    }
    case SR_SHAPE_CYLINDER:
    case SR_SHAPE_CONE: {
        sr_cone *c = n->obj.g.cone;
        SR_TRY(sr_parse_vector(p, &c->base));
        SR_TRY(sr_expect_punct(p, ','));
        if (kind == SR_SHAPE_CONE) {
            SR_TRY(sr_parse_float(p, &c->r1));
            SR_TRY(sr_expect_punct(p, ','));
        }
        SR_TRY(sr_parse_vector(p, &c->cap));
        SR_TRY(sr_expect_punct(p, ','));
        SR_TRY(sr_parse_float(p, &c->r2));
        if (kind == SR_SHAPE_CYLINDER) {
            c->r1 = c->r2;
            c->cylinder = 1;
            if (!(c->r1 > 0))
                return sr_fail_at(p, SR_ERR_RANGE, line, col, "cylinder radius must be positive", "", "");
        } else if (c->r1 < 0 || c->r2 < 0 || (c->r1 == 0 && c->r2 == 0)) {
            return sr_fail_at(p, SR_ERR_RANGE, line, col, "cone radii must be >= 0 and not both 0", "", "");
        }
        if (c->base.x == c->cap.x && c->base.y == c->cap.y && c->base.z == c->cap.z)
            return sr_fail_at(p, SR_ERR_RANGE, line, col, kind == SR_SHAPE_CONE ? "degenerate cone" :
                              "degenerate cylinder", ": the base point is the cap point", "");
        if (c->r1 == c->r2)
            c->cylinder = 1;  /* POV-Ray: a cone of equal radii is a cylinder */
        if (sr_is_word(p, "open")) {
            sr_next(p);
            c->open = 1;
        }
        return 0;
    }
#else
    case SR_SHAPE_DISC:      /* compiled out: refused in sr_parse_shape */
    case SR_SHAPE_CYLINDER:
    case SR_SHAPE_CONE:
        break;
#endif
#if SR_ENABLE_TRIANGLES
    case SR_SHAPE_TRIANGLE:
    case SR_SHAPE_SMOOTH: {
        sr_tri *tr = n->obj.g.tri;
        int i;
        tr->smooth = kind == SR_SHAPE_SMOOTH;
        for (i = 0; i < 3; i++) {
            int nl, nc;
            if (i)
                SR_TRY(sr_expect_punct(p, ','));
            SR_TRY(sr_parse_vector(p, &tr->v[i]));
            if (!tr->smooth)
                continue;
            SR_TRY(sr_expect_punct(p, ','));
            nl = p->tok.line;
            nc = p->tok.col;
            SR_TRY(sr_parse_unit(p, &tr->vn[i], nl, nc, "smooth_triangle normal"));
        }
        return 0;
    }
#else
    case SR_SHAPE_TRIANGLE:
    case SR_SHAPE_SMOOTH:
        break;
#endif
    case SR_SHAPE_MESH:      /* sr_parse_mesh; refused in sr_parse_shape */
    case SR_SHAPE_TORUS:
        break;
    }
    return 0;
}

/* The modifiers and '}' of an object, then it joins the scene (or, a
 * degenerate triangle, is dropped). */
static int sr_finish_shape(sr_parser *p, sr_obj_node *n, int line, int col)
{
    while (!sr_is_punct(p, '}'))
        SR_TRY(sr_parse_object_modifier(p, n));
    sr_next(p);
    sr_leave(p);
    if (n->obj.type == SR_OBJ_TRIANGLE && sr_tri_degenerate(n->obj.g.tri)) {
        sr_warn(p->ctx, line, col, "degenerate triangle (its corners are on a line): removed");
        return 0;
    }
    SR_TRY(sr_finish_object_transform(p, n));   /* rotate, matrix ...: SR_OBJ_TRANSFORMED */
    sr_append_object(p, n);
    return 0;
}

#if SR_ENABLE_TRIANGLES
/* One transform of a mesh (its word is current), as POV-Ray's: to every
 * triangle's vertices and vertex normals (the triangles stay triangles,
 * one object each), and to the mesh's pattern. translate and a uniform
 * scale take the path of the other shapes (the same bytes as before). */
static int sr_mesh_transform(sr_parser *p, sr_obj_node *first, int count, sr_obj_node *tmpl)
{
    int line = p->tok.line, col = p->tok.col, kind, i, k;
    sr_vec3 arg;
    sr_xf x;
    sr_obj_node *n;
    p->item_line = line;
    p->item_col = col;
    SR_TRY(sr_parse_transform_item(p, &x, &kind, &arg));
    for (n = first, i = 0; i < count; n = n->next, i++) {
        sr_tri *tr = n->obj.g.tri;
        if (kind == SR_XI_TRANSLATE) {
            SR_TRY(sr_shape_translate(p, &n->obj, arg));
        } else if (kind == SR_XI_SCALE && arg.x == arg.y && arg.y == arg.z) {
            SR_TRY(sr_shape_scale(p, &n->obj, arg.x));
        } else {
            sr_real longest = 0;
            for (k = 0; k < 3; k++) {
                SR_TRY(sr_xf_point(p, &x, tr->v[k], &tr->v[k], line, col));
                if (tr->smooth) {
                    SR_TRY(sr_xf_normal(p, &x, tr->vn[k], &tr->vn[k], line, col));
                    longest = sr_max(longest, sr_v3_len(tr->vn[k]));
                }
            }
            /* POV-Ray interpolates the object-space normals and turns the
             * sum: the turned normals keep their relative lengths (one
             * common factor brings the longest to 1) */
            for (k = 0; tr->smooth && k < 3; k++)
                tr->vn[k] = sr_v3_div(tr->vn[k], longest);
        }
    }
    return sr_node_move_pattern(p, tmpl, kind, arg);
}

/* mesh { triangle { } smooth_triangle { } ... [inside_vector v] modifiers }:
 * each triangle an object of the mesh's texture (the BVH goes over them all,
 * with the scene's other objects). inside_vector is read: it decides only
 * the inside of a mesh, which nothing in the subset (no CSG) asks. Its
 * transforms move the triangles (sr_mesh_transform). */
static int sr_parse_mesh(sr_parser *p, int line, int col)
{
    sr_obj_node tmpl;
    sr_obj_node *first = 0, *last = 0, *n;
    int count = 0, i;
    sr_memzero(&tmpl, sizeof tmpl);
    tmpl.mat.pigment = sr_rgb3(0, 0, 0);
    sr_default_finish(&tmpl.mat.finish);
    tmpl.obj.type = SR_OBJ_TRIANGLE;
    while (sr_is_word(p, "triangle") || sr_is_word(p, "smooth_triangle") || p->tok.kind == SR_TOK_DIRECTIVE) {
        sr_shape_kind kind = sr_is_word(p, "triangle") ? SR_SHAPE_TRIANGLE : SR_SHAPE_SMOOTH;
        int tl = p->tok.line, tc = p->tok.col;
        if (p->tok.kind == SR_TOK_DIRECTIVE) {   /* #declare in a #while that writes the mesh */
            SR_TRY(sr_parse_directive(p));
            continue;
        }
        n = sr_shape_node(p, SR_OBJ_TRIANGLE, tl);
        if (!n)
            return -1;
        sr_next(p);
        SR_TRY(sr_expect_punct(p, '{'));
        SR_TRY(sr_enter(p));
        SR_TRY(sr_parse_shape_params(p, kind, n, tl, tc));
        if (!sr_is_punct(p, '}'))
            return sr_fail(p, SR_ERR_UNSUPPORTED, "a mesh's triangles take no modifiers here (give the mesh "
                           "its texture)", "", "");
        sr_next(p);
        sr_leave(p);
        if (sr_tri_degenerate(n->obj.g.tri)) {
            sr_warn(p->ctx, tl, tc, "degenerate triangle (its corners are on a line): removed");
            continue;
        }
        /* counted now: the limit ends a huge mesh at its 65536th triangle */
        sr_append_object(p, n);
        if (!first)
            first = n;
        last = n;
        count++;
    }
    if (!count)
        return sr_fail_at(p, SR_ERR_SYNTAX, line, col, "a mesh needs at least one triangle", "", "");
    while (!sr_is_punct(p, '}')) {
        if (sr_is_word(p, "inside_vector")) {
            sr_vec3 v;
            sr_next(p);
            SR_TRY(sr_parse_vector(p, &v));
        } else if (sr_is_transform_word(p)) {
            SR_TRY(sr_mesh_transform(p, first, count, &tmpl));
        } else {
            SR_TRY(sr_parse_object_modifier(p, &tmpl));
        }
    }
    for (n = first, i = 0; i < count; n = n->next, i++) {
        n->mat = tmpl.mat;
        n->obj.no_shadow = tmpl.obj.no_shadow;
        n->tex_owner = tmpl.tex_owner;
    }
    (void)last;
    sr_next(p);
    sr_leave(p);
    return 0;
}
#endif
#endif   /* SR_ENABLE_SHAPES || SR_ENABLE_TRIANGLES */

int sr_parse_shape(sr_parser *p)
{
    int line = p->tok.line, col = p->tok.col;
    sr_shape_kind kind = (sr_shape_kind)sr_shape_kind_of(p);
    sr_obj_type type;
    sr_obj_node *n;
    if (kind == SR_SHAPE_TORUS)
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col,
                          "unsupported keyword 'torus': its quartic cannot be solved stably in Q16.16 "
                          "(a scene means the same in both maths)", "", "");
    if (kind <= SR_SHAPE_CONE ? !SR_ENABLE_SHAPES : !SR_ENABLE_TRIANGLES)
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "'", sr_shape_words[kind],
                          kind <= SR_SHAPE_CONE ? "' was compiled out (SR_ENABLE_SHAPES=0)"
                                                : "' was compiled out (SR_ENABLE_TRIANGLES=0)");
#if SR_ENABLE_TRIANGLES
    if (kind == SR_SHAPE_MESH) {
        sr_next(p);
        SR_TRY(sr_expect_punct(p, '{'));
        SR_TRY(sr_enter(p));
        return sr_parse_mesh(p, line, col);
    }
#endif
#if SR_ENABLE_SHAPES || SR_ENABLE_TRIANGLES
    type = kind == SR_SHAPE_DISC ? SR_OBJ_DISC : kind <= SR_SHAPE_CONE ? SR_OBJ_CONE : SR_OBJ_TRIANGLE;
    n = sr_shape_node(p, type, line);
    if (!n)
        return -1;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    SR_TRY(sr_parse_shape_params(p, kind, n, line, col));
    return sr_finish_shape(p, n, line, col);
#else
    (void)type, (void)n;
    return -1;           /* not reached: every kind was refused above */
#endif
}

int sr_shape_translate(sr_parser *p, sr_object *o, sr_vec3 t)
{
    int i;
#if !SR_ENABLE_SHAPES && !SR_ENABLE_TRIANGLES
    if (o->type > SR_OBJ_BOX)
        return 0;    /* none exists: the parser refused them */
#endif
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_DISC:
        return sr_v3_op(p, &o->g.disc->centre, '+', t);
    case SR_OBJ_CONE:
        SR_TRY(sr_v3_op(p, &o->g.cone->base, '+', t));
        return sr_v3_op(p, &o->g.cone->cap, '+', t);
    case SR_OBJ_TRIANGLE:
        for (i = 0; i < 3; i++)
            SR_TRY(sr_v3_op(p, &o->g.tri->v[i], '+', t));
        return 0;
    case SR_OBJ_SPHERE:      /* parse_scene.c's own */
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
    case SR_OBJ_TRANSFORMED: /* parse_transform.c's */
        break;
    }
    return 0;
}

/* Points times s, lengths times |s|; a normal turns with s < 0 (the
 * inverse transpose of s I is I / s). */
int sr_shape_scale(sr_parser *p, sr_object *o, sr_real s)
{
    sr_vec3 sv = sr_v3(s, s, s);
    int i;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_DISC: {
        sr_disc *dc = o->g.disc;
        SR_TRY(sr_v3_op(p, &dc->centre, '*', sv));
        SR_TRY(sr_xop(p, &dc->radius, '*', sr_abs(s)));
        SR_TRY(sr_xop(p, &dc->hole, '*', sr_abs(s)));
        if (s < 0)
            dc->normal = sr_v3_neg(dc->normal);
        return 0;
    }
    case SR_OBJ_CONE: {
        sr_cone *c = o->g.cone;
        SR_TRY(sr_v3_op(p, &c->base, '*', sv));
        SR_TRY(sr_v3_op(p, &c->cap, '*', sv));
        SR_TRY(sr_xop(p, &c->r1, '*', sr_abs(s)));
        SR_TRY(sr_xop(p, &c->r2, '*', sr_abs(s)));
        if (c->base.x == c->cap.x && c->base.y == c->cap.y && c->base.z == c->cap.z)
            return sr_fail(p, SR_ERR_RANGE, "scaled cone or cylinder is too small", SR_PARSE_RANGE_TEXT, "");
        return 0;
    }
    case SR_OBJ_TRIANGLE:
        for (i = 0; i < 3; i++) {
            SR_TRY(sr_v3_op(p, &o->g.tri->v[i], '*', sv));
            if (s < 0)
                o->g.tri->vn[i] = sr_v3_neg(o->g.tri->vn[i]);
        }
        return 0;
    case SR_OBJ_SPHERE:
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
    case SR_OBJ_TRANSFORMED:
        break;
    }
    return 0;
}

#else
typedef int sr_parse_shape_compiled_out;   /* ISO C: no empty translation unit */
#endif
