/* worker_app.h - what test_worker_layout asks of each application unit
 * (worker_app.c, compiled with other -D flags than the core). */
#ifndef WORKER_APP_H
#define WORKER_APP_H

#include <stddef.h>

#include "scanray/scanray.h"

#define SR_APP_GUARD 8192       /* more than any core's sr_worker */
#define SR_APP_MAX_WIDTH 16

typedef struct sr_app_result {
    size_t size;                /* the app's sizeof(sr_worker) */
    uint32_t layout;            /* the app's SR_WORKER_LAYOUT */
    sr_status init;             /* what sr_worker_init said */
    size_t bytes_changed;       /* bytes written but w->layout, guard included */
    sr_status line;             /* sr_render_line with that worker */
} sr_app_result;

sr_app_result app_lights_try(const sr_context *ctx);    /* SR_MAX_LIGHTS=15 */
sr_app_result app_noarea_try(const sr_context *ctx);    /* SR_ENABLE_AREA_LIGHTS=0 */
sr_app_result app_adaptive_try(const sr_context *ctx);  /* SR_MAX_ADAPTIVE_SIZE=17 */

#endif
