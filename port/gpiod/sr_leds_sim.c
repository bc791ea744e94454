/* sr_leds_sim.c - LEDs without hardware: log each change as "busy=1". */
#include "sr_leds_spec.h"
#include "sr_leds.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct sr_leds_sim {
    FILE *log;
    int own;          /* fclose at the end (not stderr) */
} sr_leds_sim;

static int sr_sim_set(void *impl, int role, int value)
{
    sr_leds_sim *sim = impl;

    fprintf(sim->log, "%s=%d\n", sr_leds_role_name(role), value);
    fflush(sim->log);   /* one line per change, visible at once to a reader */
    return 0;
}

static void sr_sim_close(void *impl)
{
    sr_leds_sim *sim = impl;

    if (sim->own)
        fclose(sim->log);
    free(sim);
}

static const sr_leds_backend sr_sim_backend = { sr_sim_set, sr_sim_close };

int sr_leds_sim_open(const sr_leds_spec *spec, const sr_leds_backend **be,
                     void **impl, char *err, size_t errlen)
{
    sr_leds_sim *sim = calloc(1, sizeof *sim);

    if (sim == NULL) {
        sr_errf(err, errlen, "LEDs off: out of memory");
        return SR_LEDS_WARN;
    }
    if (spec->path[0] == '\0') {
        sim->log = stderr;
    } else {
        sim->log = fopen(spec->path, "w");
        if (sim->log == NULL) {
            sr_errf(err, errlen, "LEDs off: cannot write the LED log %s: %s",
                    spec->path, strerror(errno));
            free(sim);
            return SR_LEDS_WARN;
        }
        sim->own = 1;
    }
    *be = &sr_sim_backend;
    *impl = sim;
    return 0;
}
