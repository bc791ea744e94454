/* sr_threads.c - rows rendered by N threads, delivered in order.
 *
 * Rows go in the row order asked for (sr_order: top-down, or interlaced for
 * a display); below, "index" counts rows in that order and y is the row
 * it names. Workers take the next index from a shared counter and render it
 * into a slot of a ring of rows; the calling thread hands finished rows to
 * `emit` strictly in order. A worker waits while its row is more than a
 * ring ahead of the writer (32 rows a thread, up to 8 MiB), so memory stays
 * bounded and the first row goes out as soon as it is done. Each worker
 * has its own sr_worker (counters) and its own worker area of the block
 * (slot i: occluder cache, adaptive memo): the pixels never depend on
 * which thread rendered them.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "sr_cli.h"

typedef struct sr_pool {
    const sr_core *core;
    const sr_context *ctx;
    int y0, y1, width;
    sr_order order;
    int ring;                 /* slots */
    uint8_t *rows;            /* ring * width * 3 */
    int *ready;               /* slot holds the row of index ready[slot] (or -1) */
    int next_index;           /* next index to hand to a worker */
    int written;              /* rows emitted so far */
    int stop;
    uint64_t rays;            /* all rays so far, for the progress display */
    sr_status status;
    pthread_mutex_t mu;
    pthread_cond_t cv;
} sr_pool;

typedef struct sr_thread_arg {
    sr_pool *pool;
    sr_worker worker;
    pthread_t tid;
} sr_thread_arg;

static void *sr_worker_main(void *arg)
{
    sr_thread_arg *ta = arg;
    sr_pool *p = ta->pool;
    for (;;) {
        int i, y, slot;
        sr_status st;
        uint64_t before = ta->worker.stats.primary_rays + ta->worker.stats.shadow_rays +
                          ta->worker.stats.reflection_rays + ta->worker.stats.transmitted_rays;
        pthread_mutex_lock(&p->mu);
        while (!p->stop && p->next_index < p->y1 - p->y0 && p->next_index >= p->written + p->ring)
            pthread_cond_wait(&p->cv, &p->mu);
        if (p->stop || p->next_index >= p->y1 - p->y0) {
            pthread_mutex_unlock(&p->mu);
            return NULL;
        }
        i = p->next_index++;
        pthread_mutex_unlock(&p->mu);
        y = sr_order_row(p->order, p->y0, p->y1, i);
        slot = i % p->ring;
        st = p->core->render_line(p->ctx, &ta->worker, y, p->rows + (size_t)slot * (size_t)p->width * 3u);
        pthread_mutex_lock(&p->mu);
        if (st != SR_OK && p->status == SR_OK) {
            p->status = st;
            p->stop = 1;
        }
        p->ready[slot] = i;
        p->rays += ta->worker.stats.primary_rays + ta->worker.stats.shadow_rays +
                   ta->worker.stats.reflection_rays + ta->worker.stats.transmitted_rays - before;
        pthread_cond_broadcast(&p->cv);
        pthread_mutex_unlock(&p->mu);
    }
}

static void sr_add_stats(sr_stats *a, const sr_stats *b)
{
    a->pixels += b->pixels;
    a->primary_rays += b->primary_rays;
    a->shadow_rays += b->shadow_rays;
    a->reflection_rays += b->reflection_rays;
    a->occluder_cache_hits += b->occluder_cache_hits;
    a->transmitted_rays += b->transmitted_rays;
}

sr_status sr_render_threads(const sr_core *core, const sr_context *ctx, int width, int threads, int y0, int y1,
                            sr_order order, sr_emit_fn emit, void *user, sr_stats *stats)
{
    sr_pool p;
    sr_thread_arg *ta;
    int i, started = 0;
    memset(&p, 0, sizeof p);
    memset(stats, 0, sizeof *stats);
    p.core = core;
    p.ctx = ctx;
    p.y0 = y0;
    p.y1 = y1;
    p.width = width;
    p.order = order;
    /* the ring lets a worker run ahead of a slow row (rows differ in cost
     * many times over: a penumbra against open floor) while the writer
     * waits for it: 32 rows a thread, at most 8 MiB, at least 4 a thread */
    p.ring = threads * 32;
    if ((size_t)p.ring * (size_t)p.width * 3u > ((size_t)8 << 20))
        p.ring = (int)(((size_t)8 << 20) / ((size_t)p.width * 3u));
    if (p.ring > y1 - y0)
        p.ring = y1 - y0;
    if (p.ring < threads * 4)
        p.ring = threads * 4;
    p.rows = malloc((size_t)p.ring * (size_t)p.width * 3u);
    p.ready = malloc(sizeof(int) * (size_t)p.ring);
    ta = calloc((size_t)threads, sizeof *ta);
    if (!p.rows || !p.ready || !ta) {
        free(p.rows);
        free(p.ready);
        free(ta);
        return SR_ERR_NOMEM;
    }
    for (i = 0; i < p.ring; i++)
        p.ready[i] = -1;
    p.next_index = 0;
    p.status = SR_OK;
    pthread_mutex_init(&p.mu, NULL);
    pthread_cond_init(&p.cv, NULL);
    /* the selected core checks this program's sr_worker before any thread runs */
    for (i = 0; i < threads; i++) {
        if (core->worker_init(&ta[i].worker, sizeof ta[i].worker, SR_WORKER_LAYOUT) != SR_OK)
            p.status = SR_ERR_ARG;
        ta[i].worker.slot = (uint32_t)i;   /* its own area of the block (cfg.workers >= threads) */
    }
    for (i = 0; i < threads && p.status == SR_OK; i++) {
        ta[i].pool = &p;
        if (pthread_create(&ta[i].tid, NULL, sr_worker_main, &ta[i]) != 0)
            break;
        started++;
    }
    if (started == 0) {
        if (p.status == SR_OK)
            p.status = SR_ERR_NOMEM;
    } else {
        /* the calling thread writes rows in order */
        pthread_mutex_lock(&p.mu);
        while (p.written < y1 - y0 && p.status == SR_OK) {
            int y = sr_order_row(order, y0, y1, p.written);
            int span = sr_order_span(order, y0, y1, p.written);
            int slot = p.written % p.ring;
            if (p.ready[slot] != p.written) {
                pthread_cond_wait(&p.cv, &p.mu);
                continue;
            }
            {
                uint64_t rays = p.rays;
                pthread_mutex_unlock(&p.mu);
                i = emit(user, y, span, p.rows + (size_t)slot * (size_t)p.width * 3u, rays);
            }
            pthread_mutex_lock(&p.mu);
            if (i != 0) {
                p.status = SR_ERR_ABORTED;
                break;
            }
            p.ready[slot] = -1;
            p.written++;
            pthread_cond_broadcast(&p.cv);
        }
        p.stop = 1;
        pthread_cond_broadcast(&p.cv);
        pthread_mutex_unlock(&p.mu);
    }
    for (i = 0; i < started; i++) {
        pthread_join(ta[i].tid, NULL);
        sr_add_stats(stats, &ta[i].worker.stats);
    }
    pthread_mutex_destroy(&p.mu);
    pthread_cond_destroy(&p.cv);
    free(p.rows);
    free(p.ready);
    free(ta);
    return p.status;
}
