/* sr_errf.c - format a port's error message into the caller's buffer. */
#include "sr_errf.h"

#include <stdarg.h>
#include <stdio.h>

void sr_errf(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;

    if (err == NULL || errlen == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}
