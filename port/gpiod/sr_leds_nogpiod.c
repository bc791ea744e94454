/* sr_leds_nogpiod.c - the GPIO backend when libgpiod was not found at build
 * time: a chip spec warns and the render goes on; "sim" still works. */
#include "sr_leds_spec.h"
#include "sr_leds.h"

int sr_leds_gpio_open(const sr_leds_spec *spec, const sr_leds_backend **be,
                      void **impl, char *err, size_t errlen)
{
    (void)be;
    (void)impl;
    sr_errf(err, errlen, "LEDs off: %s: LED support was not built "
            "(install libgpiod-dev and rebuild)", spec->path);
    return SR_LEDS_WARN;
}
