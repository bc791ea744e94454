/* scene.h - the scene model the renderer reads: immutable after sr_create. */
#ifndef SR_SCENE_H
#define SR_SCENE_H

#include "scanray/scanray.h"
#include "arena.h"
#include "encode.h"
#include "vec.h"

typedef struct sr_finish {
    sr_rgb ambient;          /* ambient (0.1): times pigment and ambient_light */
    sr_real diffuse;         /* diffuse (0.6) */
    sr_real brilliance;      /* brilliance (1): exponent on N.L */
    sr_real phong;           /* phong (0) */
    sr_real phong_size;      /* phong_size (40) */
    sr_real specular;        /* specular (0) */
    sr_real roughness;       /* roughness (0.05); Blinn exponent 1/roughness */
    sr_rgb reflection;       /* reflection (0) */
} sr_finish;

typedef struct sr_material {
    sr_rgb pigment;
    sr_finish finish;
    /* precomputed at init */
    sr_real specular_exp;    /* 1/roughness */
    uint8_t reflective;      /* max(reflection) > 0 */
    uint8_t transparent;     /* filter or transmit is not 0 (transparency.c); its opacity
                                and pass colour are computed where they are used
                                (transparency.h), so opaque scenes' materials stay small */
    const struct sr_pattern *pattern;   /* a pattern pigment (pattern.h), or NULL: pigment */
    sr_real filter, transmit;   /* the plain pigment's (0: opaque) */
} sr_material;

/* disc, cone (and cylinder), triangle (and smooth_triangle, mesh): shape.h.
 * SR_OBJ_TRANSFORMED: another type's object under an affine transform
 * (rotate, non-uniform scale, matrix): g.xf holds it (transform.c). */
typedef enum sr_obj_type { SR_OBJ_SPHERE, SR_OBJ_PLANE, SR_OBJ_BOX, SR_OBJ_DISC, SR_OBJ_CONE, SR_OBJ_TRIANGLE,
                           SR_OBJ_TRANSFORMED } sr_obj_type;

struct sr_disc;
struct sr_cone;
struct sr_tri;
struct sr_xform;

/* sr_object.no_shadow's bits: the scene's no_shadow, and (set at init) a
 * transparent material: the opaque shadow tests skip both; transparency.c
 * filters the light through the second. */
#define SR_NO_SHADOW 1u
#define SR_SHADOW_FILTERS 2u

typedef struct sr_object {
    uint8_t type;            /* sr_obj_type */
    uint8_t no_shadow;       /* SR_NO_SHADOW | SR_SHADOW_FILTERS */
    uint16_t material;       /* index into materials */
    int line;                /* where it was declared, for range errors; before the
                                union, whose pointers align it to 8 on 64-bit hosts */
    union {
        struct { sr_vec3 centre; sr_real radius, inv_radius; } sphere;
        struct { sr_vec3 normal; sr_real dist; } plane;    /* normal . p = dist */
        struct { sr_vec3 lo, hi; } box;                    /* corners sorted per axis */
        struct sr_disc *disc;                              /* in the block (shape.h) */
        struct sr_cone *cone;
        struct sr_tri *tri;
        struct sr_xform *xf;                               /* SR_OBJ_TRANSFORMED */
    } g;
} sr_object;

/* An object of a plain type (never SR_OBJ_TRANSFORMED) in its own space,
 * and where that space is: world p = fwd q + t, object q = inv (p - t).
 * Fixed point: normalize.c scales inv so that no row's absolute sum
 * exceeds 1 (object coordinates are then at most the world offsets). */
typedef struct sr_xform {
    sr_real inv[3][3];       /* world -> object, rows */
    sr_real fwd[3][3];       /* object -> world */
    sr_vec3 t;
    struct sr_object base;
} sr_xform;

/* The parse warnings POV-Ray gives about a light (its exact texts are in
 * parse_scene.c, sr_light_check); the parser records which ones it gave. */
enum {
    SR_LIGHT_WARN_ORIENT_NOT_AREA = 1u << 0,   /* orient before/without area_light */
    SR_LIGHT_WARN_CIRCULAR_NOT_AREA = 1u << 1, /* circular before area_light */
    SR_LIGHT_WARN_ILLUM_NOT_AREA = 1u << 2,    /* area_illumination before/without area_light */
    SR_LIGHT_WARN_ORIENT_CIRCULAR = 1u << 3,   /* orient made the light circular */
    SR_LIGHT_WARN_ORIENT_LENGTHS = 1u << 4,    /* orient: only axis1's length is used */
    SR_LIGHT_WARN_ORIENT_SIZES = 1u << 5,      /* orient: n1 != n2 */
    SR_LIGHT_WARN_CIRCULAR_OFF = 1u << 6       /* orient's circle dropped: n1 or n2 is 1 */
};

typedef struct sr_light {
    sr_vec3 pos;             /* the centre of an area light */
    sr_rgb colour;
    int shadowless;
    /* area light */
    int area;                /* n1 * n2 > 1 */
    int n1, n2;
    sr_vec3 axis1, axis2;
    int adaptive;            /* -1: full grid; else POV-Ray's adaptive level */
    int jitter, circular, orient, area_illumination;
    const uint16_t *wu, *wv; /* full grid: POV-Ray's quadrant-average weight of
                                each column/row, in 2^-15 (see light.c) */
    int colour_decides;      /* |R|+|G|+|B| > 0.1: corners that differ matter */
    sr_real fade_distance, fade_power;   /* as written (not scaled) */
    sr_wide fade_w;          /* fade_distance in scene units, wide (normalize.c) */
    int fades;
    sr_real orient_len;      /* orient: |axis1|, the length of both turned axes */
    unsigned warned;         /* SR_LIGHT_WARN_* bits: POV-Ray's parse warnings */
    int plain_grid;          /* no jitter/circular/orient: the grid below */
    sr_vec3 grid_origin, step1, step2;
    int line, col;           /* of the light_source keyword, for errors */
} sr_light;

/* fog { distance D color C } (POV-Ray's constant fog, fog_type 1), on every
 * ray segment outside a transparent solid: with a = max(e^(-t/D), transmit),
 * colour = (1 - a) C + a ((1 - filter) + filter C) colour (shade.c). */
typedef struct sr_fog {
    int on;
    sr_real distance;        /* D as written */
    sr_wide distance_w;      /* D in scene units, wide (normalize.c, like fade_w) */
    sr_rgb colour;
    sr_real filter, transmit;
    int line, col;
} sr_fog;

typedef struct sr_camera {
    sr_vec3 location, direction, right, up;
    sr_vec3 right_unit, up_unit, dir_unit;
    sr_real aperture, focal_distance;
    int blur_samples;
    int blur_min;            /* blur_samples min, max: the minimum (POV-Ray default 0) */
    sr_real confidence, variance;   /* the adaptive stop (blur.c) */
    sr_real blur_z, blur_chi_last;  /* its chi-square constants (sr_blur_prepare) */
    sr_real lens_radius;     /* aperture / 4: POV-Ray's lens diameter is aperture/2 */
    int line, col;           /* of the camera keyword, for range errors; 0 if none */
    int orthographic;        /* camera { orthographic }: parallel rays from the image plane */
} sr_camera;

/* Bounding volume hierarchy over the bounded objects (spheres, boxes);
 * planes are tested separately. Nodes live in the memory block. */
typedef struct sr_bvh_node {
    sr_vec3 lo, hi;
    uint32_t first;          /* leaf: first index into bvh_index; inner: right child */
    uint16_t count;          /* leaf: objects; 0 = inner (left child follows) */
    uint16_t axis;
} sr_bvh_node;

#define SR_BVH_MIN_OBJECTS 8    /* fewer bounded objects: a flat loop is faster */
#define SR_BVH_LEAF_SIZE 4
#define SR_BVH_MAX_DEPTH 48     /* median splits halve: depth ~ log2(n) + 1 */

struct sr_context {
    sr_arena arena;
    sr_config cfg;
    const char *file;        /* the name given to sr_create, for warnings */
    int linear_output;       /* the scene turned gamma correction off (#version) */
    sr_real assumed_gamma;   /* global_settings' assumed_gamma; 0 = 1.0 (encode.c) */
    sr_camera cam;
    sr_rgb background;
    sr_rgb ambient_light;
    int max_trace_level;
    sr_real adc_bailout;
    sr_real reflect_max;     /* the largest reflection of any finish (plan.c) */

    sr_object *objects;
    int nobjects;
    sr_material *materials;
    int nmaterials;
    uint32_t *planes;        /* indices of unbounded objects */
    int nplanes;
    uint32_t *bounded;       /* indices of bounded objects, or NULL with a BVH */
    int nbounded;
    int needs_inv_d;         /* boxes or a BVH: rays carry 1/d */
    sr_bvh_node *bvh;
    uint32_t *bvh_index;
    int bvh_nodes;

    sr_light *lights;        /* nlights of them, in file order */
    int nlights;

    int scale_log2;                  /* fixed point: the scene was scaled by 2^k */
    int lossy_line, lossy_col;       /* fixed point: the first small value a '*' or '/'
                                        rounded (real.h), 0 if none */
    sr_plan plan;
    sr_encoding encoding;            /* linear value -> output byte */

    /* worker areas (scanray.h, sr_worker): nworkers of worker_bytes each,
     * the render state a worker changes, sized to this scene:
     * uint32_t last_occluder[nlights] (object index + 1, 0 = none), then
     * the adaptive memo's two bitmaps (done, lit) of memo_bytes each */
    unsigned char *worker_mem;
    size_t worker_bytes;
    size_t memo_bytes;               /* ceil(n1 n2 / 8) of the largest adaptive light */
    int nworkers;
    const struct sr_pattern *sky;    /* sky_sphere's pigment: rays that miss take it in
                                        their direction (pattern.h); NULL: background */
    /* transparency.c: 0 / NULL in a scene without transparent materials */
    int transparent_materials;       /* materials with filter or transmit */
    int both_materials;              /* ... that also reflect: the trace branches */
    uint32_t *filters;               /* indices of the objects that filter shadow rays */
    int nfilters;
    sr_real pass_max;                /* the largest max(pass) of any material */
    sr_fog *fog;                     /* NULL: none (in the block: a scene without
                                        one pays a pointer) */
};

/* The worker area of w (w->slot < ctx->nworkers, ctx->worker_bytes > 0). */
static inline uint32_t *sr_worker_occluders(const sr_context *ctx, const sr_worker *w)
{
    return (uint32_t *)(void *)(ctx->worker_mem + (size_t)w->slot * ctx->worker_bytes);
}
static inline uint8_t *sr_worker_memo(const sr_context *ctx, const sr_worker *w)
{
    return (uint8_t *)(sr_worker_occluders(ctx, w) + ctx->nlights);
}

/* Built by the parser: everything but the precomputed parts. */
sr_status sr_parse_scene(sr_context *ctx, const char *text, size_t len,
                         const char *file, sr_error *err);
/* Precompute per-object constants, the BVH and the effect plan. */
sr_status sr_scene_prepare(sr_context *ctx, sr_error *err);

#endif
