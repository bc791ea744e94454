/* sr_args.c - command-line options of the host CLI. */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "sr_cli.h"
#include "sr_png.h"

static void sr_usage(FILE *f)
{
    fputs("usage: scanray [options] SCENE.pov|SCENE.srb\n"
          "       scanray --compile [--math M] SCENE.pov -o SCENE.srb|SCENE.h\n"
          "Render a POV-Ray 3.7 scene (scanray's subset) scanline by scanline.\n"
          "\n"
          "  -W N, -H N          image size (default 320x240)\n"
          "  -o FILE             output file; '-' or none: stdout (never a terminal);\n"
          "                      FILE.png writes PNG unless --format says otherwise\n"
          "  --force             replace a read-only output file\n"
          "  --format F          ppm (default), png, rgb565 (big-endian, SPI panels),\n"
          "                      rgb565le, gray8: raw row streams after the first\n"
          "                      gray4: raw rows, 2 pixels a byte, left pixel in\n"
          "                      the high nibble (SSD0323 OLEDs)\n"
          "  --no-dither         round instead of ordered dithering (565, gray8,\n"
          "                      gray4, fb)\n"
          "  --gamma G           output gamma; default: sRGB as POV-Ray 3.7 writes;\n"
          "                      1.0 = linear\n"
          "  --clock F           the scene's clock value (POV-Ray's +K; default 0,\n"
          "                      given: clock_on is true)\n"
          "  -j N                threads (default: all cores); same bytes for any N\n"
          "  --lines Y0:Y1       render rows Y0..Y1-1 only; bands concatenate to\n"
          "                      the full image (the first band carries the header)\n"
          "  --math fixed|float  the core's arithmetic (default float)\n"
          "  -L DIR              also look for #include files in DIR (after the\n"
          "                      scene's folder; POV-Ray's include folder last)\n"
          "  --fb DEV            also show the image on a Linux framebuffer\n"
          "  --order O           top-down (default) or interlaced: every 8th row\n"
          "                      first, so --fb shows the whole picture coarsely\n"
          "                      early; files keep top-down order, same bytes\n"
          "  --leds SPEC         status LEDs: CHIP:busy=N,done=N,error=N or sim[:FILE]\n"
          "  --mem BYTES         memory block for the core (default: automatic)\n"
          "  --compile           write the parsed scene as a compiled blob (no image):\n"
          "                      -o FILE.h a C header, else binary (.srb); both\n"
          "                      maths unless --math names one; a blob renders\n"
          "                      like its text (scanray SCENE.srb)\n"
          "  --compile-format F  bin or h: the blob's form whatever -o is named\n"
          "  --features FILE.h   with --compile: also write the feature switches the\n"
          "                      scene needs (SR_ENABLE_*, sr_config.h) as a header\n"
          "                      for a firmware that loads it (the core's -include)\n"
          "  --max-rays N        refuse a scene whose worst case needs more than N rays\n"
          "                      a frame (default 1e9, about a minute here; 0: no limit)\n"
          "  --budget-rays N     reduce area-light grids, blur samples and reflection\n"
          "                      depth until the worst case fits N rays a frame\n"
          "  --budget-ms N       the same for about N ms, calibrated on this machine;\n"
          "                      prints the --budget-rays that reproduces the image\n"
          "  --stats             print the effect counters (name=value) on stderr\n"
          "  -q                  no progress display\n"
          "  --help, --version\n", f);
}

static int sr_bad(const char *msg, const char *arg)
{
    fprintf(stderr, "scanray: %s%s%s%s\n", msg, arg ? " '" : "", arg ? arg : "", arg ? "'" : "");
    fputs("Try 'scanray --help'.\n", stderr);
    return SR_EXIT_USAGE;
}

/* A whole decimal number in [lo, hi]; no sign tricks, no trailing junk. */
static int sr_parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    if (!s || !(*s >= '0' && *s <= '9'))   /* digits only: no space, sign or junk */
        return -1;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

/* A decimal number as a scene literal writes it: [+-]digits[.digits][e[+-]digits]
 * (or .digits), nothing after it; its range is the core's to judge. */
static int sr_check_clock(const char *s)
{
    const char *p = s;
    int digits = 0;
    if (*p == '-' || *p == '+')
        p++;
    while (*p >= '0' && *p <= '9') {
        p++;
        digits++;
    }
    if (*p == '.')
        for (p++; *p >= '0' && *p <= '9'; p++)
            digits++;
    if (!digits)
        return -1;
    if (*p == 'e' || *p == 'E') {
        int exp_digits = 0;
        p++;
        if (*p == '-' || *p == '+')
            p++;
        for (; *p >= '0' && *p <= '9'; p++)
            exp_digits++;
        if (!exp_digits)
            return -1;
    }
    return *p ? -1 : 0;
}

/* G as a decimal -> G * 1000, in 100..10000 (0.1 to 10). Digits past the
 * third decimal are dropped from the value but still count for the range:
 * 10.0001 is above 10. */
static int sr_parse_gamma(const char *s, unsigned *out)
{
    unsigned long whole = 0, frac = 0, milli;
    int digits = 0, n = 0, finer = 0;
    const char *p = s;
    while (*p >= '0' && *p <= '9' && n < 3) {
        whole = whole * 10u + (unsigned long)(*p++ - '0');
        n++;
    }
    if (n == 0 && *p != '.')
        return -1;
    if (*p == '.') {
        p++;
        if (n == 0 && !(*p >= '0' && *p <= '9'))
            return -1;                       /* "." alone */
        while (*p >= '0' && *p <= '9') {
            if (digits < 3) {
                frac = frac * 10u + (unsigned long)(*p - '0');
                digits++;
            } else if (*p != '0') {
                finer = 1;                   /* a non-zero digit past the thousandths */
            }
            p++;
        }
    }
    if (*p)
        return -1;
    while (digits < 3) {
        frac *= 10u;
        digits++;
    }
    milli = whole * 1000u + frac;
    if (milli < 100u || milli > 10000u || (milli == 10000u && finer))
        return -1;
    *out = (unsigned)milli;
    return 0;
}

/* -o NAME.png (any case) means PNG unless --format was given. A PNG is one
 * whole image: it has no raw bands to concatenate, so --lines must cover
 * every row. */
static int sr_check_png(sr_options *opt)
{
    size_t n = opt->output ? strlen(opt->output) : 0;
    if (!opt->format_given && n > 4 && !strcasecmp(opt->output + n - 4, ".png"))
        opt->format = SR_FMT_PNG;
    if (opt->format != SR_FMT_PNG)
        return 0;
    if (!sr_png_built())
        return sr_bad(SR_PNG_NOT_BUILT, NULL);
    if (opt->y0 != 0 || opt->y1 != opt->height)
        return sr_bad("--lines makes bands of raw rows: use --format ppm, not png", NULL);
    return 0;
}

/* A count such as 1000000, 1e9 or 2.5e6: digits, an optional fraction and
 * an optional exponent; the value must be a whole number below 2^63. */
static int sr_parse_count(const char *s, uint64_t *out)
{
    uint64_t v = 0;
    int frac = 0, exp = 0, digits = 0;
    const char *p = s;
    for (; *p >= '0' && *p <= '9'; p++, digits++) {
        if (v > (UINT64_MAX >> 1) / 10u)
            return -1;
        v = v * 10u + (uint64_t)(*p - '0');
    }
    if (*p == '.') {
        for (p++; *p >= '0' && *p <= '9'; p++, digits++, frac++) {
            if (v > (UINT64_MAX >> 1) / 10u)
                return -1;
            v = v * 10u + (uint64_t)(*p - '0');
        }
    }
    if (!digits)
        return -1;
    if (*p == 'e' || *p == 'E') {
        int n = 0;
        for (p++; *p >= '0' && *p <= '9' && exp < 100; p++, n++)
            exp = exp * 10 + (*p - '0');
        if (!n)
            return -1;
    }
    if (*p)
        return -1;
    for (; exp > 0 && frac > 0; exp--, frac--)
        ;
    for (; frac > 0; frac--) {            /* 2.50 is whole, 2.5 is not */
        if (v % 10u)
            return -1;
        v /= 10u;
    }
    for (; exp > 0; exp--) {
        if (v > (UINT64_MAX >> 1) / 10u)
            return -1;
        v *= 10u;
    }
    *out = v;
    return 0;
}

static const char *sr_need(int argc, char **argv, int *i)
{
    if (*i + 1 >= argc)
        return NULL;
    return argv[++*i];
}

int sr_cli_parse_args(int argc, char **argv, sr_options *opt)
{
    int i;
    memset(opt, 0, sizeof *opt);
    opt->width = 320;
    opt->height = 240;
    opt->y1 = -1;
    opt->dither = 1;
    opt->max_rays = SR_HOST_MAX_RAYS;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v;
        long n;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            sr_usage(stdout);
            return 1;
        } else if (!strcmp(a, "--version")) {
            printf("scanray %s (float and fixed-point cores)\n", SR_VERSION_STRING);
            return 1;
        } else if (!strcmp(a, "-W") || !strcmp(a, "-H")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing number after", a);
            if (sr_parse_long(v, 1, SR_MAX_IMAGE_SIZE, &n))
                return sr_bad(a[1] == 'W' ? "width must be a whole number in 1..16384, not"
                                          : "height must be a whole number in 1..16384, not", v);
            if (a[1] == 'W')
                opt->width = (int)n;
            else
                opt->height = (int)n;
        } else if (!strcmp(a, "-o")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing file name after", a);
            opt->output = v;
        } else if (!strcmp(a, "--format")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing format after", a);
            opt->format_given = 1;
            if (!strcmp(v, "ppm")) opt->format = SR_FMT_PPM;
            else if (!strcmp(v, "png")) opt->format = SR_FMT_PNG;
            else if (!strcmp(v, "rgb565")) opt->format = SR_FMT_RGB565;
            else if (!strcmp(v, "rgb565le")) opt->format = SR_FMT_RGB565LE;
            else if (!strcmp(v, "gray8")) opt->format = SR_FMT_GRAY8;
            else if (!strcmp(v, "gray4")) opt->format = SR_FMT_GRAY4;
            else return sr_bad("unknown format (ppm, png, rgb565, rgb565le, gray8, gray4):", v);
        } else if (!strcmp(a, "--no-dither")) {
            opt->dither = 0;
        } else if (!strcmp(a, "--gamma")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing value after", a);
            if (sr_parse_gamma(v, &opt->gamma_milli))
                return sr_bad("gamma must be a number from 0.1 to 10, not", v);
        } else if (!strcmp(a, "--clock")) {
            /* the core reads the number as a scene literal; this only
             * makes sure it is one */
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing value after", a);
            if (sr_check_clock(v))
                return sr_bad("clock must be a decimal number (like 0.5 or -2e-1), not", v);
            opt->clock = v;
        } else if (!strcmp(a, "-j")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing thread count after", a);
            if (sr_parse_long(v, 1, 256, &n))
                return sr_bad("thread count must be in 1..256, not", v);
            opt->threads = (int)n;
        } else if (!strcmp(a, "--lines")) {
            char buf[64];
            char *colon;
            long y0, y1;
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing Y0:Y1 after", a);
            if (strlen(v) >= sizeof buf || !(colon = strchr(strcpy(buf, v), ':')))
                return sr_bad("--lines takes Y0:Y1, not", v);
            *colon = '\0';
            if (sr_parse_long(buf, 0, SR_MAX_IMAGE_SIZE, &y0) ||
                sr_parse_long(colon + 1, 0, SR_MAX_IMAGE_SIZE, &y1) || y1 <= y0)
                return sr_bad("--lines takes Y0:Y1 with 0 <= Y0 < Y1, not", v);
            opt->y0 = (int)y0;
            opt->y1 = (int)y1;
        } else if (!strcmp(a, "--math")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing fixed|float after", a);
            opt->math_given = 1;
            if (!strcmp(v, "fixed")) opt->fixed = 1;
            else if (!strcmp(v, "float")) opt->fixed = 0;
            else return sr_bad("--math takes fixed or float, not", v);
        } else if (!strcmp(a, "--fb")) {
            if (!(opt->fb_dev = sr_need(argc, argv, &i)))
                return sr_bad("missing device after", a);
        } else if (!strcmp(a, "-L")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing folder after", a);
            if (opt->ninclude_dirs == SR_CLI_MAX_INCLUDE_DIRS)
                return sr_bad("too many -L folders (at most 16), at", v);
            opt->include_dirs[opt->ninclude_dirs++] = v;
        } else if (!strcmp(a, "--order")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing top-down|interlaced after", a);
            if (!strcmp(v, "top-down")) opt->order = SR_ORDER_TOP_DOWN;
            else if (!strcmp(v, "interlaced")) opt->order = SR_ORDER_INTERLACED;
            else return sr_bad("--order takes top-down or interlaced, not", v);
        } else if (!strcmp(a, "--leds")) {
            if (!(opt->leds_spec = sr_need(argc, argv, &i)))
                return sr_bad("missing LED spec after", a);
        } else if (!strcmp(a, "--mem")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing byte count after", a);
            if (sr_parse_long(v, 1024, LONG_MAX, &n))
                return sr_bad("--mem takes a byte count of at least 1024, not", v);
            opt->mem_bytes = (size_t)n;
        } else if (!strcmp(a, "--compile")) {
            opt->compile = 1;
        } else if (!strcmp(a, "--compile-format")) {
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing bin|h after", a);
            if (!strcmp(v, "bin")) opt->compile_format = SR_COMPILE_BIN;
            else if (!strcmp(v, "h")) opt->compile_format = SR_COMPILE_HEADER;
            else return sr_bad("--compile-format takes bin or h, not", v);
        } else if (!strcmp(a, "--features")) {
            if (!(opt->features_out = sr_need(argc, argv, &i)))
                return sr_bad("missing header file name after", a);
        } else if (!strcmp(a, "--max-rays") || !strcmp(a, "--budget-rays") || !strcmp(a, "--budget-ms")) {
            uint64_t c;
            if (!(v = sr_need(argc, argv, &i)))
                return sr_bad("missing number after", a);
            if (sr_parse_count(v, &c) || (a[2] != 'm' && c == 0))
                return sr_bad(a[2] == 'm' ? "--max-rays takes a whole number of rays (1e9, 0: no limit), not"
                              : a[9] == 'r' ? "--budget-rays takes a whole number of rays above 0 (1e7), not"
                                            : "--budget-ms takes a whole number of milliseconds above 0, not", v);
            if (a[2] == 'm')
                opt->max_rays = c ? c : UINT64_MAX;
            else if (a[9] == 'r')
                opt->budget_rays = c;
            else
                opt->budget_ms = c;
        } else if (!strcmp(a, "--force")) {
            opt->force = 1;
        } else if (!strcmp(a, "--stats")) {
            opt->stats = 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            opt->quiet = 1;
        } else if (a[0] == '-' && a[1] != '\0') {
            return sr_bad("unknown option", a);
        } else if (opt->scene) {
            return sr_bad("more than one scene given:", a);
        } else {
            opt->scene = a;
        }
    }
    if (!opt->scene)
        return sr_bad("no scene file given", NULL);
    if (opt->budget_rays && opt->budget_ms)
        return sr_bad("--budget-rays and --budget-ms: give one of them", NULL);
    if (opt->y1 > opt->height)
        return sr_bad("--lines goes past the image height", NULL);
    if (opt->y1 < 0)
        opt->y1 = opt->height;
    if (opt->compile_format && !opt->compile)
        return sr_bad("--compile-format needs --compile", NULL);
    if (opt->features_out && !opt->compile)
        return sr_bad("--features needs --compile", NULL);
    if (opt->features_out && opt->output && !strcmp(opt->features_out, opt->output))
        return sr_bad("--features and -o name the same file:", opt->output);
    if (opt->compile) {
        /* a compiled scene holds no image: options about one do not apply */
        if (opt->format_given || opt->fb_dev || opt->leds_spec || opt->y0 != 0 || opt->y1 != opt->height)
            return sr_bad("--compile writes a compiled scene, not an image: "
                          "--format, --lines, --fb and --leds do not apply", NULL);
        return 0;
    }
    return sr_check_png(opt);
}
