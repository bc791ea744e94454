/* sr_leds.c - what the LEDs show during a render, whatever drives them. */
#include "sr_leds.h"
#include "sr_leds_spec.h"

#include <stdlib.h>

struct sr_leds {
    const sr_leds_backend *be;
    void *impl;
    int wired[SR_LED_COUNT];   /* the role has an LED */
    int value[SR_LED_COUNT];   /* what it shows now; all 0 after open */
    int every;
    int running;               /* between begin and end: heartbeat allowed */
};

int sr_leds_open(sr_leds **out, const char *spec, char *err, size_t errlen)
{
    sr_leds_spec s;
    sr_leds *leds;
    int rc, r;

    if (out == NULL)
        return SR_LEDS_BADSPEC;
    *out = NULL;
    rc = sr_leds_spec_parse(spec, &s, err, errlen);
    if (rc != 0)
        return rc;
    leds = calloc(1, sizeof *leds);
    if (leds == NULL) {
        sr_errf(err, errlen, "LEDs off: out of memory");
        return SR_LEDS_WARN;
    }
    if (s.kind == SR_LEDS_KIND_SIM)
        rc = sr_leds_sim_open(&s, &leds->be, &leds->impl, err, errlen);
    else
        rc = sr_leds_gpio_open(&s, &leds->be, &leds->impl, err, errlen);
    if (rc != 0) {
        free(leds);
        return SR_LEDS_WARN;
    }
    for (r = 0; r < SR_LED_COUNT; r++)
        leds->wired[r] = (s.kind == SR_LEDS_KIND_SIM) || s.line[r].used;
    leds->every = s.every;
    *out = leds;
    return SR_LEDS_OK;
}

/* Drive one LED, only if it changes. A failing write is ignored: the LEDs
 * are a courtesy and never stop a render. */
static void sr_leds_set(sr_leds *leds, int role, int value)
{
    value = value != 0;
    if (!leds->wired[role] || leds->value[role] == value)
        return;
    if (leds->be->set(leds->impl, role, value) == 0)
        leds->value[role] = value;
}

void sr_leds_begin(sr_leds *leds)
{
    if (leds == NULL)
        return;
    sr_leds_set(leds, SR_LED_DONE, 0);
    sr_leds_set(leds, SR_LED_ERROR, 0);
    sr_leds_set(leds, SR_LED_BUSY, 1);
    leds->running = 1;
}

void sr_leds_line(sr_leds *leds, int lines_done)
{
    if (leds == NULL || !leds->running || lines_done < 0)
        return;
    /* a function of the count, not of the number of calls: a sink that
     * reports bands, or skips, still blinks in step with the rows */
    sr_leds_set(leds, SR_LED_BUSY, (lines_done / leds->every) % 2 == 0);
}

void sr_leds_end(sr_leds *leds, int ok)
{
    if (leds == NULL)
        return;
    leds->running = 0;
    sr_leds_set(leds, SR_LED_BUSY, 0);
    sr_leds_set(leds, ok ? SR_LED_DONE : SR_LED_ERROR, 1);
}

void sr_leds_close(sr_leds *leds)
{
    if (leds == NULL)
        return;
    leds->be->close(leds->impl);
    free(leds);
}
