/* parse_csg.c - union and merge, object { }, and declared objects.
 *
 * POV-Ray's meaning. A union (or merge) is its children: a ray meets the
 * union where it meets any child, a shadow ray is blocked by any child, and
 * for opaque objects merge (a union without its internal surfaces) shows
 * the same picture: its internal surfaces are inside another child, where
 * no ray from outside it gets. So a union's children join the scene as
 * objects of their own (into the BVH with the rest). What the union adds is
 * its modifiers: its transforms move every child (and the children's
 * textures), its no_shadow applies to every child, and its texture goes to
 * the children without one of their own (POV-Ray's Post_Textures), also to
 * those of an inner union without a texture.
 *
 * Textures are tracked per child by tex_owner (parse.h): -1 the child's
 * own, 0 none, n > 0 that of group n (a union, an object { }, or any object
 * once parsed as a child or a declaration: then its own texture belongs to
 * its group). object { NAME modifiers } copies the declared objects and
 * applies its modifiers as a group whose texture starts from the declared
 * one: object { Ball pigment { Red } } changes the ball's pigment and keeps
 * its finish, as POV-Ray.
 *
 * Nesting is bounded by sr_enter (SR_MAX_NESTING braces); objects by the
 * scene's cap of 65535, copies included. */
#include "parse.h"
#include "shape.h"
#include "util.h"

#if SR_ENABLE_PARSER

typedef struct sr_obj_list {
    sr_obj_node *head, *tail;
    int n;
} sr_obj_list;

int sr_is_csg_word(const sr_parser *p)
{
    return p->tok.kind == SR_TOK_WORD &&
           (sr_is_word(p, "union") || sr_is_word(p, "merge") || sr_is_word(p, "intersection") ||
            sr_is_word(p, "difference") || sr_is_word(p, "object"));
}

/* sr_objset.n of a declared name that is not an object scanray renders */
#define SR_DECL_QUADRIC (-1)
#define SR_DECL_FUNCTION (-2)

int sr_is_object_start(const sr_parser *p)
{
    return sr_is_word(p, "sphere") || sr_is_word(p, "plane") || sr_is_word(p, "box") || sr_is_shape_word(p) ||
           sr_is_csg_word(p);
}

#if SR_ENABLE_CSG || SR_ENABLE_OBJECTS
/* One object at the current word, into l instead of the scene (it is
 * counted in p->nobjects all the same). Its texture, if it has one, is its
 * group's: a group id is made for it unless it is a group already. */
static int sr_parse_into(sr_parser *p, sr_obj_list *l, int *group)
{
    sr_obj_node *h = p->obj_head, *t = p->obj_tail, *n;
    int before = p->nobjects, r, id;
    p->obj_head = p->obj_tail = 0;
    p->last_group = 0;
    r = sr_parse_object_at(p);
    l->head = p->obj_head;
    l->tail = p->obj_tail;
    l->n = p->nobjects - before;
    p->obj_head = h;
    p->obj_tail = t;
    if (r < 0)
        return -1;
    id = p->last_group;
    if (!id) {
        id = ++p->ngroups;
        for (n = l->head; n; n = n->next)
            if (n->tex_owner < 0)
                n->tex_owner = id;
    }
    *group = id;
    return 0;
}

/* l's objects join the scene (they are counted already). */
static void sr_splice(sr_parser *p, const sr_obj_list *l)
{
    if (!l->head)
        return;
    if (p->obj_tail)
        p->obj_tail->next = l->head;
    else
        p->obj_head = l->head;
    p->obj_tail = l->tail;
}

/* Modifiers of a group (a union, an object { }) over its objects l: the
 * group is id, old its objects' group before (a declared one's), 0 none. */
static int sr_group_modifiers(sr_parser *p, sr_obj_list *l, int id, int old)
{
    sr_obj_node tmpl, *n;
    int textured = 0;
    sr_memzero(&tmpl, sizeof tmpl);
    for (n = l->head; n; n = n->next)
        if (old && n->tex_owner == old)
            break;
    if (n) {
        tmpl.mat = n->mat;   /* the group's texture so far */
    } else {
        sr_real pig[5];
        sr_start_pigment(p, pig, &tmpl.mat.pattern);
        tmpl.mat.pigment = sr_rgb3(pig[0], pig[1], pig[2]);
        sr_start_finish(p, &tmpl.mat.finish);
    }
    tmpl.obj.type = SR_OBJ_SPHERE;
    while (!sr_is_punct(p, '}')) {
        int line = p->tok.line, col = p->tok.col;
        p->item_line = line;
        p->item_col = col;
        if (p->tok.kind == SR_TOK_DIRECTIVE) {
            SR_TRY(sr_parse_directive(p));
        } else if (sr_is_word(p, "pigment") || sr_is_word(p, "finish") || sr_is_word(p, "texture")) {
            SR_TRY(sr_parse_object_modifier(p, &tmpl));
            textured = 1;
        } else if (sr_is_transform_word(p)) {
            sr_xf a;
            int kind;
            sr_vec3 arg;
            SR_TRY(sr_parse_transform_item_xf(p, &a, &kind, &arg));
            for (n = l->head; n; n = n->next) {
                SR_TRY(sr_node_transform(p, n, &a, kind, arg, line, col));
                p->item_line = line;
                p->item_col = col;
                SR_TRY(sr_node_move_pattern(p, n, kind, arg));
            }
            SR_TRY(sr_node_move_pattern(p, &tmpl, kind, arg));
        } else if (sr_is_word(p, "no_shadow")) {
            sr_next(p);
            for (n = l->head; n; n = n->next)
                n->obj.no_shadow = 1;
        } else if (sr_is_word(p, "hollow")) {
            int on;
            sr_next(p);
            SR_TRY(sr_parse_bool_opt(p, &on));   /* media and fog only: no pixel changes */
        } else if (sr_is_word(p, "inverse")) {
            /* the group inside out: only an intersection or difference asks */
            sr_next(p);
        } else if (sr_is_object_start(p)) {
            return sr_fail(p, SR_ERR_SYNTAX, "an object after the modifiers (POV-Ray reads the objects first)",
                           "", "");
        } else {
            SR_TRY(sr_fail_keyword(p, "'", "' is not allowed in a union or object"));
            return sr_fail_token(p, "an object, an object modifier or '}'");
        }
    }
    for (n = l->head; n; n = n->next) {
        if (n->tex_owner == 0 || (old && n->tex_owner == old)) {
            if (textured) {
                n->mat = tmpl.mat;
                n->own_pattern = 0;
            }
            if (textured || n->tex_owner)
                n->tex_owner = id;
        }
    }
    return 0;
}
#endif

#if SR_ENABLE_CSG
/* union { objects modifiers } and merge { }: the children join the scene. */
static int sr_parse_union(sr_parser *p)
{
    sr_obj_list l, part;
    int id;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    l.head = l.tail = 0;
    l.n = 0;
    for (;;) {
        int g;
        if (p->tok.kind == SR_TOK_DIRECTIVE) {
            SR_TRY(sr_parse_directive(p));
            continue;
        }
        if (sr_is_word(p, "light_source"))
            return sr_fail(p, SR_ERR_UNSUPPORTED, "a light_source inside a union is not supported", "", "");
        if (!sr_is_object_start(p))
            break;
        SR_TRY(sr_parse_into(p, &part, &g));
        if (part.head) {
            if (l.tail)
                l.tail->next = part.head;
            else
                l.head = part.head;
            l.tail = part.tail;
            l.n += part.n;
        }
    }
    id = ++p->ngroups;
    SR_TRY(sr_group_modifiers(p, &l, id, 0));
    sr_next(p);
    sr_leave(p);
    sr_splice(p, &l);
    p->last_group = id;
    return 0;
}
#endif

#if SR_ENABLE_OBJECTS
static int sr_no_memory(sr_parser *p)
{
    return sr_fail(p, SR_ERR_NOMEM, "memory block too small for the scene", "", "");
}

/* A copy of an object's own data (what its modifiers change in place). */
static int sr_clone_object(sr_parser *p, sr_object *o)
{
    void *data;
    size_t bytes;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_DISC: bytes = sizeof(sr_disc); break;
    case SR_OBJ_CONE: bytes = sizeof(sr_cone); break;
    case SR_OBJ_TRIANGLE: bytes = sizeof(sr_tri); break;
    case SR_OBJ_TRANSFORMED: bytes = sizeof(sr_xform); break;
    case SR_OBJ_SPHERE:
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
    default:
        return 0;            /* held in the object itself */
    }
    data = sr_arena_alloc(&p->ctx->arena, bytes);
    if (!data)
        return sr_no_memory(p);
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_DISC:
        sr_memcopy(data, o->g.disc, bytes);
        o->g.disc = (sr_disc *)data;
        break;
    case SR_OBJ_CONE:
        sr_memcopy(data, o->g.cone, bytes);
        o->g.cone = (sr_cone *)data;
        break;
    case SR_OBJ_TRIANGLE:
        sr_memcopy(data, o->g.tri, bytes);
        o->g.tri = (sr_tri *)data;
        break;
    case SR_OBJ_TRANSFORMED:
        sr_memcopy(data, o->g.xf, bytes);
        o->g.xf = (sr_xform *)data;
        return sr_clone_object(p, &o->g.xf->base);   /* a plain type: one level */
    case SR_OBJ_SPHERE:
    case SR_OBJ_PLANE:
    case SR_OBJ_BOX:
        break;
    }
    return 0;
}

/* Copies of d's objects, as new scene objects (counted). */
static int sr_clone_decl(sr_parser *p, const sr_objset *d, sr_obj_list *l, int line, int col)
{
    const sr_obj_node *s;
    l->head = l->tail = 0;
    l->n = 0;
    if (p->nobjects + d->n > 65535)
        return sr_fail_at(p, SR_ERR_LIMIT, line, col, "more than 65535 objects (each copy of a declared object "
                          "counts its objects)", "", "");
    for (s = d->head; s; s = s->next) {
        sr_obj_node *n = (sr_obj_node *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *n);
        if (!n)
            return sr_no_memory(p);
        *n = *s;
        n->next = 0;
        n->xf = 0;
        n->own_pattern = 0;   /* shared until a transform moves it */
        SR_TRY(sr_clone_object(p, &n->obj));
        if (l->tail)
            l->tail->next = n;
        else
            l->head = n;
        l->tail = n;
        l->n++;
    }
    p->nobjects += l->n;
    return 0;
}

/* object { NAME modifiers } or object { sphere { } modifiers } */
static int sr_parse_object_statement(sr_parser *p)
{
    sr_obj_list l;
    int old = 0, id;
    sr_next(p);
    SR_TRY(sr_expect_punct(p, '{'));
    SR_TRY(sr_enter(p));
    while (p->tok.kind == SR_TOK_DIRECTIVE)
        SR_TRY(sr_parse_directive(p));
    if (sr_is_object_start(p)) {
        SR_TRY(sr_parse_into(p, &l, &old));
    } else if (p->tok.kind == SR_TOK_WORD && !sr_is_keyword(p->tok.text, p->tok.len)) {
        const sr_decl *d = sr_lookup(p, p->tok.text, p->tok.len);
        int line = p->tok.line, col = p->tok.col;
        if (!d || !sr_value_objs(&d->value))
            return sr_fail(p, SR_ERR_SYNTAX, d ? "not a declared object" : "undeclared identifier", "", "");
        if (sr_value_objs(&d->value)->n == SR_DECL_QUADRIC)
            return sr_fail(p, SR_ERR_UNSUPPORTED, "unsupported keyword 'quadric' (this declared object is one)",
                           "", "");
        if (sr_value_objs(&d->value)->n < 0)
            return sr_fail(p, SR_ERR_UNSUPPORTED, "unsupported keyword 'function' (this declared name is one)",
                           "", "");
        SR_TRY(sr_clone_decl(p, sr_value_objs(&d->value), &l, line, col));
        old = sr_value_objs(&d->value)->group;
        sr_next(p);
    } else {
        SR_TRY(sr_fail_keyword(p, "'", "' is not an object"));
        return sr_fail_token(p, "a declared object or an object in object { }");
    }
    id = ++p->ngroups;
    SR_TRY(sr_group_modifiers(p, &l, id, old));
    sr_next(p);
    sr_leave(p);
    sr_splice(p, &l);
    p->last_group = id;
    return 0;
}

/* #declare N = quadric { ... } and #declare F = function [(x, y, z)]
 * { ... }: shapes.inc (through shapes_old.inc) declares a dozen quadrics
 * and includes functions.inc, which declares some 70 functions, that most
 * scenes never use. The declaration alone changes no pixel, so it is read
 * (its parentheses and braces matched) and kept as a refusal: object { N }
 * fails there, naming what it is; F in an expression is not a number. */
static int sr_skip_unrendered(sr_parser *p, sr_objset *d, int what)
{
    int depth = 0;
    const char *name = what == SR_DECL_QUADRIC ? "quadric" : "function";
    d->n = what;                 /* not an object scanray renders */
    sr_next(p);
    if (what == SR_DECL_FUNCTION && sr_is_punct(p, '(')) {
        do {                     /* the parameter list: names and commas */
            if (p->tok.kind == SR_TOK_EOF)
                return sr_fail(p, SR_ERR_SYNTAX, "no matching ')' for function", "", "");
            if (p->tok.kind == SR_TOK_ERROR)
                return sr_fail_lex(p);
            depth += sr_is_punct(p, '(') - sr_is_punct(p, ')');
            sr_next(p);
        } while (depth > 0);
    }
    if (!sr_is_punct(p, '{'))
        return sr_fail_token(p, what == SR_DECL_QUADRIC ? "'{' after quadric" : "'{' after function");
    do {
        if (p->tok.kind == SR_TOK_EOF)
            return sr_fail(p, SR_ERR_SYNTAX, "no matching '}' for ", name, "");
        if (p->tok.kind == SR_TOK_ERROR)
            return sr_fail_lex(p);
        if (sr_is_punct(p, '{'))
            depth++;
        else if (sr_is_punct(p, '}'))
            depth--;
        sr_next(p);
    } while (depth > 0);
    return 0;
}

int sr_parse_declared_object(sr_parser *p, sr_value *v)
{
    sr_obj_list l;
    int group;
    sr_objset *d = (sr_objset *)sr_arena_alloc_temp(&p->ctx->arena, sizeof *d);
    if (!d)
        return sr_no_memory(p);
    sr_value_set_objs(v, d);
    if (sr_is_word(p, "quadric"))
        return sr_skip_unrendered(p, d, SR_DECL_QUADRIC);
    if (sr_is_word(p, "function"))
        return sr_skip_unrendered(p, d, SR_DECL_FUNCTION);
    SR_TRY(sr_parse_into(p, &l, &group));
    p->nobjects -= l.n;          /* not in the scene until an object { } copies it */
    d->head = l.head;
    d->n = l.n;
    d->group = group;
    return 0;
}
#else
int sr_parse_declared_object(sr_parser *p, sr_value *v)
{
    (void)v;
    return sr_fail(p, SR_ERR_UNSUPPORTED, "declared objects were compiled out (SR_ENABLE_OBJECTS=0)", "", "");
}
#endif

int sr_parse_csg_statement(sr_parser *p)
{
    int line = p->tok.line, col = p->tok.col;
    if (sr_is_word(p, "object")) {
#if SR_ENABLE_OBJECTS
        return sr_parse_object_statement(p);
#else
        return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "'object' was compiled out (SR_ENABLE_OBJECTS=0)",
                          "", "");
#endif
    }
#if SR_ENABLE_CSG
    if (sr_is_word(p, "union") || sr_is_word(p, "merge"))
        return sr_parse_union(p);
    return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "unsupported keyword '",
                      sr_is_word(p, "intersection") ? "intersection" : "difference", "'");
#else
    return sr_fail_at(p, SR_ERR_UNSUPPORTED, line, col, "CSG (union, merge, intersection, difference) was "
                      "compiled out (SR_ENABLE_CSG=0)", "", "");
#endif
}

#else
typedef int sr_parse_csg_compiled_out;   /* ISO C: no empty translation unit */
#endif
