/* sr_leds_gpiod2.c - LEDs on GPIO lines through libgpiod 2.x: one request
 * for all the LED lines (outputs, driven low), held until close. */
#define _DEFAULT_SOURCE 1

#include "sr_leds_spec.h"
#include "sr_leds.h"

#include <errno.h>
#include <gpiod.h>
#include <stdlib.h>
#include <string.h>

typedef struct sr_gpiod2 {
    struct gpiod_line_request *req;
    unsigned offset[SR_LED_COUNT];
} sr_gpiod2;

static int sr_gpiod2_set(void *impl, int role, int value)
{
    sr_gpiod2 *g = impl;

    return gpiod_line_request_set_value(g->req, g->offset[role],
                                        value ? GPIOD_LINE_VALUE_ACTIVE
                                              : GPIOD_LINE_VALUE_INACTIVE) == 0 ? 0 : -1;
}

static void sr_gpiod2_close(void *impl)
{
    sr_gpiod2 *g = impl;

    gpiod_line_request_release(g->req);
    free(g);
}

static const sr_leds_backend sr_gpiod2_backend = { sr_gpiod2_set, sr_gpiod2_close };

/* Resolve the offset of one role and check that the line is free. */
static int sr_gpiod2_find(struct gpiod_chip *chip, size_t nlines, const sr_leds_spec *spec,
                          int r, unsigned *offset, char *err, size_t errlen)
{
    const sr_leds_pin *want = &spec->line[r];
    const char *role = sr_leds_role_name(r);
    struct gpiod_line_info *info;
    int off = want->offset;

    if (off < 0) {
        off = gpiod_chip_get_line_offset_from_name(chip, want->name);
        if (off < 0) {
            sr_errf(err, errlen, "LEDs off: %s LED: no line named '%s' on %s",
                    role, want->name, spec->path);
            return SR_LEDS_WARN;
        }
    } else if ((size_t)off >= nlines) {
        sr_errf(err, errlen, "LEDs off: %s LED: %s has no line %d (it has %zu lines)",
                role, spec->path, off, nlines);
        return SR_LEDS_WARN;
    }
    /* a clearer message than the request's EBUSY, naming the holder */
    info = gpiod_chip_get_line_info(chip, (unsigned)off);
    if (info != NULL && gpiod_line_info_is_used(info)) {
        const char *who = gpiod_line_info_get_consumer(info);
        sr_errf(err, errlen, "LEDs off: %s LED: line %s of %s is in use by '%s'",
                role, want->name, spec->path, who ? who : "the kernel");
        gpiod_line_info_free(info);
        return SR_LEDS_WARN;
    }
    gpiod_line_info_free(info);
    *offset = (unsigned)off;
    return 0;
}

/* A name and an offset (or two names) that meet on one line: libgpiod 2
 * would silently request it once, so say so. 1 with err if role r repeats. */
static int sr_gpiod2_duplicate(const sr_leds_spec *spec, const unsigned *offset, int r,
                               char *err, size_t errlen)
{
    int q;

    for (q = 0; q < r; q++)
        if (spec->line[q].used && offset[q] == offset[r]) {
            sr_errf(err, errlen, "LEDs off: %s and %s LEDs are both line %u of %s",
                    sr_leds_role_name(q), sr_leds_role_name(r), offset[r], spec->path);
            return 1;
        }
    return 0;
}

/* Request the n offsets as outputs driven low. NULL with errno on failure. */
static struct gpiod_line_request *sr_gpiod2_request(struct gpiod_chip *chip,
                                                    const unsigned *offsets, size_t n)
{
    struct gpiod_line_settings *ls = gpiod_line_settings_new();
    struct gpiod_line_config *lc = gpiod_line_config_new();
    struct gpiod_request_config *rc = gpiod_request_config_new();
    struct gpiod_line_request *req = NULL;
    int saved;

    if (ls != NULL && lc != NULL && rc != NULL &&
        gpiod_line_settings_set_direction(ls, GPIOD_LINE_DIRECTION_OUTPUT) == 0 &&
        gpiod_line_settings_set_output_value(ls, GPIOD_LINE_VALUE_INACTIVE) == 0 &&
        gpiod_line_config_add_line_settings(lc, offsets, n, ls) == 0) {
        gpiod_request_config_set_consumer(rc, SR_LEDS_CONSUMER);
        req = gpiod_chip_request_lines(chip, rc, lc);
    } else if (errno == 0) {
        errno = ENOMEM;
    }
    saved = errno;
    gpiod_request_config_free(rc);
    gpiod_line_config_free(lc);
    gpiod_line_settings_free(ls);
    errno = saved;
    return req;
}

int sr_leds_gpio_open(const sr_leds_spec *spec, const sr_leds_backend **be,
                      void **impl, char *err, size_t errlen)
{
    struct gpiod_chip_info *ci;
    struct gpiod_chip *chip;
    unsigned offsets[SR_LED_COUNT];
    size_t n = 0, nlines = 0;
    sr_gpiod2 *g;
    int r;

    g = calloc(1, sizeof *g);
    if (g == NULL) {
        sr_errf(err, errlen, "LEDs off: out of memory");
        return SR_LEDS_WARN;
    }
    chip = gpiod_chip_open(spec->path);
    if (chip == NULL) {
        sr_errf(err, errlen, "LEDs off: cannot open GPIO chip %s: %s",
                spec->path, strerror(errno));
        free(g);
        return SR_LEDS_WARN;
    }
    ci = gpiod_chip_get_info(chip);
    if (ci != NULL) {
        nlines = gpiod_chip_info_get_num_lines(ci);
        gpiod_chip_info_free(ci);
    }
    for (r = 0; r < SR_LED_COUNT; r++) {
        if (!spec->line[r].used)
            continue;
        if (sr_gpiod2_find(chip, nlines, spec, r, &g->offset[r], err, errlen) != 0)
            goto fail;
        if (sr_gpiod2_duplicate(spec, g->offset, r, err, errlen))
            goto fail;
        offsets[n++] = g->offset[r];
    }
    g->req = sr_gpiod2_request(chip, offsets, n);
    if (g->req == NULL) {
        sr_errf(err, errlen, "LEDs off: cannot request the LED lines of %s: %s",
                spec->path, strerror(errno));
        goto fail;
    }
    gpiod_chip_close(chip);   /* the request lives on without the chip */
    *be = &sr_gpiod2_backend;
    *impl = g;
    return 0;
fail:
    gpiod_chip_close(chip);
    free(g);
    return SR_LEDS_WARN;
}
