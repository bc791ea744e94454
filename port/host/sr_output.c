/* sr_output.c - the output stream: a temporary file beside the target,
 * renamed over it only when the render succeeded; or stdout. */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sr_cli.h"

/* The temporary file of the run, for the signal handler: a render killed
 * by SIGINT/SIGTERM/SIGHUP removes it and leaves the target untouched. */
static volatile sig_atomic_t sr_tmp_live;
static char sr_tmp_for_signal[4096];

static void sr_on_fatal_signal(int sig)
{
    if (sr_tmp_live)
        unlink(sr_tmp_for_signal);     /* async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);
}

static void sr_guard_tmp(const char *path)
{
    struct sigaction sa;
    size_t n = strlen(path);
    if (n >= sizeof sr_tmp_for_signal)
        return;
    memcpy(sr_tmp_for_signal, path, n + 1);
    sr_tmp_live = 1;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = sr_on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}

int sr_output_open(sr_output *out, const char *path, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (!path || !strcmp(path, "-")) {
        if (isatty(STDOUT_FILENO)) {
            snprintf(err, errlen, "refusing to write a binary image to a terminal (use -o FILE or a pipe)");
            return -1;
        }
        out->f = stdout;
        return 0;
    }
    {
        struct stat st;
        /* A device, FIFO or socket (/dev/null, /dev/fb-less panels, a named
         * pipe) is written in place: renaming over it would replace the
         * node itself. Only regular files get the write-beside-and-rename. */
        if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
            if (S_ISDIR(st.st_mode)) {
                snprintf(err, errlen, "%s: is a directory", path);
                return -1;
            }
            out->f = fopen(path, "wb");
            if (!out->f) {
                snprintf(err, errlen, "%s: %s", path, strerror(errno));
                return -1;
            }
            out->in_place = 1;
            return 0;
        }
    }
    {
        size_t n = strlen(path) + 32;
        int fd;
        out->tmp_path = malloc(n);
        if (!out->tmp_path) {
            snprintf(err, errlen, "%s: out of memory", path);
            return -1;
        }
        /* beside the target, so the final rename stays on one file system */
        snprintf(out->tmp_path, n, "%s.tmp.XXXXXX", path);
        fd = mkstemp(out->tmp_path);
        if (fd < 0) {
            snprintf(err, errlen, "%s: cannot create a file beside it: %s", path, strerror(errno));
            free(out->tmp_path);
            out->tmp_path = NULL;
            return -1;
        }
        {
            /* mkstemp makes 0600: give the file what open(O_CREAT, 0666) would */
            mode_t mask = umask(0);
            umask(mask);
            fchmod(fd, 0666 & ~mask);
        }
        sr_guard_tmp(out->tmp_path);
        out->f = fdopen(fd, "wb");
        if (!out->f) {
            snprintf(err, errlen, "%s: %s", path, strerror(errno));
            close(fd);
            unlink(out->tmp_path);
            free(out->tmp_path);
            out->tmp_path = NULL;
            return -1;
        }
        out->final_path = path;
    }
    return 0;
}

int sr_output_write(sr_output *out, const void *data, size_t n)
{
    if (out->failed)
        return -1;
    if (fwrite(data, 1, n, out->f) != n) {
        out->failed = 1;
        if (errno == EPIPE)
            out->broken_pipe = 1;
        return -1;
    }
    /* stdout and devices are streams: every row leaves as soon as it exists */
    if (!out->final_path && fflush(out->f) != 0) {
        out->failed = 1;
        if (errno == EPIPE)
            out->broken_pipe = 1;
        return -1;
    }
    return 0;
}

int sr_output_close(sr_output *out, int ok, char *err, size_t errlen)
{
    int rc = 0;
    if (!out->f)
        return 0;
    if (out->in_place) {
        if (fclose(out->f) != 0 && ok && !out->broken_pipe) {
            snprintf(err, errlen, "write failed: %s", strerror(errno));
            rc = -1;
        }
        out->f = NULL;
        return rc;
    }
    if (!out->final_path) {
        if (fflush(out->f) != 0 && !out->broken_pipe) {
            if (errno == EPIPE)
                out->broken_pipe = 1;
            else if (ok) {
                snprintf(err, errlen, "standard output: %s", strerror(errno));
                rc = -1;
            }
        }
        out->f = NULL;
        return out->failed && ok && !out->broken_pipe ? -1 : rc;
    }
    if (fflush(out->f) != 0 || fsync(fileno(out->f)) != 0)
        out->failed = 1;
    if (fclose(out->f) != 0)
        out->failed = 1;
    out->f = NULL;
    if (ok && !out->failed) {
        if (rename(out->tmp_path, out->final_path) != 0) {
            snprintf(err, errlen, "%s: %s", out->final_path, strerror(errno));
            rc = -1;
        }
    } else {
        if (ok) {
            snprintf(err, errlen, "%s: write failed: %s", out->final_path, strerror(errno));
            rc = -1;
        }
    }
    if (rc != 0 || !ok || out->failed)
        unlink(out->tmp_path);
    sr_tmp_live = 0;
    free(out->tmp_path);
    out->tmp_path = NULL;
    return rc;
}
