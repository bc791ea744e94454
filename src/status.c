/* status.c - the message table behind sr_strerror(). */
#include "scanray/sr_status.h"

static const char *const sr_status_text[SR_STATUS_COUNT] = {
    "ok",
    "bad argument",
    "memory block too small",
    "syntax error",
    "unsupported feature",
    "value out of range",
    "compile-time limit reached",
    "incomplete scene",
    "aborted by the sink",
    "input/output error",
    "malformed compiled scene",
};

const char *sr_strerror(sr_status status)
{
    if ((unsigned)status >= (unsigned)SR_STATUS_COUNT)
        return "unknown status";
    return sr_status_text[status];
}
