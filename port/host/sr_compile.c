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

/* The switches of sr_config.h, each with its SR_FEATURE_* bit (scanray.h) */
static const struct { const char *name; unsigned bit; } sr_feature_names[] = {
    { "SR_ENABLE_AREA_LIGHTS", SR_FEATURE_AREA_LIGHTS }, { "SR_ENABLE_DOF", SR_FEATURE_DOF },
    { "SR_ENABLE_REFLECTION", SR_FEATURE_REFLECTION }, { "SR_ENABLE_SHAPES", SR_FEATURE_SHAPES },
    { "SR_ENABLE_TRIANGLES", SR_FEATURE_TRIANGLES }, { "SR_ENABLE_TRANSFORMS", SR_FEATURE_TRANSFORMS },
    { "SR_ENABLE_PATTERNS", SR_FEATURE_PATTERNS }, { "SR_ENABLE_BVH", SR_FEATURE_BVH },
};

/* Switches of features a compiled scene never holds (the noise patterns,
 * transparency and fog are refused by --compile; CSG and declared objects
 * are resolved into plain objects by the parse) */
static const char *const sr_never_compiled[] = { "SR_ENABLE_NOISE", "SR_ENABLE_TRANSPARENCY", "SR_ENABLE_FOG",
                                                 "SR_ENABLE_CSG", "SR_ENABLE_OBJECTS" };

/* The features the compiled scene calls for: the blob loaded by the core
 * that wrote its last section, as a firmware will load it. */
static sr_status sr_blob_features(const sr_core *core, const sr_config *cfg, const unsigned char *blob,
                                  size_t blob_len, const char *file, unsigned *features, sr_error *err)
{
    sr_context *ctx;
    void *block;
    size_t size;
    sr_plan plan;
    sr_status st = sr_create_in_block(core, &ctx, &block, 0, cfg, (const char *)blob, blob_len, file, err,
                                      &size);
    if (st != SR_OK)
        return st;
    core->get_plan(ctx, &plan);
    *features = plan.features;
    free(block);
    return SR_OK;
}

/* --features: a header of #define SR_ENABLE_* for a core that loads only
 * this compiled scene; each #ifndef, so a -D on the compiler line wins */
static void sr_write_features(sr_output *out, const char *scene, unsigned features)
{
    char name[64], line[512];
    size_t i;
    sr_blob_name(scene, name, sizeof name);
    snprintf(line, sizeof line,
             "/* %s's features, by scanray %s --compile --features: the switches (sr_config.h)\n"
             " * of a core that loads only this compiled scene. Give it to every core file before\n"
             " * sr_config.h (-include); a blob that needs a switch this sets to 0 is refused. */\n",
             name, SR_VERSION_STRING);
    sr_output_write(out, line, strlen(line));
    snprintf(line, sizeof line, "#ifndef SR_FEATURES_%s\n#define SR_FEATURES_%s\n", name, name);
    sr_output_write(out, line, strlen(line));
    snprintf(line, sizeof line, "#ifndef SR_ENABLE_PARSER\n#define SR_ENABLE_PARSER 0\n#endif\n");
    sr_output_write(out, line, strlen(line));
    for (i = 0; i < sizeof sr_feature_names / sizeof sr_feature_names[0]; i++) {
        snprintf(line, sizeof line, "#ifndef %s\n#define %s %d\n#endif\n", sr_feature_names[i].name,
                 sr_feature_names[i].name, (features & sr_feature_names[i].bit) != 0);
        sr_output_write(out, line, strlen(line));
    }
    /* what the blob cannot hold (--compile refuses it): never needed */
    for (i = 0; i < sizeof sr_never_compiled / sizeof sr_never_compiled[0]; i++) {
        snprintf(line, sizeof line, "#ifndef %s\n#define %s 0\n#endif\n", sr_never_compiled[i],
                 sr_never_compiled[i]);
        sr_output_write(out, line, strlen(line));
    }
    sr_output_write(out, "#endif\n", 7);
}

int sr_compile_scene(const sr_options *opt, sr_output *out, const char *text, size_t len)
{
    sr_output fout;
    unsigned features = 0;
    int last_math = 0;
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
        last_math = m;
    }
    memset(&fout, 0, sizeof fout);
    fout.fd = -1;
    if (opt->features_out) {
        sr_error err;
        sr_status st = sr_blob_features(sr_core_select(last_math), &cfg, blob, blob_len, opt->scene, &features,
                                        &err);
        if (st != SR_OK) {
            fprintf(stderr, "scanray: %s: the compiled scene does not load: %s\n", opt->scene,
                    err.msg[0] ? err.msg : sr_strerror(st));
            free(blob);
            return SR_EXIT_RENDER;
        }
        if ((rc = sr_output_plan(&fout, opt->features_out, opt->force, msg, sizeof msg)) != 0 ||
            (rc = sr_output_open(&fout, msg, sizeof msg)) != 0) {
            fprintf(stderr, "scanray: %s\n", msg);
            sr_output_close(&fout, 0, msg, sizeof msg);
            free(blob);
            return rc;
        }
        sr_write_features(&fout, opt->scene, features);
    }
    maths = !opt->math_given ? "float and fixed-point sections" : opt->fixed ? "fixed-point section"
                                                                               : "float section";
    header = opt->compile_format == SR_COMPILE_HEADER ||
             (opt->compile_format == SR_COMPILE_AUTO && sr_is_header_name(opt->output));
    if ((rc = sr_output_open(out, msg, sizeof msg)) != 0) {
        fprintf(stderr, "scanray: %s\n", msg);
        if (opt->features_out)
            sr_output_close(&fout, 0, msg, sizeof msg);
        free(blob);
        return rc;
    }
    if (header)
        sr_write_header(out, opt->scene, blob, blob_len, maths);
    else
        sr_output_write(out, blob, blob_len);
    free(blob);
    if (opt->features_out && sr_output_close(&fout, 1, msg, sizeof msg) != 0) {
        fprintf(stderr, "scanray: %s\n", msg);
        sr_output_close(out, 0, msg, sizeof msg);
        return SR_EXIT_RENDER;
    }
    if (sr_output_close(out, 1, msg, sizeof msg) != 0) {
        fprintf(stderr, "scanray: %s\n", msg);
        return SR_EXIT_RENDER;
    }
    return SR_EXIT_OK;
}
