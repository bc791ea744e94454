/* sr_progress.c - a one-line progress display on stderr. */
#include <time.h>

#include "sr_cli.h"

double sr_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

void sr_progress_init(sr_progress *p, int enabled, int total)
{
    p->enabled = enabled;
    p->start = sr_now();
    p->last_print = 0;
    p->total = total;
}

void sr_progress_update(sr_progress *p, int done, uint64_t rays)
{
    double now, el, left;
    if (!p->enabled)
        return;
    now = sr_now();
    if (now - p->last_print < 0.1 && done < p->total)
        return;
    p->last_print = now;
    el = now - p->start;
    left = done > 0 ? el * (double)(p->total - done) / (double)done : 0;
    fprintf(stderr, "\rscanray: %d/%d lines  %.2f Mrays/s  %.0f s left   ",
            done, p->total, el > 0 ? (double)rays / el * 1e-6 : 0.0, left);
    fflush(stderr);
}

void sr_progress_finish(sr_progress *p)
{
    if (p->enabled)
        fprintf(stderr, "\rscanray: done in %.2f s%30s\n", sr_now() - p->start, "");
}
