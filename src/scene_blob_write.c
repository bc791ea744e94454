/* scene_blob_write.c - one math's section of a compiled scene (the host's
 * side: scanray --compile; bare-metal images never call it).
 *
 * The payload, in this order (u8/u16/u32 little-endian, R a scalar: the
 * IEEE-754 binary32 bits in a float section, Q16.16 in a fixed one):
 *
 *   scene    u8 linear_output, u8 0, u16 max_trace_level, R adc_bailout,
 *            R assumed_gamma (0: 1.0), 3R background, 3R ambient_light,
 *            u32 lossy_line, u32 lossy_col                       (44 bytes)
 *   camera   4 x 3R location direction right up, R aperture, R focal_distance,
 *            R confidence, R variance, u16 blur_samples, u16 blur_min (68)
 *   counts   u16 lights, u16 patterns, u16 materials, u16 objects,
 *            u16 sky_sphere's pattern + 1 (0: none), u16 0        (12 bytes)
 *   light    3R pos, 3R colour, 3R axis1, 3R axis2, R fade_distance,
 *            R fade_power, u16 n1, u16 n2, u8 adaptive + 1, u8 flags
 *            (SR_BLOB_L_*), u8 warned, u8 0, u32 line, u32 col   (72 bytes)
 *   pattern  u8 kind, u8 wave, u16 color_map entries, u32 line, u32 col,
 *            9R m (rows), 3R t, 3 x 3R colour, 3R brick_size, R mortar,
 *            3R gradient, R frequency, R phase                  (132 bytes)
 *            then per color_map entry R value, 3R colour         (16 bytes)
 *   material u16 pattern + 1 (0: a plain pigment), u16 0, 3R pigment,
 *            3R ambient, R diffuse brilliance phong phong_size specular
 *            roughness, 3R reflection                            (64 bytes)
 *   object   u8 type, u8 no_shadow, u16 material, u32 line, then its
 *            geometry (sr_write_geometry):
 *              sphere  3R centre, R radius                       (16)
 *              plane   3R normal, R dist                         (16)
 *              box     3R lo, 3R hi                              (24)
 *              disc    3R centre, 3R normal, R radius, R hole    (32)
 *              cone    3R base, 3R cap, R r1, R r2, u8 open,
 *                      u8 cylinder, u16 0                        (36)
 *              triangle u8 smooth, u8 0, u16 0, 3 x 3R vertices,
 *                      smooth: 3 x 3R vertex normals          (40 or 76)
 *              transformed 9R inv, 9R fwd (rows), 3R t, then the base:
 *                      u8 type, u8 0, u16 0 and its geometry   (88 + base)
 *
 * Patterns and materials are tables (a mesh's triangles share one
 * material); each object is expanded to its own material again at load,
 * as the parser leaves them. Everything else (unit vectors, 1/radius, the
 * shapes' constants, the patterns' folded transforms, the light grids, the
 * BVH, the fixed-point scale) is derived at load by the code the text path
 * runs. #default needs no field: the parser has applied it to every
 * pigment and finish.
 */
#include "scene_blob.h"
#include "pattern.h"
#include "shape.h"
#include "util.h"

typedef struct sr_blob_writer {
    unsigned char *p;       /* NULL: only count */
    size_t n, cap;
} sr_blob_writer;

static void sr_w8(sr_blob_writer *w, unsigned v)
{
    if (w->p && w->n < w->cap)
        w->p[w->n] = (unsigned char)v;
    w->n++;
}

static void sr_w16(sr_blob_writer *w, unsigned v)
{
    sr_w8(w, v & 0xFFu);
    sr_w8(w, (v >> 8) & 0xFFu);
}

static void sr_w32(sr_blob_writer *w, uint32_t v)
{
    sr_w16(w, v & 0xFFFFu);
    sr_w16(w, v >> 16);
}

static void sr_wreal(sr_blob_writer *w, sr_real x)
{
    uint32_t bits;
    sr_memcopy(&bits, &x, sizeof bits);   /* binary32 or Q16.16: both 32 bits */
    sr_w32(w, bits);
}

static void sr_wvec(sr_blob_writer *w, sr_vec3 v)
{
    sr_wreal(w, v.x);
    sr_wreal(w, v.y);
    sr_wreal(w, v.z);
}

static void sr_wrgb(sr_blob_writer *w, sr_rgb c)
{
    sr_wreal(w, c.r);
    sr_wreal(w, c.g);
    sr_wreal(w, c.b);
}

static void sr_write_light(sr_blob_writer *w, const sr_light *l)
{
    unsigned flags = (l->shadowless ? SR_BLOB_L_SHADOWLESS : 0u) | (l->area ? SR_BLOB_L_AREA : 0u) |
                     (l->jitter ? SR_BLOB_L_JITTER : 0u) | (l->circular ? SR_BLOB_L_CIRCULAR : 0u) |
                     (l->orient ? SR_BLOB_L_ORIENT : 0u) |
                     (l->area_illumination ? SR_BLOB_L_AREA_ILLUMINATION : 0u);
    sr_wvec(w, l->pos);
    sr_wrgb(w, l->colour);
    sr_wvec(w, l->axis1);
    sr_wvec(w, l->axis2);
    sr_wreal(w, l->fade_distance);
    sr_wreal(w, l->fade_power);
    sr_w16(w, (unsigned)l->n1);
    sr_w16(w, (unsigned)l->n2);
    sr_w8(w, (unsigned)(l->adaptive + 1));
    sr_w8(w, flags);
    sr_w8(w, l->warned & 0xFFu);
    sr_w8(w, 0);
    sr_w32(w, (uint32_t)l->line);
    sr_w32(w, (uint32_t)l->col);
}

static void sr_wmatrix(sr_blob_writer *w, sr_real (*m)[3])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            sr_wreal(w, m[i][j]);
}

static void sr_write_pattern(sr_blob_writer *w, const sr_pattern *pt)
{
    int i;
    sr_w8(w, pt->kind);
    sr_w8(w, pt->wave);
    sr_w16(w, pt->nmap);
    sr_w32(w, (uint32_t)pt->line);
    sr_w32(w, (uint32_t)pt->col);
    sr_wmatrix(w, (sr_real (*)[3])(uintptr_t)pt->m);
    sr_wvec(w, pt->t);
    for (i = 0; i < 3; i++)
        sr_wrgb(w, pt->colour[i]);
    sr_wvec(w, pt->u.brick.size);
    sr_wreal(w, pt->u.brick.mortar);
    sr_wvec(w, pt->gradient);
    sr_wreal(w, pt->frequency);
    sr_wreal(w, pt->phase);
    for (i = 0; i < (int)pt->nmap; i++) {
        sr_wreal(w, pt->map[i].value);
        sr_wrgb(w, pt->map[i].colour);
    }
}

static void sr_write_material(sr_blob_writer *w, const sr_material *m, unsigned pattern_plus1)
{
    const sr_finish *f = &m->finish;
    sr_w16(w, pattern_plus1);
    sr_w16(w, 0);
    sr_wrgb(w, m->pigment);
    sr_wrgb(w, f->ambient);
    sr_wreal(w, f->diffuse);
    sr_wreal(w, f->brilliance);
    sr_wreal(w, f->phong);
    sr_wreal(w, f->phong_size);
    sr_wreal(w, f->specular);
    sr_wreal(w, f->roughness);
    sr_wrgb(w, f->reflection);
}

/* An object's geometry (a transformed one's base after its matrices). */
static void sr_write_object(sr_blob_writer *w, const sr_object *o)
{
    int i;
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        sr_wvec(w, o->g.sphere.centre);
        sr_wreal(w, o->g.sphere.radius);
        break;
    case SR_OBJ_PLANE:
        sr_wvec(w, o->g.plane.normal);
        sr_wreal(w, o->g.plane.dist);
        break;
    case SR_OBJ_BOX:
        sr_wvec(w, o->g.box.lo);
        sr_wvec(w, o->g.box.hi);
        break;
    case SR_OBJ_DISC:
        sr_wvec(w, o->g.disc->centre);
        sr_wvec(w, o->g.disc->normal);
        sr_wreal(w, o->g.disc->radius);
        sr_wreal(w, o->g.disc->hole);
        break;
    case SR_OBJ_CONE:
        sr_wvec(w, o->g.cone->base);
        sr_wvec(w, o->g.cone->cap);
        sr_wreal(w, o->g.cone->r1);
        sr_wreal(w, o->g.cone->r2);
        sr_w8(w, o->g.cone->open);
        sr_w8(w, o->g.cone->cylinder);
        sr_w16(w, 0);
        break;
    case SR_OBJ_TRIANGLE:
        sr_w8(w, o->g.tri->smooth);
        sr_w8(w, 0);
        sr_w16(w, 0);
        for (i = 0; i < 3; i++)
            sr_wvec(w, o->g.tri->v[i]);
        if (o->g.tri->smooth)
            for (i = 0; i < 3; i++)
                sr_wvec(w, o->g.tri->vn[i]);
        break;
    case SR_OBJ_TRANSFORMED:
        sr_wmatrix(w, o->g.xf->inv);
        sr_wmatrix(w, o->g.xf->fwd);
        sr_wvec(w, o->g.xf->t);
        sr_w8(w, o->g.xf->base.type);
        sr_w8(w, 0);
        sr_w16(w, 0);
        if (o->g.xf->base.type != SR_OBJ_TRANSFORMED)   /* never nested (parse_transform.c) */
            sr_write_object(w, &o->g.xf->base);
        break;
    }
}

int sr_blob_unsupported(const sr_context *ctx, int *line, int *col, const char **what)
{
    int i;
    /* a type or pattern kind past those sr_write_object and
     * sr_write_pattern know: added to the scene model since */
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        const sr_pattern *pt = ctx->materials[o->material].pattern;
        if (o->type > SR_OBJ_TRANSFORMED ||
            (o->type == SR_OBJ_TRANSFORMED && o->g.xf->base.type >= SR_OBJ_TRANSFORMED)) {
            *line = o->line;
            *col = 1;
            *what = "this object";
            return 1;
        }
        if (pt && pt->kind > SR_PAT_BRICK) {
            *line = pt->line;
            *col = pt->col;
            *what = "a noise pattern";
            return 1;
        }
    }
    if (ctx->cam.orthographic) {   /* the blob's camera has no type yet */
        *line = ctx->cam.line;
        *col = ctx->cam.col;
        *what = "an orthographic camera";
        return 1;
    }
    if (ctx->sky && ctx->sky->kind > SR_PAT_BRICK) {
        *line = ctx->sky->line;
        *col = ctx->sky->col;
        *what = "a noise pattern";
        return 1;
    }
    return 0;
}

/* The tables, deduplicated against their last SR_BLOB_WINDOW entries (so
 * the work stays linear): materials by value, patterns by identity. */
#define SR_BLOB_WINDOW 16

static int sr_same_bytes(const void *a, const void *b, size_t n)
{
    const unsigned char *x = (const unsigned char *)a, *y = (const unsigned char *)b;
    size_t i;
    for (i = 0; i < n; i++)
        if (x[i] != y[i])
            return 0;
    return 1;
}

static int sr_same_material(const sr_material *a, const sr_material *b)
{
    return a->pattern == b->pattern && sr_same_bytes(&a->pigment, &b->pigment, sizeof a->pigment) &&
           sr_same_bytes(&a->finish, &b->finish, sizeof a->finish);
}

/* scratch[i]: object i's material in the table; scratch[n + k]: the object
 * whose material is the table's entry k. Returns the table's size. */
static int sr_material_table(const sr_context *ctx, uint32_t *scratch)
{
    int n = ctx->nobjects, count = 0, i, k;
    for (i = 0; i < n; i++) {
        const sr_material *m = &ctx->materials[ctx->objects[i].material];
        for (k = count - 1; k >= 0 && k >= count - SR_BLOB_WINDOW; k--)
            if (sr_same_material(m, &ctx->materials[ctx->objects[scratch[n + k]].material]))
                break;
        if (k < 0 || k < count - SR_BLOB_WINDOW) {
            k = count++;
            scratch[n + k] = (uint32_t)i;
        }
        scratch[i] = (uint32_t)k;
    }
    return count;
}

/* The pattern table: the table materials' patterns, then the sky's, each
 * distinct one once (within the window), in that order. scratch[2n + k]:
 * table material k's pattern + 1 (0: none); *sky: the sky's + 1. Writes
 * them when emit is given; returns their count. */
static int sr_pattern_table(const sr_context *ctx, uint32_t *scratch, int nmat, unsigned *sky,
                            sr_blob_writer *emit)
{
    const sr_pattern *recent[SR_BLOB_WINDOW];
    int n = ctx->nobjects, k, j, count = 0;
    *sky = 0;
    for (k = 0; k <= nmat; k++) {
        const sr_pattern *q = k == nmat ? ctx->sky : ctx->materials[ctx->objects[scratch[n + k]].material].pattern;
        uint32_t index = 0;
        if (q) {
            for (j = 0; j < count && j < SR_BLOB_WINDOW; j++)
                if (recent[(count - 1 - j) % SR_BLOB_WINDOW] == q)
                    break;
            if (j == count || j == SR_BLOB_WINDOW) {
                recent[count % SR_BLOB_WINDOW] = q;
                if (emit)
                    sr_write_pattern(emit, q);
                j = 0;
                count++;
            }
            index = (uint32_t)(count - j);   /* + 1 */
        }
        if (k == nmat)
            *sky = index;
        else
            scratch[2 * n + k] = index;
    }
    return count;
}

size_t sr_blob_write_section(const sr_context *ctx, unsigned char *out, size_t cap, uint32_t *scratch)
{
    sr_blob_writer w;
    const sr_camera *c = &ctx->cam;
    int i, nmat, npat;
    unsigned sky;
    w.p = out;
    w.n = 0;
    w.cap = cap;
    nmat = sr_material_table(ctx, scratch);
    npat = sr_pattern_table(ctx, scratch, nmat, &sky, 0);
    /* section header; the payload length is patched in below */
    sr_w8(&w, SR_FIXED ? SR_BLOB_MATH_FIXED : SR_BLOB_MATH_FLOAT);
    sr_w8(&w, 0);
    sr_w16(&w, 0);
    sr_w32(&w, 0);
    sr_w8(&w, ctx->linear_output ? 1u : 0u);
    sr_w8(&w, 0);
    sr_w16(&w, (unsigned)ctx->max_trace_level);
    sr_wreal(&w, ctx->adc_bailout);
    sr_wreal(&w, ctx->assumed_gamma);
    sr_wrgb(&w, ctx->background);
    sr_wrgb(&w, ctx->ambient_light);
    sr_w32(&w, (uint32_t)ctx->lossy_line);
    sr_w32(&w, (uint32_t)ctx->lossy_col);
    sr_wvec(&w, c->location);
    sr_wvec(&w, c->direction);
    sr_wvec(&w, c->right);
    sr_wvec(&w, c->up);
    sr_wreal(&w, c->aperture);
    sr_wreal(&w, c->focal_distance);
    sr_wreal(&w, c->confidence);
    sr_wreal(&w, c->variance);
    sr_w16(&w, (unsigned)c->blur_samples);
    sr_w16(&w, (unsigned)c->blur_min);
    sr_w16(&w, (unsigned)ctx->nlights);
    sr_w16(&w, (unsigned)npat);
    sr_w16(&w, (unsigned)nmat);
    sr_w16(&w, (unsigned)ctx->nobjects);
    sr_w16(&w, sky);
    sr_w16(&w, 0);
    for (i = 0; i < ctx->nlights; i++)
        sr_write_light(&w, &ctx->lights[i]);
    sr_pattern_table(ctx, scratch, nmat, &sky, &w);
    for (i = 0; i < nmat; i++)
        sr_write_material(&w, &ctx->materials[ctx->objects[scratch[ctx->nobjects + i]].material],
                          scratch[2 * ctx->nobjects + i]);
    for (i = 0; i < ctx->nobjects; i++) {
        const sr_object *o = &ctx->objects[i];
        sr_w8(&w, o->type);
        sr_w8(&w, o->no_shadow);
        sr_w16(&w, scratch[i]);
        sr_w32(&w, (uint32_t)o->line);
        sr_write_object(&w, o);
    }
    if (out && w.n <= cap) {
        uint32_t plen = (uint32_t)(w.n - SR_BLOB_SECTION_HEADER_BYTES);
        out[4] = (unsigned char)plen;
        out[5] = (unsigned char)(plen >> 8);
        out[6] = (unsigned char)(plen >> 16);
        out[7] = (unsigned char)(plen >> 24);
    }
    return w.n;
}
