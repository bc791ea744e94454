/* sr_leds.h - status LEDs for a render: busy (with a heartbeat), done, error.
 *
 *     sr_leds *leds = NULL;
 *     char err[256];
 *     int rc = sr_leds_open(&leds, "gpiochip0:busy=17,done=27,error=22", err, sizeof err);
 *     if (rc == SR_LEDS_BADSPEC) usage_error(err);
 *     else if (rc == SR_LEDS_WARN) warn(err);      // and render anyway: leds is NULL
 *     sr_leds_begin(leds);                         // every call accepts NULL
 *     ... progress: sr_leds_line(leds, lines_done);
 *     sr_leds_end(leds, status == SR_OK);
 *     sr_leds_close(leds);
 *
 * SPEC
 *   CHIP:ROLE=LINE[,ROLE=LINE...][,every=N]
 *       CHIP  a chip name (gpiochip0, opened as /dev/gpiochip0) or a path
 *       ROLE  busy, done or error; each may be omitted, at least one given
 *       LINE  an offset on the chip (all digits) or a line name
 *       every the heartbeat: busy toggles every N rendered lines (default 16)
 *   sim[:PATH][,every=N]
 *       no hardware: each change is logged as one line, "busy=1", "done=1",
 *       "error=1", "busy=0", to PATH (truncated at open) or to stderr.
 *
 * The lines are requested once at open, as outputs driven low, held for the
 * whole run and released at close. Only changes are driven: setting an LED
 * to the value it has does nothing (and logs nothing). Not thread-safe:
 * call from one thread.
 */
#ifndef SR_LEDS_H
#define SR_LEDS_H

#include <stddef.h>

typedef struct sr_leds sr_leds;

/* sr_leds_open's return codes. */
enum {
    SR_LEDS_OK = 0,      /* *out is ready */
    SR_LEDS_WARN = 1,    /* LEDs unavailable (no chip, no such line, line in use,
                            LED support not built, log not writable): err says
                            why, *out is NULL, the render should go on */
    SR_LEDS_BADSPEC = 2  /* the spec does not parse: a usage error; err says why */
};

int sr_leds_open(sr_leds **out, const char *spec, char *err, size_t errlen);

/* Render starts: done and error off, busy on. */
void sr_leds_begin(sr_leds *leds);

/* lines_done rows are finished: busy is on while (lines_done / every) is
 * even, off while odd, so it blinks at a rate that shows progress. */
void sr_leds_line(sr_leds *leds, int lines_done);

/* Render ended: busy off, then done (ok != 0) or error on. */
void sr_leds_end(sr_leds *leds, int ok);

/* Release the lines (they keep their last value on most hardware; the
 * gpio-sim driver resets them to their pull) and free. NULL is ignored. */
void sr_leds_close(sr_leds *leds);

#endif
