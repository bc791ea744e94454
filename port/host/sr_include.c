/* sr_include.c - #include for the host CLI: the core asks (sr_config.include),
 * this finds the file and reads it.
 *
 * Search order, as POV-Ray's Library_Path: the including file's folder,
 * the scene's folder, then each -L DIR in command-line order, then POV-Ray's own include folder
 * when povray is installed (/usr/share/povray-3.7/include). An absolute name
 * is read as it is. Each file is read once and kept until the run ends (a
 * #include inside a loop reads the cached text), so the texts and names the
 * core holds stay valid while its errors are printed.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "sr_cli.h"

#define SR_POVRAY_INCLUDE_DIR "/usr/share/povray-3.7/include"
#define SR_INCLUDE_MAX_BYTES (64u << 20)

struct sr_inc_file {
    struct sr_inc_file *next;
    char *path;
    char *text;
    size_t len;
};

static int sr_is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* dir + "/" + name into a new string (dir "" or NULL: name itself) */
static char *sr_join(const char *dir, size_t dirlen, const char *name)
{
    size_t n = strlen(name);
    char *s = malloc(dirlen + n + 2);
    if (!s)
        return NULL;
    memcpy(s, dir, dirlen);
    if (dirlen && dir[dirlen - 1] != '/')
        s[dirlen++] = '/';
    memcpy(s + dirlen, name, n + 1);
    return s;
}

/* The first candidate that is a regular file (a new string), or NULL. */
static char *sr_find(const sr_includes *inc, const char *name, const char *from)
{
    char *c;
    int i;
    if (name[0] == '/')
        return sr_is_file(name) ? strdup(name) : NULL;
    const char *folders[2];
    folders[0] = from;            /* the including file's folder, then the scene's */
    folders[1] = inc->scene;
    for (i = 0; i < 2; i++) {
        const char *f = folders[i], *slash;
        if (!f || !strcmp(f, "-"))
            f = "./";             /* a scene on stdin: the working folder */
        slash = strrchr(f, '/');
        c = sr_join(f, slash ? (size_t)(slash - f) : 0, name);
        if (c && sr_is_file(c))
            return c;
        free(c);
    }
    for (i = 0; i < inc->ndirs; i++) {
        c = sr_join(inc->dirs[i], strlen(inc->dirs[i]), name);
        if (c && sr_is_file(c))
            return c;
        free(c);
    }
    c = sr_join(SR_POVRAY_INCLUDE_DIR, strlen(SR_POVRAY_INCLUDE_DIR), name);
    if (c && sr_is_file(c))
        return c;
    free(c);
    return NULL;
}

int sr_include_read(void *user, const char *name, const char *from, const char **text, size_t *len,
                    const char **path, char *msg, size_t msg_size)
{
    sr_includes *inc = user;
    struct sr_inc_file *f;
    char *found = sr_find(inc, name, from);
    FILE *fp;
    long size;
    if (!found) {
        snprintf(msg, msg_size, "not found (searched the including file's and the scene's folders, -L, %s)",
                 SR_POVRAY_INCLUDE_DIR);
        return -1;
    }
    for (f = inc->files; f; f = f->next)
        if (!strcmp(f->path, found)) {
            free(found);
            *text = f->text;
            *len = f->len;
            *path = f->path;
            return 0;
        }
    fp = fopen(found, "rb");
    if (!fp || fseek(fp, 0, SEEK_END) != 0 || (size = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) != 0) {
        snprintf(msg, msg_size, "%s: %s", found, strerror(errno));
        if (fp)
            fclose(fp);
        free(found);
        return -1;
    }
    if ((unsigned long)size > SR_INCLUDE_MAX_BYTES) {
        snprintf(msg, msg_size, "%s is larger than %u MiB", found, SR_INCLUDE_MAX_BYTES >> 20);
        fclose(fp);
        free(found);
        return -1;
    }
    f = calloc(1, sizeof *f);
    if (f)
        f->text = malloc((size_t)size + 1);
    if (!f || !f->text || fread(f->text, 1, (size_t)size, fp) != (size_t)size) {
        snprintf(msg, msg_size, "%s: %s", found, f && f->text ? "read failed" : "out of memory");
        fclose(fp);
        if (f)
            free(f->text);
        free(f);
        free(found);
        return -1;
    }
    fclose(fp);
    f->path = found;
    f->len = (size_t)size;
    f->next = inc->files;
    inc->files = f;
    *text = f->text;
    *len = f->len;
    *path = f->path;
    return 0;
}

void sr_includes_free(sr_includes *inc)
{
    while (inc->files) {
        struct sr_inc_file *f = inc->files;
        inc->files = f->next;
        free(f->path);
        free(f->text);
        free(f);
    }
}
