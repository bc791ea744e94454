/* sr_errf.h - the ports' one way to fill a caller's error buffer.
 *
 * Port functions that can fail take (char *err, size_t errlen) and write one
 * line into it; this is the formatter they all use (linux-fb, gpiod, ...).
 */
#ifndef SR_ERRF_H
#define SR_ERRF_H

#include <stddef.h>

/* vsnprintf into err (truncated to errlen - 1 bytes, always terminated).
 * err NULL or errlen 0: nothing is written. */
void sr_errf(char *err, size_t errlen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
