/* worker_app.c - an application's translation unit for test_worker_layout:
 * the Makefile compiles it once per SR_APP name, each time with other
 * SR_MAX_* / SR_ENABLE_* -D flags than the core, as a program built
 * carelessly against the library would be. It reports what the core's
 * sr_worker_init and sr_render_line make of its sr_worker. */
#include <stddef.h>
#include <string.h>

#include "scanray/scanray.h"
#include "worker_app.h"

#define SR_APP_CAT2(a, b) a##b
#define SR_APP_CAT(a, b) SR_APP_CAT2(a, b)

sr_app_result SR_APP_CAT(SR_APP, _try)(const sr_context *ctx)
{
    /* the app's worker with a guard zone after it: the core must write
     * nothing but w->layout, neither in this program's sr_worker nor after it */
    static struct {
        sr_worker w;
        unsigned char guard[SR_APP_GUARD];
    } a;
    static uint8_t row[SR_APP_MAX_WIDTH * 3];
    sr_app_result r;
    size_t i;
    const unsigned char *p = (const unsigned char *)&a;
    memset(&a, 0xAB, sizeof a);
    r.size = sizeof(sr_worker);
    r.layout = SR_WORKER_LAYOUT;
    r.init = sr_worker_init(&a.w);
    r.bytes_changed = 0;
    for (i = 0; i < sizeof a; i++)
        if (p[i] != 0xAB && (i < offsetof(sr_worker, layout) ||
                             i >= offsetof(sr_worker, layout) + sizeof a.w.layout))
            r.bytes_changed++;
    r.line = sr_render_line(ctx, &a.w, 0, row);
    return r;
}
