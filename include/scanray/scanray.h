/* scanray.h - the one header a firmware author includes.
 *
 * scanray renders a POV-Ray 3.7 scene subset scanline by scanline. The core
 * is freestanding C99: it takes one memory block at sr_create() and never
 * allocates again; output leaves through a scanline callback (sr_sink).
 *
 *     static unsigned char block[64 * 1024];
 *     sr_context *ctx;
 *     sr_error err;
 *     sr_config cfg = SR_CONFIG_DEFAULT;      // 320x240, sRGB output
 *     if (sr_create(&ctx, block, sizeof block, &cfg, text, len, "scene.pov", &err) != SR_OK)
 *         report(err.file, err.line, err.col, err.msg);
 *     static sr_worker w;                     // counters; its render state is in the block
 *     static uint8_t row[320 * 3];
 *     sr_worker_init(&w);                     // SR_ERR_ARG: built with other SR_* than the core
 *     sr_render(ctx, &w, row, &sink, 0, cfg.height);  // sink.lines() gets RGB888 rows
 */
#ifndef SCANRAY_H
#define SCANRAY_H

#include <stddef.h>
#include <stdint.h>

#include "sr_config.h"
#include "sr_status.h"

#define SR_VERSION_STRING "0.1.0"

/* Where an error was found. Filled by sr_create(); caller-owned, so two
 * contexts never share an error string. line/col are 1-based, 0 if none. */
typedef struct sr_error {
    sr_status status;
    const char *file;      /* the name passed to sr_create() */
    int line, col;
    char msg[160];         /* e.g. "unsupported keyword 'torus'" */
} sr_error;

/* A warning: the scene renders, but as POV-Ray warns (e.g. "assumed_gamma
 * not specified ..."). sr_create() calls it once per warning, in file order,
 * with status SR_OK and file/line/col/msg filled; *w is valid only during
 * the call. May be NULL: warnings are then dropped. */
typedef void (*sr_warn_fn)(void *user, const sr_error *w);

/* #include "NAME" of any file but colors.inc (which is built in): the
 * caller finds and reads it, so the core opens no files. `from` is the
 * including file's name as the core knows it. Return 0 with *text, *len
 * (valid until sr_create returns) and *path (the file's name for messages
 * and for its own includes; valid as long as the caller reads errors), or
 * non-zero with why in msg (NUL-terminated, at most msg_size bytes). */
typedef int (*sr_include_fn)(void *user, const char *name, const char *from, const char **text,
                             size_t *len, const char **path, char *msg, size_t msg_size);

/* What a render needs to know besides the scene. */
typedef struct sr_config {
    int width, height;     /* image size in pixels, 1..SR_MAX_IMAGE_SIZE */
    unsigned gamma_milli;  /* output gamma x1000: 0 = sRGB, POV-Ray 3.7's default
                              file gamma; 1000 = linear; 2200 = a 1/2.2 power.
                              A scene with gamma correction off (#version
                              before 3.7, no assumed_gamma) is linear whatever
                              this says, as in POV-Ray */
    sr_warn_fn warn;       /* NULL: no warnings */
    void *warn_user;       /* passed to warn */
    sr_include_fn include; /* NULL: only "colors.inc" can be included */
    void *include_user;    /* passed to include */
    /* The frame's work, known at sr_create (src/plan.c). Every field may be
     * left 0 (SR_CONFIG_DEFAULT does). */
    uint64_t max_rays;     /* refuse a scene whose worst case exceeds this many
                              rays a frame; 0 = SR_DEFAULT_MAX_RAYS (sr_config.h),
                              UINT64_MAX = no limit */
    uint64_t budget_rays;  /* 0: none; else area-light grids, blur samples and
                              reflection depth are reduced until the worst case
                              fits (the order: README, "Budgets") */
    uint64_t budget_cycles;            /* 0: none; else the same, with rays
                                          weighed by cycles_per_ray */
    uint32_t cycles_per_ray[3];        /* SR_RAY_PRIMARY, _SHADOW, _REFLECTION:
                                          the port's calibration (0 counts 1) */
    int workers;           /* workers rendering this context at the same time
                              (threads), 0 = 1: sr_create carves a worker area
                              sized to the scene for each (see sr_worker) */
    const char *clock;     /* POV-Ray's +K: the value of `clock` as a decimal
                              number ("0.75", "-2.5e-1"); NULL: clock is 0 and
                              clock_on false. Given, clock_on is true (as +K
                              makes it in POV-Ray 3.7) */
} sr_config;

#define SR_CONFIG_DEFAULT { 320, 240, 0u, 0, 0, 0, 0, 0, 0, 0, { 0, 0, 0 }, 0, 0 }

/* The kinds of ray, indices of sr_config.cycles_per_ray. */
enum { SR_RAY_PRIMARY, SR_RAY_SHADOW, SR_RAY_REFLECTION };

/* Counters of the work done: the effect plan made visible. */
typedef struct sr_stats {
    uint64_t pixels;
    uint64_t primary_rays;
    uint64_t shadow_rays;       /* rays traced toward a light (or a light sample) */
    uint64_t reflection_rays;
    uint64_t occluder_cache_hits; /* shadow rays answered by the last occluder */
    uint64_t transmitted_rays;  /* rays continued through a transparent surface */
} sr_stats;

/* Per-thread render state: counters, and which of the context's worker
 * areas this worker uses. One per thread rendering lines at once, owned by
 * the caller (a static, a thread's stack, the heap); a few dozen bytes.
 *
 * What a render changes besides the counters (the last-occluder cache, the
 * adaptive area lights' sample memo) is sized to the scene at sr_create and
 * lives in the memory block: cfg.workers areas ("slots"), one per worker
 * rendering at the same time. sr_worker_init sets slot 0; a program with
 * threads sets w->slot = 0 .. cfg.workers - 1, a different one per thread
 * (sr_render refuses a slot the context has not got). The cache never
 * changes a pixel, only how fast it is found; a worker's slot is reset by
 * its first render after sr_worker_init.
 *
 * SR_WORKER_LAYOUT stamps the configuration the core was built with
 * (SR_MAX_LIGHTS, SR_ENABLE_AREA_LIGHTS, SR_MAX_ADAPTIVE_SIZE), so a
 * program must see the values the core was built with. sr_worker_init()
 * checks that: it hands the core this translation unit's sizeof(sr_worker)
 * and SR_WORKER_LAYOUT; on a mismatch it returns SR_ERR_ARG and writes only
 * w->layout (0: unusable; sr_render_line and sr_render then refuse the
 * worker with SR_ERR_ARG), never an overrun. */
typedef struct sr_worker {
    sr_stats stats;     /* work done since sr_worker_init */
    uint32_t layout;    /* SR_WORKER_LAYOUT once sr_worker_init accepted it; at
                           the same offset in every configuration (sr_stats
                           has a fixed size) */
    uint32_t slot;      /* the context's worker area it uses: 0 .. cfg.workers - 1 */
    uint32_t fresh;     /* 1 after sr_worker_init: the next render resets the slot */
} sr_worker;

/* The configuration the core's rendering depends on, as this translation
 * unit sees it: SR_MAX_LIGHTS (1..255) in bits 0-7; with area lights, bit 19 and
 * SR_MAX_ADAPTIVE_SIZE (2..1025) in bits 8-18; a tag above (a zeroed
 * worker never passes for an initialised one). */
#define SR_WORKER_LAYOUT ((uint32_t)0x5B000000u | (uint32_t)(SR_MAX_LIGHTS) | \
                          ((SR_ENABLE_AREA_LIGHTS) ? ((uint32_t)1u << 19) | \
                                                     ((uint32_t)(SR_MAX_ADAPTIVE_SIZE) << 8) : 0u))

/* The scanline sink, in the spirit of LVGL's flush callback. Any callback
 * may be NULL. A non-zero return from begin or lines aborts the render
 * with SR_ERR_ABORTED (end is still called). */
typedef struct sr_sink {
    void *user;
    int  (*begin)(void *user, int width, int height, int y0, int y1);
    int  (*lines)(void *user, int y, int count, const uint8_t *rgb); /* count rows of width*3 bytes */
    void (*end)(void *user, sr_status status);
    void (*progress)(void *user, int lines_done, int lines_total);
} sr_sink;

typedef struct sr_context sr_context;   /* opaque; lives inside the memory block */

/* Parse `text` (len bytes, need not be NUL-terminated) into `mem`, build the
 * effect plan and everything the render needs. After this the context never
 * allocates. `file` is only used in error reports. On failure *out is NULL
 * and err (if not NULL) says what and where. */
sr_status sr_create(sr_context **out, void *mem, size_t mem_size,
                    const sr_config *cfg, const char *text, size_t len,
                    const char *file, sr_error *err);

/* The same from a compiled scene (scanray --compile, or sr_compile): the
 * blob (len bytes, read in place, any alignment) is checked (magic,
 * version, length, CRC-32) and every value validated as the parser
 * validates it; then the same precomputation and fixed-point range checks
 * as for text. Errors: SR_ERR_BLOB (malformed), SR_ERR_RANGE,
 * SR_ERR_LIMIT, SR_ERR_UNSUPPORTED, SR_ERR_NOMEM, with "compiled scene,
 * offset N: ..." in err->msg. A blob may hold a float and a fixed-point
 * section: each core reads its own (pixels == those of the text); a blob
 * holding only the other math's is converted, rounded to nearest. Works
 * with the parser compiled out (SR_ENABLE_PARSER=0). */
sr_status sr_create_from_blob(sr_context **out, void *mem, size_t mem_size,
                              const sr_config *cfg, const void *blob, size_t len,
                              const char *file, sr_error *err);

/* 1 if data starts like a compiled scene (its magic), else 0. */
int sr_blob_probe(const void *data, size_t len);

/* Compile scene text into a blob in mem (the block also holds the parse;
 * SR_ERR_NOMEM asks for a larger one): *blob points into mem, *blob_len
 * bytes. prev/prev_len: a blob of the other math to add this math's
 * section to (NULL, 0 for none). The scene is loaded as sr_create loads it,
 * so it fails where the text would. SR_ERR_UNSUPPORTED with
 * SR_ENABLE_PARSER=0. */
sr_status sr_compile(void *mem, size_t mem_size, const sr_config *cfg,
                     const char *text, size_t len, const char *file,
                     const void *prev, size_t prev_len,
                     const unsigned char **blob, size_t *blob_len, sr_error *err);

/* Bytes of the block the context actually uses: size your block from it. */
/* Bytes of the block this scene needs: the most sr_create had in use at
 * once (the parse's temporary state included), so a block of exactly this
 * size works. Size your block from it; a block too small fails with
 * SR_ERR_NOMEM and a message naming how many bytes it had and needed. */
size_t sr_memory_used(const sr_context *ctx);

/* Bytes of each worker area (sr_worker) in the block: the scene's lights'
 * occluder cache and its largest adaptive light's sample memo. */
size_t sr_worker_bytes(const sr_context *ctx);

/* Zero a worker before its first render and check that the caller was built
 * with the core's configuration (see sr_worker): SR_OK, or SR_ERR_ARG
 * when size or layout differ (or w is NULL). Call it as sr_worker_init(w);
 * the _checked form is what the macro expands to. */
sr_status sr_worker_init_checked(sr_worker *w, size_t size, uint32_t layout);
#define sr_worker_init(w) sr_worker_init_checked((w), sizeof(sr_worker), SR_WORKER_LAYOUT)

/* Render one row into rgb (width*3 bytes). Reentrant: the context is
 * read-only after sr_create, so several threads may render different rows
 * of one context, each with its own worker. The bytes depend only on the
 * scene, the config and y. */
sr_status sr_render_line(const sr_context *ctx, sr_worker *w, int y, uint8_t *rgb);

/* Render rows y0..y1-1 in order to the sink with the caller's worker and
 * row buffer (width*3 bytes, handed to sink->lines); w->stats counts the
 * work (they add up over calls until sr_worker_init). Reentrant like
 * sr_render_line: threads may render bands of one context at once. */
sr_status sr_render(const sr_context *ctx, sr_worker *w, uint8_t *row, const sr_sink *sink,
                    int y0, int y1);

/* Row order (order.c). TOP_DOWN is the stream order of a file. INTERLACED
 * is for displays on slow boards: rows 0, 8, 16, ... of the band first, then
 * 4, 12, ..., then 2, 6, ..., then the odd rows (PNG's Adam7 row passes),
 * so the whole picture shows coarsely after an eighth of the frame. Every
 * row comes exactly once with the bytes of a top-down render. */
typedef enum sr_order { SR_ORDER_TOP_DOWN = 0, SR_ORDER_INTERLACED = 1 } sr_order;

/* The i-th row (0 <= i < y1 - y0) the order renders, or -1 outside. */
int sr_order_row(sr_order order, int y0, int y1, int i);
/* How many rows from that row (>= 1, within the band) it may stand for
 * on a display until a later pass draws them: 8, 4, 2 or 1 interlaced,
 * 1 top-down; 0 outside. Replicating it there gives the coarse preview. */
int sr_order_span(sr_order order, int y0, int y1, int i);
/* sr_render with rows in `order`: sink->lines gets one row at a time, and
 * sink->progress counts rows delivered. TOP_DOWN is exactly sr_render. */
sr_status sr_render_ordered(const sr_context *ctx, sr_worker *w, uint8_t *row, const sr_sink *sink,
                            int y0, int y1, sr_order order);

/* Effects the scene calls for, decided at sr_create (the effect plan). */
typedef struct sr_plan {
    int lights, area_lights, shadow_lights;
    int blur_samples;           /* primary rays per pixel (1 without focal blur) */
    int reflective_objects;
    int max_trace_level;
    int objects;
    /* The frame's worst case at the settings it renders with (after any
     * budget), saturated at UINT64_MAX: the counters never exceed it. */
    uint64_t worst_rays;                 /* all kinds, the whole image */
    uint64_t worst_rays_per_pixel;       /* primary + shadow + reflection */
    uint64_t worst_primary_per_pixel, worst_shadow_per_pixel, worst_reflection_per_pixel;
    uint64_t worst_cycles;               /* weighed by cfg.cycles_per_ray */
    uint64_t least_rays;                 /* the worst case with every knob at
                                            its least: 1 sample, 1 level */
    /* What the budget reduced (the scene's own values when it did not). */
    int budget_reduced;                  /* 1 if any knob was reduced */
    int budget_grid_n1, budget_grid_n2;  /* the largest area-light grid (0x0: none) */
    int budget_lights_reduced;           /* area lights whose grid was reduced */
    int budget_blur;                     /* blur_samples (1: no focal blur) */
    int budget_depth;                    /* max_trace_level */
    uint64_t worst_transmitted_per_pixel; /* rays through transparent surfaces (0 in a
                                             scene without any); in worst_rays, and
                                             weighed as reflection rays in worst_cycles */
    /* The switches of sr_config.h the scene's rendering calls for
     * (SR_FEATURE_* bits, read from the scene as loaded, before any budget):
     * a core built with one of them 0 refuses the scene. scanray --compile
     * --features FILE.h writes them as a header for a firmware build. */
    unsigned features;
} sr_plan;
#define SR_FEATURE_AREA_LIGHTS 0x01u    /* SR_ENABLE_AREA_LIGHTS */
#define SR_FEATURE_DOF 0x02u            /* SR_ENABLE_DOF */
#define SR_FEATURE_REFLECTION 0x04u     /* SR_ENABLE_REFLECTION */
#define SR_FEATURE_SHAPES 0x08u         /* SR_ENABLE_SHAPES */
#define SR_FEATURE_TRIANGLES 0x10u      /* SR_ENABLE_TRIANGLES */
#define SR_FEATURE_TRANSFORMS 0x20u     /* SR_ENABLE_TRANSFORMS */
#define SR_FEATURE_PATTERNS 0x40u       /* SR_ENABLE_PATTERNS */
#define SR_FEATURE_BVH 0x80u            /* SR_ENABLE_BVH: 8 or more bounded objects */
void sr_get_plan(const sr_context *ctx, sr_plan *plan);

#endif
