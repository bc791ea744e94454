/* sr_leds_spec.c - parse "CHIP:busy=17,done=27,error=22,every=8" and "sim[:PATH]". */
#include "sr_leds_spec.h"
#include "sr_leds.h"

#include <stdio.h>
#include <string.h>

#define SR_LEDS_SYNTAX "expected CHIP:busy=LINE,done=LINE,error=LINE[,every=N] or sim[:PATH][,every=N]"

static const char *const sr_role_names[SR_LED_COUNT] = { "busy", "done", "error" };

const char *sr_leds_role_name(int role)
{
    return (role >= 0 && role < SR_LED_COUNT) ? sr_role_names[role] : "?";
}

/* Parse n characters of all digits as a number in 1..max (0 allowed when
 * zero_ok). Returns the value or -1. */
static long sr_parse_num(const char *s, size_t n, long max, int zero_ok)
{
    long v = 0;
    size_t i;

    if (n == 0 || n > 9)
        return -1;
    for (i = 0; i < n; i++) {
        if (s[i] < '0' || s[i] > '9')
            return -1;
        v = v * 10 + (s[i] - '0');
    }
    if (v > max || (v == 0 && !zero_ok))
        return -1;
    return v;
}

static int sr_is_digits(const char *s, size_t n)
{
    size_t i;

    for (i = 0; i < n; i++)
        if (s[i] < '0' || s[i] > '9')
            return 0;
    return n > 0;
}

static int sr_bad(const char *spec, char *err, size_t errlen, const char *what)
{
    sr_errf(err, errlen, "bad LED spec '%s': %s (%s)", spec, what, SR_LEDS_SYNTAX);
    return SR_LEDS_BADSPEC;
}

/* "every=N", at most once */
static int sr_parse_every(const char *spec, const char *val, size_t n,
                          sr_leds_spec *out, char *err, size_t errlen, int *seen)
{
    long v = sr_parse_num(val, n, SR_LEDS_EVERY_MAX, 0);
    char msg[64];

    if (*seen)
        return sr_bad(spec, err, errlen, "every is given twice");
    *seen = 1;
    if (v < 0) {
        snprintf(msg, sizeof msg, "every needs a number of lines in 1..%d",
                 SR_LEDS_EVERY_MAX);
        return sr_bad(spec, err, errlen, msg);
    }
    out->every = (int)v;
    return 0;
}

/* "ROLE=LINE" for role r. */
static int sr_parse_line(const char *spec, int r, const char *val, size_t n,
                         sr_leds_spec *out, char *err, size_t errlen)
{
    sr_leds_pin *l = &out->line[r];
    char msg[96];

    if (l->used) {
        snprintf(msg, sizeof msg, "%s is given twice", sr_leds_role_name(r));
        return sr_bad(spec, err, errlen, msg);
    }
    if (n == 0 || n >= SR_LEDS_NAME_MAX) {
        snprintf(msg, sizeof msg, "%s needs a line offset or a name of 1..%d characters",
                 sr_leds_role_name(r), SR_LEDS_NAME_MAX - 1);
        return sr_bad(spec, err, errlen, msg);
    }
    memcpy(l->name, val, n);
    l->name[n] = '\0';
    l->used = 1;
    l->offset = -1;
    if (sr_is_digits(val, n)) {     /* all digits: an offset, never a name */
        long v = sr_parse_num(val, n, SR_LEDS_OFFSET_MAX, 1);
        if (v < 0) {
            snprintf(msg, sizeof msg, "%s: line offset %s is out of range 0..%d",
                     sr_leds_role_name(r), l->name, SR_LEDS_OFFSET_MAX);
            return sr_bad(spec, err, errlen, msg);
        }
        l->offset = (int)v;
    }
    return 0;
}

/* One "key=value" item of n characters; roles only when allow_roles. */
static int sr_parse_item(const char *spec, const char *item, size_t n, int allow_roles,
                         sr_leds_spec *out, char *err, size_t errlen, int *every_seen)
{
    const char *eq = memchr(item, '=', n);
    size_t klen;
    char msg[96];
    int r;

    if (eq == NULL) {
        snprintf(msg, sizeof msg, "item '%.*s' is not KEY=VALUE", (int)(n > 40 ? 40 : n), item);
        return sr_bad(spec, err, errlen, msg);
    }
    klen = (size_t)(eq - item);
    if (klen == 5 && memcmp(item, "every", 5) == 0)
        return sr_parse_every(spec, eq + 1, n - klen - 1, out, err, errlen, every_seen);
    for (r = 0; allow_roles && r < SR_LED_COUNT; r++)
        if (klen == strlen(sr_role_names[r]) && memcmp(item, sr_role_names[r], klen) == 0)
            return sr_parse_line(spec, r, eq + 1, n - klen - 1, out, err, errlen);
    snprintf(msg, sizeof msg, "unknown key '%.*s'", (int)(klen > 40 ? 40 : klen), item);
    return sr_bad(spec, err, errlen, msg);
}

/* Comma-separated items of s[0..n). */
static int sr_parse_items(const char *spec, const char *s, size_t n, int allow_roles,
                          sr_leds_spec *out, char *err, size_t errlen)
{
    int every_seen = 0;

    while (n > 0) {
        const char *comma = memchr(s, ',', n);
        size_t len = comma ? (size_t)(comma - s) : n;
        int rc = sr_parse_item(spec, s, len, allow_roles, out, err, errlen, &every_seen);
        if (rc != 0)
            return rc;
        if (comma == NULL)
            break;
        if (len + 1 == n)
            return sr_bad(spec, err, errlen, "trailing comma");
        s += len + 1;
        n -= len + 1;
    }
    return 0;
}

/* sim, sim:PATH, sim,every=N, sim:PATH,every=N: the options are trailing
 * ",every=N" items, so a path may hold commas but not ",every=". */
static int sr_parse_sim(const char *spec, const char *rest, sr_leds_spec *out,
                        char *err, size_t errlen)
{
    const char *opts = strstr(rest, ",every=");
    size_t plen;

    out->kind = SR_LEDS_KIND_SIM;
    if (rest[0] == ',')
        opts = rest;
    plen = opts ? (size_t)(opts - rest) : strlen(rest);
    if (rest[0] == ':') {
        rest++;
        plen--;
        if (plen == 0)
            return sr_bad(spec, err, errlen, "sim: needs a file after the colon");
        if (plen >= sizeof out->path)
            return sr_bad(spec, err, errlen, "sim log path too long");
        memcpy(out->path, rest, plen);
        out->path[plen] = '\0';
    }
    if (opts)
        return sr_parse_items(spec, opts + 1, strlen(opts + 1), 0, out, err, errlen);
    return 0;
}

/* CHIP:items */
static int sr_parse_chip(const char *spec, sr_leds_spec *out, char *err, size_t errlen)
{
    const char *colon = strchr(spec, ':');
    size_t clen;
    int rc, a, b;

    out->kind = SR_LEDS_KIND_CHIP;
    if (colon == NULL)
        return sr_bad(spec, err, errlen, "no ':' after the chip");
    clen = (size_t)(colon - spec);
    if (clen == 0)
        return sr_bad(spec, err, errlen, "no chip before ':'");
    if (spec[0] == '/') {
        if (clen >= sizeof out->path)
            return sr_bad(spec, err, errlen, "chip path too long");
        memcpy(out->path, spec, clen);
        out->path[clen] = '\0';
    } else {
        if (memchr(spec, '/', clen) != NULL)
            return sr_bad(spec, err, errlen, "a chip is a name (gpiochip0) or an absolute path");
        if (clen + 5 >= sizeof out->path)
            return sr_bad(spec, err, errlen, "chip name too long");
        memcpy(out->path, "/dev/", 5);
        memcpy(out->path + 5, spec, clen);
        out->path[clen + 5] = '\0';
    }
    rc = sr_parse_items(spec, colon + 1, strlen(colon + 1), 1, out, err, errlen);
    if (rc != 0)
        return rc;
    if (!out->line[SR_LED_BUSY].used && !out->line[SR_LED_DONE].used &&
        !out->line[SR_LED_ERROR].used)
        return sr_bad(spec, err, errlen, "no LED given");
    /* one line cannot be two LEDs (an offset and a name may still meet:
     * that is found when the line is requested) */
    for (a = 0; a < SR_LED_COUNT; a++)
        for (b = a + 1; b < SR_LED_COUNT; b++)
            if (out->line[a].used && out->line[b].used &&
                strcmp(out->line[a].name, out->line[b].name) == 0) {
                char msg[96];
                snprintf(msg, sizeof msg, "%s and %s are both line %s",
                         sr_leds_role_name(a), sr_leds_role_name(b), out->line[a].name);
                return sr_bad(spec, err, errlen, msg);
            }
    return 0;
}

int sr_leds_spec_parse(const char *spec, sr_leds_spec *out, char *err, size_t errlen)
{
    if (out == NULL)
        return SR_LEDS_BADSPEC;
    memset(out, 0, sizeof *out);
    out->every = SR_LEDS_EVERY_DEFAULT;
    if (spec == NULL || spec[0] == '\0')
        return sr_bad("", err, errlen, "empty");
    if (strncmp(spec, "sim", 3) == 0 &&
        (spec[3] == '\0' || spec[3] == ':' || spec[3] == ','))
        return sr_parse_sim(spec, spec + 3, out, err, errlen);
    return sr_parse_chip(spec, out, err, errlen);
}
