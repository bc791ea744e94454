/* pattern.h - pattern pigments (checker, gradient, hexagon, brick, and the
 * noise patterns bozo, spotted, granite, marble, wood, agate, leopard, onion) with
 * their colour lists and color_map, and the sky_sphere's pigment.
 *
 * A pattern is a function of the point in its own space, q = M p + t, where
 * (M, t) is the inverse of the pattern's transforms (scale, rotate,
 * translate inside the pigment, then the object's own after it). Before the
 * render (sr_pattern_finish) the pattern's own constants are folded into
 * (M, t) as well -- brick's cell size, hexagon's grid steps, gradient's
 * vector -- so that evaluation is a matrix product, exact integer floors
 * and fractions (fixed point: in 64 bits, so no hit point overflows it)
 * and a colour lookup. A material without a pattern never comes here. */
#ifndef SR_PATTERN_H
#define SR_PATTERN_H

#include "scanray/scanray.h"
#include "vec.h"
#include "noise.h"

typedef enum sr_pattern_kind {
    SR_PAT_CHECKER, SR_PAT_GRADIENT, SR_PAT_HEXAGON, SR_PAT_BRICK,
    /* the noise patterns (SR_ENABLE_NOISE): continuous, through a color_map */
    SR_PAT_BOZO, SR_PAT_SPOTTED, SR_PAT_GRANITE, SR_PAT_MARBLE, SR_PAT_WOOD, SR_PAT_AGATE,
    SR_PAT_LEOPARD, SR_PAT_ONION
} sr_pattern_kind;
#define SR_PAT_IS_NOISE(kind) ((kind) >= SR_PAT_BOZO)

/* POV-Ray's wave types for the noise patterns' value (marble and wood
 * default to the triangle wave, the others to the ramp) */
typedef enum sr_wave_type {
    SR_WAVE_RAMP, SR_WAVE_TRIANGLE, SR_WAVE_SINE, SR_WAVE_SCALLOP, SR_WAVE_CUBIC
} sr_wave_type;

/* A noise pattern's own items. */
typedef struct sr_noise_params {
    const uint16_t *hash;     /* the scene's noise hash (noise.h), in the caller's block */
    sr_turb turb;             /* turbulence <v>, octaves, omega, lambda */
    sr_real agate_turb;       /* agate_turb (1) */
    uint8_t gen;              /* noise_generator: 0 = the scene's (global_settings, 2), 1 or 2 */
    uint8_t has_turb;         /* turbulence, octaves, omega or lambda given: POV-Ray's turbulence warp */
    uint8_t wave_type;        /* sr_wave_type */
} sr_noise_params;

#define SR_MAX_COLOR_MAP 256      /* entries of a color_map (POV-Ray's own limit) */

typedef struct sr_map_entry {
    sr_real value;
    sr_rgb colour;
} sr_map_entry;

typedef struct sr_pattern {
    uint8_t kind;             /* sr_pattern_kind */
    uint8_t wave;             /* frequency or phase given: the wave is applied */
    uint16_t nmap;            /* color_map entries (gradient; 0: POV-Ray's default gray map) */
    sr_real m[3][3];          /* world -> pattern space */
    sr_vec3 t;
    sr_rgb colour[3];         /* checker, brick: 2; hexagon: 3 */
    union {
        struct {
            sr_vec3 size;     /* brick_size (<8, 3, 4.5>) */
            sr_real mortar;   /* mortar (0.5) */
            sr_vec3 mortar_frac;   /* sr_pattern_finish: mortar / brick_size per axis */
        } brick;
        sr_noise_params noise;
    } u;
    sr_vec3 gradient;         /* gradient <v> */
    sr_real frequency, phase; /* 1, 0 */
    const sr_map_entry *map;  /* nmap entries, values non-decreasing */
    /* sr_pattern_finish: (M, t) with the pattern's constants folded in */
    sr_real e[3][3];
    sr_vec3 et;
    int line, col;            /* of the pattern keyword, for range errors */
} sr_pattern;

/* The identity transform and POV-Ray's defaults for the kind. */
void sr_pattern_init(sr_pattern *pt, sr_pattern_kind kind);

/* The transforms, applied after what the pattern has (as POV-Ray applies
 * an object's or a pigment's transforms in order). 0, or -1 when a value
 * leaves the range the maths holds. */
int sr_pattern_translate(sr_pattern *pt, sr_vec3 v);
int sr_pattern_scale(sr_pattern *pt, sr_vec3 s);            /* no component 0 */
int sr_pattern_rotate(sr_pattern *pt, sr_vec3 degrees);     /* x, then y, then z */

/* Fold the pattern's constants into the transform; 0, or -1 (fixed point)
 * when a folded value is out of the range evaluation holds. */
int sr_pattern_finish(sr_pattern *pt);

/* Largest |component| of any colour the pattern can give, per channel. */
sr_rgb sr_pattern_bound(const sr_pattern *pt);

/* The colour at p. Fixed point: p is in the scene's scaled units and
 * scale_log2 the scene's scale (normalize.c: p is 2^scale_log2 times the
 * point as written); float: scale_log2 is 0. */
sr_rgb sr_pattern_colour(const sr_pattern *pt, sr_vec3 p, int scale_log2);

#if SR_ENABLE_NOISE
/* A noise pattern's value at q in its own space: the pattern's function,
 * POV-Ray's frequency, phase and wave (pattern_noise.c). */
sr_real sr_noise_pattern_eval(const sr_pattern *pt, const sr_pq3 *q);
#endif

#endif
