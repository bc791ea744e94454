/* warn.h - warnings from anywhere in sr_create() to the caller's callback
 * (sr_config.warn). The core cannot print: a warning is an sr_error with
 * status SR_OK, handed to the callback at once, and then forgotten. */
#ifndef SR_WARN_H
#define SR_WARN_H

#include "scanray/scanray.h"

/* Warn at line:col of the scene (0, 0: the file as a whole). fmt is a small
 * printf subset: %s (a NUL-terminated string), %d (an int), %c, %%. The
 * message is cut to fit sr_error.msg. Does nothing without a callback. */
void sr_warn(const sr_context *ctx, int line, int col, const char *fmt, ...);
#if !SR_ENABLE_MESSAGES
/* The words compiled out (sr_config.h): "warning" at the same line:col.
 * sr_warn_args is never defined: under sizeof the arguments count as used
 * and are never evaluated. */
int sr_warn_args(const char *fmt, ...);
#define sr_warn(ctx, line, col, ...) ((void)sizeof sr_warn_args(__VA_ARGS__), (sr_warn)(ctx, line, col, 0))
#endif

#endif
