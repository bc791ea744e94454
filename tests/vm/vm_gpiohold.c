/* vm_gpiohold.c - hold one GPIO line as an output until killed, so a test
 * can see what a second user of that line gets ("line in use").
 *
 *   vm_gpiohold /dev/gpiochip0 OFFSET
 *
 * Uses the kernel's GPIO uAPI v2 directly (no libgpiod), prints "held"
 * once the line is requested, then sleeps. Exit 1 if the request fails.
 */
#define _DEFAULT_SOURCE 1

#include <errno.h>
#include <fcntl.h>
#include <linux/gpio.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    struct gpio_v2_line_request req;
    int fd;

    if (argc != 3) {
        fprintf(stderr, "usage: vm_gpiohold CHIP OFFSET\n");
        return 1;
    }
    fd = open(argv[1], O_RDWR);
    if (fd < 0) {
        fprintf(stderr, "vm_gpiohold: %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    memset(&req, 0, sizeof req);
    req.offsets[0] = (unsigned)strtoul(argv[2], NULL, 10);
    req.num_lines = 1;
    strcpy(req.consumer, "vm-hold");
    req.config.flags = GPIO_V2_LINE_FLAG_OUTPUT;
    if (ioctl(fd, GPIO_V2_GET_LINE_IOCTL, &req) != 0) {
        fprintf(stderr, "vm_gpiohold: %s line %s: %s\n", argv[1], argv[2], strerror(errno));
        return 1;
    }
    printf("held\n");
    fflush(stdout);
    for (;;)
        pause();
}
