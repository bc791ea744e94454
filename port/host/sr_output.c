/* sr_output.c - where the image goes, and how it gets there safely.
 *
 * sr_output_plan() decides, before anything is opened for writing:
 *   SR_OUT_STREAM    stdout, or a descriptor named as a path (-o /dev/stdout,
 *                    /dev/fd/3, /proc/self/fd/N): written as the rows come;
 *   SR_OUT_IN_PLACE  a character device or a FIFO, also behind symlinks,
 *                    or another process's descriptor: opened and written;
 *   SR_OUT_REPLACE   a regular file or a new name, also behind symlinks
 *                    (then the file the links lead to): written to a
 *                    temporary beside that file and renamed over it only
 *                    when the render succeeded; the new file keeps the old
 *                    one's mode and owner.
 * and refuses a terminal, a directory, a block device, a socket, a stdout
 * that was closed at start, and a read-only target unless forced (see
 * sr_may_replace). sr_output_open() opens; sr_output_write() and
 * sr_output_close() are the same for every kind.
 */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sr_cli.h"

#define SR_STDOUT_NAME "standard output"

/* May an existing regular file be replaced? As any user but root: when
 * the kernel would let us write it (mode bits, ACLs). Root may write
 * everything, so for root a file with no write bit at all (0444, 0400) is
 * taken as "do not replace" - the convention of rm and mv prompts. --force
 * replaces it anyway. */
static int sr_may_replace(const char *path, const struct stat *st, int force)
{
    if (force)
        return 1;
    if (geteuid() != 0)
        return faccessat(AT_FDCWD, path, W_OK, AT_EACCESS) == 0;
    return (st->st_mode & 0222) != 0;
}

/* The image must not go to a terminal. */
static int sr_refuse_tty(const char *name, char *err, size_t errlen)
{
    snprintf(err, errlen, "%s is a terminal: refusing to write a binary image to it "
             "(use -o FILE or a pipe)", name);
    return SR_EXIT_USAGE;
}

/* "/proc/PID/fd/N" with PID our own: N, else -1. */
static int sr_own_fd_number(const char *target)
{
    char prefix[64];
    const char *p;
    long n = 0;
    int len = snprintf(prefix, sizeof prefix, "/proc/%ld/fd/", (long)getpid());
    if (len <= 0 || strncmp(target, prefix, (size_t)len) != 0)
        return -1;
    p = target + len;
    if (!*p)
        return -1;
    for (; *p; p++) {
        if (*p < '0' || *p > '9' || n > 1000000)
            return -1;
        n = n * 10 + (*p - '0');
    }
    return (int)n;
}

/* A descriptor of ours (stdout: fd 1) as the output stream. */
static int sr_plan_stream(sr_output *out, int fd, char *err, size_t errlen)
{
    int fl;
    out->kind = SR_OUT_STREAM;
    if (sr_stdfd_was_closed(fd)) {
        snprintf(err, errlen, "%s: descriptor %d was closed when scanray started "
                 "(nowhere to write the image)", out->name, fd);
        return SR_EXIT_RENDER;
    }
    fl = fcntl(fd, F_GETFL);
    if (fl == -1 || (fl & O_ACCMODE) == O_RDONLY) {
        snprintf(err, errlen, "%s: descriptor %d is not open for writing", out->name, fd);
        return SR_EXIT_RENDER;
    }
    if (isatty(fd))
        return sr_refuse_tty(out->name, err, errlen);
    if (fd == STDOUT_FILENO) {
        out->fd = -1;                 /* stdio's stdout itself */
        return 0;
    }
    out->fd = dup(fd);
    if (out->fd < 0) {
        snprintf(err, errlen, "%s: %s", out->name, strerror(errno));
        return SR_EXIT_RENDER;
    }
    return 0;
}

int sr_output_plan(sr_output *out, const char *path, int force, char *err, size_t errlen)
{
    int magic;
    memset(out, 0, sizeof *out);
    out->fd = -1;
    if (!path || !strcmp(path, "-")) {
        out->name = SR_STDOUT_NAME;
        return sr_plan_stream(out, STDOUT_FILENO, err, errlen);
    }
    out->name = path;
    if (sr_path_resolve(path, &out->target, &magic) != 0) {
        if (errno == EISDIR)
            snprintf(err, errlen, "%s: is a directory", path);
        else
            snprintf(err, errlen, "%s: cannot follow the path: %s", path, strerror(errno));
        return SR_EXIT_RENDER;
    }
    if (magic) {
        int fd = sr_own_fd_number(out->target);
        if (fd >= 0)
            return sr_plan_stream(out, fd, err, errlen);
    }
    if (stat(out->target, &out->st) == 0) {
        out->exists = 1;
    } else if (errno != ENOENT || magic) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return SR_EXIT_RENDER;
    }
    if (magic || (out->exists && (S_ISCHR(out->st.st_mode) || S_ISFIFO(out->st.st_mode)))) {
        /* renaming over a device, FIFO or descriptor would replace the node */
        out->kind = SR_OUT_IN_PLACE;
        return 0;
    }
    out->kind = SR_OUT_REPLACE;
    if (!out->exists)
        return 0;
    if (S_ISDIR(out->st.st_mode)) {
        snprintf(err, errlen, "%s: is a directory", path);
        return SR_EXIT_RENDER;
    }
    if (!S_ISREG(out->st.st_mode)) {
        snprintf(err, errlen, "%s: is a %s: refusing to write an image over it", path,
                 S_ISBLK(out->st.st_mode) ? "block device" : "socket or special file");
        return SR_EXIT_RENDER;
    }
    if (!sr_may_replace(out->target, &out->st, force)) {
        snprintf(err, errlen, "%s: is read-only%s (mode %04o): not replaced (--force replaces it)",
                 path, geteuid() != 0 ? " for this user" : "", (unsigned)(out->st.st_mode & 07777));
        return SR_EXIT_RENDER;
    }
    return 0;
}

int sr_output_identity(const sr_output *out, struct stat *st)
{
    switch (out->kind) {
    case SR_OUT_STREAM:
        return fstat(out->fd >= 0 ? out->fd : STDOUT_FILENO, st);
    case SR_OUT_IN_PLACE:
        return stat(out->target, st);
    case SR_OUT_REPLACE:
        if (!out->exists)
            return -1;
        *st = out->st;
        return 0;
    }
    return -1;
}

/* A device, FIFO or foreign descriptor, opened where it is. */
static int sr_open_in_place(sr_output *out, char *err, size_t errlen)
{
    struct stat st;
    int trunc = out->exists && S_ISREG(out->st.st_mode);   /* a descriptor of a file: as '>' */
    int fd = open(out->target, O_WRONLY | O_NOCTTY | (trunc ? O_TRUNC : 0));
    if (fd < 0) {
        snprintf(err, errlen, "%s: %s", out->name, strerror(errno));
        return SR_EXIT_RENDER;
    }
    if (isatty(fd)) {
        close(fd);
        return sr_refuse_tty(out->name, err, errlen);
    }
    if (fstat(fd, &st) == 0 && S_ISBLK(st.st_mode)) {
        close(fd);
        snprintf(err, errlen, "%s: is a block device: refusing to write an image over it", out->name);
        return SR_EXIT_RENDER;
    }
    out->f = fdopen(fd, "wb");
    if (!out->f) {
        snprintf(err, errlen, "%s: %s", out->name, strerror(errno));
        close(fd);
        return SR_EXIT_RENDER;
    }
    return 0;
}

/* The temporary beside the target, with the mode (and owner) the result
 * should have. */
static int sr_open_replace(sr_output *out, char *err, size_t errlen)
{
    size_t n = strlen(out->target) + 16;
    sigset_t old;
    int fd, e;
    out->tmp_path = malloc(n);
    if (!out->tmp_path) {
        snprintf(err, errlen, "%s: out of memory", out->name);
        return SR_EXIT_RENDER;
    }
    /* beside the target, so the final rename stays on one file system */
    snprintf(out->tmp_path, n, "%s.tmp.XXXXXX", out->target);
    sr_tmp_guard_block(&old);        /* no signal between creating and arming */
    fd = mkstemp(out->tmp_path);
    e = errno;
    if (fd >= 0 && sr_tmp_guard_arm(out->tmp_path) != 0) {
        unlink(out->tmp_path);
        close(fd);
        fd = -1;
        e = ENAMETOOLONG;
    }
    sr_tmp_guard_unblock(&old);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot create a file beside %s: %s", out->name,
                 out->target, strerror(e));
        free(out->tmp_path);
        out->tmp_path = NULL;
        return SR_EXIT_RENDER;
    }
    if (out->exists) {
        struct stat now;
        if (fstat(fd, &now) == 0 && (now.st_uid != out->st.st_uid || now.st_gid != out->st.st_gid) &&
            fchown(fd, out->st.st_uid, out->st.st_gid) != 0)
            out->owner_errno = errno ? errno : EPERM;
        fchmod(fd, out->st.st_mode & 0777);
    } else {
        /* mkstemp makes 0600: give the file what open(O_CREAT, 0666) would */
        mode_t mask = umask(0);
        umask(mask);
        fchmod(fd, 0666 & ~mask);
    }
    out->f = fdopen(fd, "wb");
    if (!out->f) {
        snprintf(err, errlen, "%s: %s", out->name, strerror(errno));
        close(fd);
        sr_tmp_guard_block(&old);
        unlink(out->tmp_path);
        sr_tmp_guard_disarm();
        sr_tmp_guard_unblock(&old);
        free(out->tmp_path);
        out->tmp_path = NULL;
        return SR_EXIT_RENDER;
    }
    return 0;
}

int sr_output_open(sr_output *out, char *err, size_t errlen)
{
    switch (out->kind) {
    case SR_OUT_STREAM:
        if (out->fd < 0) {
            out->f = stdout;
            return 0;
        }
        out->f = fdopen(out->fd, "wb");
        if (!out->f) {
            snprintf(err, errlen, "%s: %s", out->name, strerror(errno));
            return SR_EXIT_RENDER;
        }
        out->fd = -2;                 /* owned by f now */
        return 0;
    case SR_OUT_IN_PLACE:
        return sr_open_in_place(out, err, errlen);
    case SR_OUT_REPLACE:
        return sr_open_replace(out, err, errlen);
    }
    return SR_EXIT_RENDER;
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
    /* streams and devices: every row leaves as soon as it exists */
    if (out->kind != SR_OUT_REPLACE && fflush(out->f) != 0) {
        out->failed = 1;
        if (errno == EPIPE)
            out->broken_pipe = 1;
        return -1;
    }
    return 0;
}

/* End a stream or an in-place write. */
static int sr_close_direct(sr_output *out, int ok, char *err, size_t errlen)
{
    int rc = 0;
    int bad = out->f == stdout ? fflush(out->f) != 0 : fclose(out->f) != 0;
    if (bad && errno == EPIPE)
        out->broken_pipe = 1;
    if ((bad || out->failed) && ok && !out->broken_pipe) {
        snprintf(err, errlen, "%s: write failed: %s", out->name, strerror(errno));
        rc = -1;
    }
    return rc;
}

/* Commit the temporary (ok) or remove it. */
static int sr_close_replace(sr_output *out, int ok, char *err, size_t errlen)
{
    sigset_t old;
    int rc = 0;
    if (fflush(out->f) != 0 || fsync(fileno(out->f)) != 0)
        out->failed = 1;
    if (fclose(out->f) != 0)
        out->failed = 1;
    if (ok && out->failed) {
        snprintf(err, errlen, "%s: write failed: %s", out->name, strerror(errno));
        rc = -1;
    }
    sr_tmp_guard_block(&old);
    if (ok && !out->failed && rename(out->tmp_path, out->target) != 0) {
        snprintf(err, errlen, "%s: %s", out->name, strerror(errno));
        rc = -1;
    }
    if (rc != 0 || !ok || out->failed)
        unlink(out->tmp_path);
    sr_tmp_guard_disarm();
    sr_tmp_guard_unblock(&old);
    if (rc == 0 && ok && !out->failed && out->exists) {
        if (out->st.st_nlink > 1)
            fprintf(stderr, "scanray: warning: %s had %lu hard links: it was replaced, "
                    "the other names keep the old file\n", out->name,
                    (unsigned long)out->st.st_nlink);
        if (out->owner_errno)
            fprintf(stderr, "scanray: warning: %s: the new file could not keep the old "
                    "owner (uid %lu, gid %lu): %s\n", out->name, (unsigned long)out->st.st_uid,
                    (unsigned long)out->st.st_gid, strerror(out->owner_errno));
    }
    return rc;
}

int sr_output_close(sr_output *out, int ok, char *err, size_t errlen)
{
    int rc = 0;
    if (out->f)
        rc = out->kind == SR_OUT_REPLACE ? sr_close_replace(out, ok, err, errlen)
                                         : sr_close_direct(out, ok, err, errlen);
    else if (out->fd >= 0)
        close(out->fd);               /* planned, never opened */
    out->f = NULL;
    out->fd = -1;
    free(out->tmp_path);
    free(out->target);
    out->tmp_path = out->target = NULL;
    return rc;
}
