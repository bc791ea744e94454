/* scene_blob_write.c - one math's section of a compiled scene (the host's
 * side: scanray --compile; bare-metal images never call it).
 *
 * The payload, in this order (u8/u16/u32 little-endian, R a scalar: the
 * IEEE-754 binary32 bits in a float section, Q16.16 in a fixed one):
 *
 *   scene   u8 linear_output, u8 0, u16 max_trace_level, R adc_bailout,
 *           R assumed_gamma (0: 1.0), 3R background, 3R ambient_light,
 *           u32 lossy_line, u32 lossy_col
 *   camera  4 x 3R location direction right up, R aperture, R focal_distance,
 *           R confidence, R variance, u16 blur_samples, u16 blur_min
 *   counts  u16 lights, u16 objects
 *   light   3R pos, 3R colour, 3R axis1, 3R axis2, R fade_distance,
 *           R fade_power, u16 n1, u16 n2, u8 adaptive + 1, u8 flags
 *           (SR_BLOB_L_*), u8 warned, u8 0, u32 line, u32 col     (72 bytes)
 *   object  u8 type, u8 no_shadow, u16 0, u32 line, 6R geometry (sphere:
 *           centre radius 0 0; plane: normal dist 0 0; box: lo hi), 3R pigment,
 *           3R ambient, R diffuse brilliance phong phong_size specular
 *           roughness, 3R reflection                              (92 bytes)
 *
 * Everything else (unit vectors, 1/radius, the light grids, the BVH, the
 * fixed-point scale) is derived at load by the code the text path runs.
 */
#include "scene_blob.h"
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

static void sr_write_object(sr_blob_writer *w, const sr_object *o, const sr_material *m)
{
    const sr_finish *f = &m->finish;
    sr_w8(w, o->type);
    sr_w8(w, o->no_shadow);
    sr_w16(w, 0);
    sr_w32(w, (uint32_t)o->line);
    switch ((sr_obj_type)o->type) {
    case SR_OBJ_SPHERE:
        sr_wvec(w, o->g.sphere.centre);
        sr_wreal(w, o->g.sphere.radius);
        sr_w32(w, 0);
        sr_w32(w, 0);
        break;
    case SR_OBJ_PLANE:
        sr_wvec(w, o->g.plane.normal);
        sr_wreal(w, o->g.plane.dist);
        sr_w32(w, 0);
        sr_w32(w, 0);
        break;
    case SR_OBJ_BOX:
        sr_wvec(w, o->g.box.lo);
        sr_wvec(w, o->g.box.hi);
        break;
    case SR_OBJ_DISC:        /* sr_compile refuses these first */
    case SR_OBJ_CONE:
    case SR_OBJ_TRIANGLE:
    case SR_OBJ_TRANSFORMED: /* sr_compile refuses it */
        break;
    }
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

size_t sr_blob_write_section(const sr_context *ctx, unsigned char *out, size_t cap)
{
    sr_blob_writer w;
    const sr_camera *c = &ctx->cam;
    int i;
    w.p = out;
    w.n = 0;
    w.cap = cap;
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
    sr_w16(&w, (unsigned)ctx->nobjects);
    for (i = 0; i < ctx->nlights; i++)
        sr_write_light(&w, &ctx->lights[i]);
    for (i = 0; i < ctx->nobjects; i++)
        sr_write_object(&w, &ctx->objects[i], &ctx->materials[ctx->objects[i].material]);
    if (out && w.n <= cap) {
        uint32_t plen = (uint32_t)(w.n - SR_BLOB_SECTION_HEADER_BYTES);
        out[4] = (unsigned char)plen;
        out[5] = (unsigned char)(plen >> 8);
        out[6] = (unsigned char)(plen >> 16);
        out[7] = (unsigned char)(plen >> 24);
    }
    return w.n;
}
