/* warn.c - sr_warn: format a warning and hand it to sr_config.warn. */
#include <stdarg.h>

#include "scene.h"
#include "util.h"
#include "warn.h"

void (sr_warn)(const sr_context *ctx, int line, int col, const char *fmt, ...)
{
    sr_error w;
    sr_strbuf sb;
    va_list ap;
    const char *f;
    if (!ctx || !ctx->cfg.warn)
        return;
    w.status = SR_OK;
    w.file = ctx->file;
    w.line = line;
    w.col = col;
    sr_sb_init(&sb, w.msg, sizeof w.msg);
#if !SR_ENABLE_MESSAGES
    (void)ap;
    (void)f;
    (void)fmt;
    sr_sb_puts(&sb, "warning");
    sr_sb_puts(&sb, SR_MESSAGES_OUT);
#else
    va_start(ap, fmt);
    for (f = fmt; *f; f++) {
        if (*f != '%' || !f[1]) {
            sr_sb_putn(&sb, f, 1);
            continue;
        }
        f++;
        if (*f == 's') {
            const char *s = va_arg(ap, const char *);
            sr_sb_puts(&sb, s ? s : "(null)");
        } else if (*f == 'd') {
            sr_sb_putint(&sb, (long)va_arg(ap, int));
        } else if (*f == 'c') {
            char c = (char)va_arg(ap, int);
            sr_sb_putn(&sb, &c, 1);
        } else {             /* %% and anything unknown: the character itself */
            sr_sb_putn(&sb, f, 1);
        }
    }
    va_end(ap);
#endif
    ctx->cfg.warn(ctx->cfg.warn_user, &w);
}
