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
    int workers;           /* workers rendering this context at the same time
                              (threads), 0 = 1: sr_create carves a worker area
                              sized to the scene for each (see sr_worker) */
} sr_config;

#define SR_CONFIG_DEFAULT { 320, 240, 0u, 0, 0, 0 }

/* Counters of the work done: the effect plan made visible. */
typedef struct sr_stats {
    uint64_t pixels;
    uint64_t primary_rays;
    uint64_t shadow_rays;       /* rays traced toward a light (or a light sample) */
    uint64_t reflection_rays;
    uint64_t occluder_cache_hits; /* shadow rays answered by the last occluder */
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

/* Effects the scene calls for, decided at sr_create (the effect plan). */
typedef struct sr_plan {
    int lights, area_lights, shadow_lights;
    int blur_samples;           /* primary rays per pixel (1 without focal blur) */
    int reflective_objects;
    int max_trace_level;
    int objects;
} sr_plan;
void sr_get_plan(const sr_context *ctx, sr_plan *plan);

#endif
