/* sr_path.c - where an output path really leads.
 *
 * Symlinks are followed the way open() follows them (relative targets
 * against the link's own directory, at most SR_PATH_MAX_HOPS links), so the
 * output can be written beside the real file and renamed over it there,
 * never over the link. A link inside /proc (/dev/stdout -> /proc/self/fd/1)
 * is a "magic" link to an open descriptor, not a path: resolution stops at
 * it and the caller writes to the descriptor.
 */
#define _XOPEN_SOURCE 700                /* realpath() */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/vfs.h>
#endif

#include "sr_cli.h"

#define SR_PATH_MAX_HOPS 40          /* as Linux's own limit on symlinks in a lookup */
#define SR_PROC_SUPER_MAGIC 0x9fa0   /* statfs f_type of procfs (linux/magic.h) */

/* dir + "/" + base, malloc'd; dir "/" gives "/base". */
static char *sr_path_join(const char *dir, const char *base)
{
    size_t nd = strlen(dir), nb = strlen(base);
    char *p;
    if (nd > 0 && dir[nd - 1] == '/')
        nd--;
    p = malloc(nd + nb + 2);
    if (!p)
        return NULL;
    memcpy(p, dir, nd);
    p[nd] = '/';
    memcpy(p + nd + 1, base, nb + 1);
    return p;
}

static int sr_dir_is_proc(const char *dir)
{
#ifdef __linux__
    struct statfs fs;
    return statfs(dir, &fs) == 0 && (unsigned long)fs.f_type == SR_PROC_SUPER_MAGIC;
#else
    return strncmp(dir, "/proc/", 6) == 0;
#endif
}

/* One step: cur = "DIR/BASE" with DIR made canonical. Returns the joined
 * path (malloc'd) or NULL with errno. */
static char *sr_path_canon_dir(const char *cur)
{
    const char *slash = strrchr(cur, '/');
    char *dir, *rdir, *full;
    if (!slash) {
        rdir = realpath(".", NULL);
        if (!rdir)
            return NULL;
        full = sr_path_join(rdir, cur);
        free(rdir);
        return full;
    }
    dir = malloc((size_t)(slash - cur) + 2);
    if (!dir)
        return NULL;
    if (slash == cur) {
        strcpy(dir, "/");
    } else {
        memcpy(dir, cur, (size_t)(slash - cur));
        dir[slash - cur] = '\0';
    }
    rdir = realpath(dir, NULL);
    free(dir);
    if (!rdir)
        return NULL;
    full = sr_path_join(rdir, slash + 1);
    free(rdir);
    return full;
}

int sr_path_resolve(const char *path, char **resolved, int *magic)
{
    char *cur;
    int hops;
    *resolved = NULL;
    *magic = 0;
    if (!path[0]) {
        errno = ENOENT;
        return -1;
    }
    if (path[strlen(path) - 1] == '/') {      /* "dir/": only a directory can be meant */
        errno = EISDIR;
        return -1;
    }
    cur = malloc(strlen(path) + 1);
    if (!cur)
        return -1;
    strcpy(cur, path);
    for (hops = 0; hops <= SR_PATH_MAX_HOPS; hops++) {
        struct stat st;
        char *full = sr_path_canon_dir(cur), *slash, *link;
        ssize_t n;
        size_t cap = 256;
        free(cur);
        if (!full)
            return -1;
        if (lstat(full, &st) != 0) {
            if (errno != ENOENT) {
                free(full);
                return -1;
            }
            *resolved = full;                 /* a new file (or a dangling link's target) */
            return 0;
        }
        if (!S_ISLNK(st.st_mode)) {
            *resolved = full;
            return 0;
        }
        slash = strrchr(full, '/');
        *slash = '\0';
        if (sr_dir_is_proc(slash == full ? "/" : full)) {
            *slash = '/';
            *resolved = full;                 /* a descriptor, not a path */
            *magic = 1;
            return 0;
        }
        for (;;) {                            /* read the link's text */
            link = malloc(cap);
            if (!link) {
                free(full);
                return -1;
            }
            *slash = '/';
            n = readlink(full, link, cap);
            if (n < 0) {
                free(link);
                free(full);
                return -1;
            }
            if ((size_t)n < cap)
                break;
            free(link);
            cap *= 2;
        }
        link[n] = '\0';
        if (link[0] == '/') {
            cur = link;
        } else {
            *slash = '\0';
            cur = sr_path_join(slash == full ? "/" : full, link);
            free(link);
            if (!cur) {
                free(full);
                return -1;
            }
        }
        free(full);
    }
    free(cur);
    errno = ELOOP;
    return -1;
}
