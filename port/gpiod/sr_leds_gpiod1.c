/* sr_leds_gpiod1.c - LEDs on GPIO lines through libgpiod 1.x (Debian 12's
 * libgpiod-dev 1.6): one output request per line, held until close. */
#define _DEFAULT_SOURCE 1

#include "sr_leds_spec.h"
#include "sr_leds.h"

#include <errno.h>
#include <gpiod.h>
#include <stdlib.h>
#include <string.h>

typedef struct sr_gpiod1 {
    struct gpiod_chip *chip;
    struct gpiod_line *line[SR_LED_COUNT];   /* requested lines, NULL if unused */
} sr_gpiod1;

static int sr_gpiod1_set(void *impl, int role, int value)
{
    sr_gpiod1 *g = impl;

    return gpiod_line_set_value(g->line[role], value) == 0 ? 0 : -1;
}

static void sr_gpiod1_close(void *impl)
{
    sr_gpiod1 *g = impl;
    int r;

    for (r = 0; r < SR_LED_COUNT; r++)
        if (g->line[r] != NULL)
            gpiod_line_release(g->line[r]);
    gpiod_chip_close(g->chip);
    free(g);
}

static const sr_leds_backend sr_gpiod1_backend = { sr_gpiod1_set, sr_gpiod1_close };

/* Find and request the line of one role. 0, or SR_LEDS_WARN with err. */
static int sr_gpiod1_take(sr_gpiod1 *g, const sr_leds_spec *spec, int r,
                          char *err, size_t errlen)
{
    const sr_leds_pin *want = &spec->line[r];
    const char *role = sr_leds_role_name(r);
    struct gpiod_line *line;
    int q;

    if (want->offset >= 0) {
        line = gpiod_chip_get_line(g->chip, (unsigned)want->offset);
        if (line == NULL) {
            sr_errf(err, errlen, "LEDs off: %s LED: %s has no line %d "
                    "(it has %u lines)", role, spec->path, want->offset,
                    gpiod_chip_num_lines(g->chip));
            return SR_LEDS_WARN;
        }
    } else {
        line = gpiod_chip_find_line(g->chip, want->name);
        if (line == NULL) {
            sr_errf(err, errlen, "LEDs off: %s LED: no line named '%s' on %s",
                    role, want->name, spec->path);
            return SR_LEDS_WARN;
        }
    }
    for (q = 0; q < r; q++)       /* a name and an offset can meet on one line */
        if (g->line[q] == line) {
            sr_errf(err, errlen, "LEDs off: %s and %s LEDs are both line %u of %s",
                    sr_leds_role_name(q), role, gpiod_line_offset(line), spec->path);
            return SR_LEDS_WARN;
        }
    if (gpiod_line_is_used(line)) {
        const char *who = gpiod_line_consumer(line);
        sr_errf(err, errlen, "LEDs off: %s LED: line %s of %s is in use by '%s'",
                role, want->name, spec->path, who ? who : "the kernel");
        return SR_LEDS_WARN;
    }
    if (gpiod_line_request_output(line, SR_LEDS_CONSUMER, 0) != 0) {
        sr_errf(err, errlen, "LEDs off: %s LED: cannot request line %s of %s: %s",
                role, want->name, spec->path, strerror(errno));
        return SR_LEDS_WARN;
    }
    g->line[r] = line;
    return 0;
}

int sr_leds_gpio_open(const sr_leds_spec *spec, const sr_leds_backend **be,
                      void **impl, char *err, size_t errlen)
{
    sr_gpiod1 *g = calloc(1, sizeof *g);
    int r;

    if (g == NULL) {
        sr_errf(err, errlen, "LEDs off: out of memory");
        return SR_LEDS_WARN;
    }
    g->chip = gpiod_chip_open(spec->path);
    if (g->chip == NULL) {
        sr_errf(err, errlen, "LEDs off: cannot open GPIO chip %s: %s",
                spec->path, strerror(errno));
        free(g);
        return SR_LEDS_WARN;
    }
    for (r = 0; r < SR_LED_COUNT; r++) {
        if (spec->line[r].used && sr_gpiod1_take(g, spec, r, err, errlen) != 0) {
            sr_gpiod1_close(g);   /* releases what was taken */
            return SR_LEDS_WARN;
        }
    }
    *be = &sr_gpiod1_backend;
    *impl = g;
    return 0;
}
