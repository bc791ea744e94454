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
 *
 * What the threads share costs the render little: each sr_worker sits in
 * cache lines of its own (its counters change with every ray), and the
 * writer is woken once a batch of rows is ready (the first row at once),
 * not for every row: on a machine with as many cores as workers, each
 * wake-up takes its time from a worker.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "sr_cli.h"

/* two x86 cache lines: the spatial prefetcher fetches them in pairs */
#define SR_CACHE_LINE 128
/* rows the writer lets pile up before it is woken (fewer with a small ring) */
#define SR_WRITE_BATCH 16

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
    int batch;                /* the writer waits for this many rows (or the last) */
    int writer_waits;         /* the writer sleeps on rows_cv */
    int workers_wait;         /* workers sleeping on room_cv */
    uint64_t rays;            /* all rays so far, for the progress display */
    sr_status status;
    pthread_mutex_t mu;
    pthread_cond_t rows_cv;   /* rows for the writer */
    pthread_cond_t room_cv;   /* room in the ring for the workers */
} sr_pool;

typedef struct sr_thread_arg {
    sr_pool *pool;
    sr_worker worker;
    pthread_t tid;
} sr_thread_arg;

/* The writer's next row is ready, and so is the last of its batch (the
 * first row goes alone, so it leaves at once), or the render stopped. */
static int sr_writer_may_go(const sr_pool *p)
{
    int total = p->y1 - p->y0, last = p->written == 0 ? 0 : p->written + p->batch - 1;
    if (p->status != SR_OK)
        return 1;
    if (last > total - 1)
        last = total - 1;
    return p->ready[p->written % p->ring] == p->written && p->ready[last % p->ring] == last;
}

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
        while (!p->stop && p->next_index < p->y1 - p->y0 && p->next_index >= p->written + p->ring) {
            p->workers_wait++;
            pthread_cond_wait(&p->room_cv, &p->mu);
            p->workers_wait--;
        }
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
        if (p->writer_waits && sr_writer_may_go(p))
            pthread_cond_signal(&p->rows_cv);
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
    void *ta_mem = NULL;
    size_t stride = (sizeof(sr_thread_arg) + SR_CACHE_LINE - 1) / SR_CACHE_LINE * SR_CACHE_LINE;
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
    p.batch = p.ring / 4 < SR_WRITE_BATCH ? p.ring / 4 : SR_WRITE_BATCH;
    p.rows = malloc((size_t)p.ring * (size_t)p.width * 3u);
    p.ready = malloc(sizeof(int) * (size_t)p.ring);
    /* each thread's sr_worker in lines of its own: no false sharing */
    if (posix_memalign(&ta_mem, SR_CACHE_LINE, stride * (size_t)threads) != 0)
        ta_mem = NULL;
    if (!p.rows || !p.ready || !ta_mem) {
        free(p.rows);
        free(p.ready);
        free(ta_mem);
        return SR_ERR_NOMEM;
    }
    memset(ta_mem, 0, stride * (size_t)threads);
#define SR_TA(i) ((sr_thread_arg *)(void *)((char *)ta_mem + (size_t)(i) * stride))
    for (i = 0; i < p.ring; i++)
        p.ready[i] = -1;
    p.next_index = 0;
    p.status = SR_OK;
    pthread_mutex_init(&p.mu, NULL);
    pthread_cond_init(&p.rows_cv, NULL);
    pthread_cond_init(&p.room_cv, NULL);
    /* the selected core checks this program's sr_worker before any thread runs */
    for (i = 0; i < threads; i++) {
        if (core->worker_init(&SR_TA(i)->worker, sizeof SR_TA(i)->worker, SR_WORKER_LAYOUT) != SR_OK)
            p.status = SR_ERR_ARG;
        SR_TA(i)->worker.slot = (uint32_t)i;   /* its own area of the block (cfg.workers >= threads) */
    }
    for (i = 0; i < threads && p.status == SR_OK; i++) {
        SR_TA(i)->pool = &p;
        if (pthread_create(&SR_TA(i)->tid, NULL, sr_worker_main, SR_TA(i)) != 0)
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
                if (!sr_writer_may_go(&p)) {
                    p.writer_waits = 1;
                    pthread_cond_wait(&p.rows_cv, &p.mu);
                    p.writer_waits = 0;
                }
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
            if (p.workers_wait)
                pthread_cond_broadcast(&p.room_cv);
        }
        p.stop = 1;
        pthread_cond_broadcast(&p.room_cv);
        pthread_mutex_unlock(&p.mu);
    }
    for (i = 0; i < started; i++) {
        pthread_join(SR_TA(i)->tid, NULL);
        sr_add_stats(stats, &SR_TA(i)->worker.stats);
    }
#undef SR_TA
    pthread_mutex_destroy(&p.mu);
    pthread_cond_destroy(&p.rows_cv);
    pthread_cond_destroy(&p.room_cv);
    free(p.rows);
    free(p.ready);
    free(ta_mem);
    return p.status;
}
