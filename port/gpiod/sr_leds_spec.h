/* sr_leds_spec.h - the parsed form of an LED spec (see sr_leds.h), and the
 * interface every LED backend (sim, libgpiod v1, v2, none) implements. */
#ifndef SR_LEDS_SPEC_H
#define SR_LEDS_SPEC_H

#include <stddef.h>

#include "sr_errf.h"

/* The three roles, also the index into the arrays below. */
enum { SR_LED_BUSY = 0, SR_LED_DONE = 1, SR_LED_ERROR = 2, SR_LED_COUNT = 3 };

#define SR_LEDS_EVERY_DEFAULT 16     /* heartbeat period in lines */
#define SR_LEDS_EVERY_MAX 1000000
#define SR_LEDS_NAME_MAX 32          /* a GPIO line name: 31 chars + NUL (uAPI limit) */
#define SR_LEDS_PATH_MAX 256
#define SR_LEDS_OFFSET_MAX 65535     /* largest line offset accepted */
#define SR_LEDS_CONSUMER "scanray"   /* shown by gpioinfo while we hold a line */

typedef enum sr_leds_kind { SR_LEDS_KIND_SIM = 0, SR_LEDS_KIND_CHIP } sr_leds_kind;

typedef struct sr_leds_pin {
    int used;                        /* 0: this role has no LED */
    int offset;                      /* >= 0: by offset; -1: by name */
    char name[SR_LEDS_NAME_MAX];     /* the name, or the offset as text */
} sr_leds_pin;

typedef struct sr_leds_spec {
    sr_leds_kind kind;
    char path[SR_LEDS_PATH_MAX];     /* chip: /dev/... path; sim: log file, "" = stderr */
    sr_leds_pin line[SR_LED_COUNT];
    int every;
} sr_leds_spec;

/* Parse spec into *out. Returns 0, or SR_LEDS_BADSPEC (2) with a message
 * naming the spec and the problem in err. */
int sr_leds_spec_parse(const char *spec, sr_leds_spec *out, char *err, size_t errlen);

/* "busy", "done", "error" (or "?"). */
const char *sr_leds_role_name(int role);

/* A backend drives the LEDs of one open sr_leds. */
typedef struct sr_leds_backend {
    int (*set)(void *impl, int role, int value);   /* 0 or -1 */
    void (*close)(void *impl);                     /* release and free impl */
} sr_leds_backend;

/* Backend openers: 0 with *be and *impl set, or SR_LEDS_WARN (1) with err.
 * sr_leds_gpio_open is provided by exactly one of sr_leds_gpiod1.c,
 * sr_leds_gpiod2.c and sr_leds_nogpiod.c, chosen by module.mk. */
int sr_leds_sim_open(const sr_leds_spec *spec, const sr_leds_backend **be,
                     void **impl, char *err, size_t errlen);
int sr_leds_gpio_open(const sr_leds_spec *spec, const sr_leds_backend **be,
                      void **impl, char *err, size_t errlen);


#endif
