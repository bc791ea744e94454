/* sr_stdfds.c - descriptors 0, 1 and 2 are open before anything else is.
 *
 * Started with one of them closed, the next open() would take its number:
 * the temporary output file would become "stderr" and get the --stats text
 * or the LED lines, or the LED log would become "stdout" and get the image.
 * Like many daemons, scanray opens /dev/null on each closed one first and
 * remembers which were closed: the image is never sent to a stdout that was
 * closed, and a scene is never read from a closed stdin.
 */
#include <errno.h>
#include <fcntl.h>
#include <unistd.h>

#include "sr_cli.h"

static unsigned sr_closed_at_start;   /* bit fd set: fd was closed */

int sr_stdfds_ensure_open(void)
{
    int fd;
    for (fd = 0; fd <= 2; fd++) {
        int got;
        if (fcntl(fd, F_GETFD) != -1 || errno != EBADF)
            continue;
        got = open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
        if (got < 0)
            return -1;
        if (got != fd) {              /* cannot happen (lowest free number), but be sure */
            if (dup2(got, fd) < 0) {
                close(got);
                return -1;
            }
            close(got);
        }
        sr_closed_at_start |= 1u << fd;
    }
    return 0;
}

int sr_stdfd_was_closed(int fd)
{
    return fd >= 0 && fd <= 2 && (sr_closed_at_start >> fd & 1u);
}
