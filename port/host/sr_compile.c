/* sr_compile.c - scanray --compile: a scene's text as a compiled blob, in
 * binary (.srb) or as a C header for firmware (.h).
 *
 * Both cores compile the text in turn (unless --math names one), each
 * adding its section, so one blob serves both maths with the pixels of
 * the text. The core's block grows as for a render (sr_block.c's rule):
 * from 1 MiB + 4 x the scene, doubled on SR_ERR_NOMEM, up to 16 MiB + 64 x.
 */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "sr_cli.h"

#define SR_COMPILE_START (1u << 20)
#define SR_COMPILE_CAP (16u << 20)

/* One core's compile; *blob (malloc'd, *blob_len bytes) replaces *blob. */
static sr_status sr_compile_one(const sr_core *core, const sr_config *cfg, const char *text, size_t len,
                                const char *file, unsigned char **blob, size_t *blob_len, sr_error *err)
{
    size_t cap = len > (SIZE_MAX - SR_COMPILE_CAP) / 64u ? SIZE_MAX : SR_COMPILE_CAP + 64u * len;
    size_t size = len > (SIZE_MAX - SR_COMPILE_START) / 4u ? SIZE_MAX : SR_COMPILE_START + 4u * len;
    sr_status st;
    for (;;) {
        const unsigned char *out = NULL;
        size_t out_len = 0;
        void *block;
        if (size > cap)
            size = cap;
        if (!(block = malloc(size))) {
            memset(err, 0, sizeof *err);
            snprintf(err->msg, sizeof err->msg, "cannot allocate a %zu-byte memory block", size);
            return SR_ERR_NOMEM;
        }
        st = core->compile(block, size, cfg, text, len, file, *blob, *blob_len, &out, &out_len, err);
        if (st == SR_OK) {
            unsigned char *copy = malloc(out_len);
            if (copy)
                memcpy(copy, out, out_len);
            free(block);
            if (!copy) {
                memset(err, 0, sizeof *err);
                snprintf(err->msg, sizeof err->msg, "out of memory for the compiled scene");
                return SR_ERR_NOMEM;
            }
            free(*blob);
            *blob = copy;
            *blob_len = out_len;
            return SR_OK;
        }
        free(block);
        if (st != SR_ERR_NOMEM || size == cap)
            return st;
        size = size > cap / 2 ? cap : size * 2;
    }
}

/* A C identifier from the scene's file name: soft_2x2.pov -> soft_2x2 */
static void sr_blob_name(const char *scene, char *name, size_t cap)
{
    const char *base = strrchr(scene, '/');
    size_t n = 0;
    base = base ? base + 1 : scene;
    if (!strcmp(scene, "-") || !*base)
        base = "scene";
    if (isdigit((unsigned char)*base))
        name[n++] = '_';
    for (; *base && *base != '.' && n + 1 < cap; base++)
        name[n++] = isalnum((unsigned char)*base) ? *base : '_';
    name[n] = '\0';
}

static int sr_is_header_name(const char *path)
{
    size_t n = path ? strlen(path) : 0;
    return n > 2 && !strcmp(path + n - 2, ".h");
}

/* the blob as a C header: the array and its length */
static int sr_write_header(sr_output *out, const char *scene, const unsigned char *blob, size_t len,
                           const char *maths)
{
    char name[64], line[192], shown[64];
    size_t i;
    int n;
    size_t k;
    sr_blob_name(scene, name, sizeof name);
    /* the file name in a comment: no '*' (no "*" "/" ending it early), printable */
    snprintf(shown, sizeof shown, "%s", strcmp(scene, "-") ? scene : "standard input");
    for (k = 0; shown[k]; k++)
        if (shown[k] == '*' || !isprint((unsigned char)shown[k]))
            shown[k] = '_';
    n = snprintf(line, sizeof line, "/* %s compiled by scanray %s --compile: %s */\n",
                 shown, SR_VERSION_STRING, maths);
    sr_output_write(out, line, strlen(line));
    n = snprintf(line, sizeof line,
                 "/* sr_create_from_blob(&ctx, block, size, &cfg, %s_blob, %s_blob_len, \"%s\", &err) */\n",
                 name, name, name);
    sr_output_write(out, line, (size_t)n < sizeof line ? (size_t)n : strlen(line));
    n = snprintf(line, sizeof line, "#ifndef SR_BLOB_%s\n#define SR_BLOB_%s\n", name, name);
    sr_output_write(out, line, strlen(line));
    n = snprintf(line, sizeof line, "static const unsigned char %s_blob[%zu] = {", name, len);
    sr_output_write(out, line, strlen(line));
    for (i = 0; i < len; i++) {
        n = snprintf(line, sizeof line, "%s0x%02x,", i % 12 ? " " : "\n    ", blob[i]);
        sr_output_write(out, line, (size_t)n);
    }
    n = snprintf(line, sizeof line, "\n};\nstatic const unsigned long %s_blob_len = %zuu;\n#endif\n", name, len);
    sr_output_write(out, line, strlen(line));
    return 0;
}

int sr_compile_scene(const sr_options *opt, sr_output *out, const char *text, size_t len)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    unsigned char *blob = NULL;
    size_t blob_len = 0;
    char msg[512];
    int m, header, rc;
    const char *maths;
    cfg.width = opt->width;
    cfg.height = opt->height;
    cfg.gamma_milli = opt->gamma_milli;
    cfg.clock = opt->clock;
    /* float first, then fixed (or the one --math names) */
    for (m = 0; m < 2; m++) {
        sr_error err;
        sr_status st;
        if (opt->math_given && m != opt->fixed)
            continue;
        st = sr_compile_one(sr_core_select(m), &cfg, text, len, opt->scene, &blob, &blob_len, &err);
        if (st != SR_OK) {
            /* the float compile fails where the text does, with its message;
             * the fixed one after float succeeded: say that float alone works */
            const char *hint = m == 1 && !opt->math_given
                ? " (compiling for fixed point; --math float compiles the float section alone)" : "";
            if (err.line > 0)
                fprintf(stderr, "scanray: %s:%d:%d: %s%s\n", opt->scene, err.line, err.col, err.msg, hint);
            else
                fprintf(stderr, "scanray: %s: %s%s\n", opt->scene, err.msg[0] ? err.msg : sr_strerror(st), hint);
            free(blob);
            return st == SR_ERR_NOMEM ? SR_EXIT_RENDER : SR_EXIT_USAGE;
        }
    }
    maths = !opt->math_given ? "float and fixed-point sections" : opt->fixed ? "fixed-point section"
                                                                               : "float section";
    header = opt->compile_format == SR_COMPILE_HEADER ||
             (opt->compile_format == SR_COMPILE_AUTO && sr_is_header_name(opt->output));
    if ((rc = sr_output_open(out, msg, sizeof msg)) != 0) {
        fprintf(stderr, "scanray: %s\n", msg);
        free(blob);
        return rc;
    }
    if (header)
        sr_write_header(out, opt->scene, blob, blob_len, maths);
    else
        sr_output_write(out, blob, blob_len);
    free(blob);
    if (sr_output_close(out, 1, msg, sizeof msg) != 0) {
        fprintf(stderr, "scanray: %s\n", msg);
        return SR_EXIT_RENDER;
    }
    return SR_EXIT_OK;
}
