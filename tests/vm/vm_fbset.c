/* vm_fbset.c - set a framebuffer mode (busybox has no fbset) and print it.
 *
 *   vm_fbset /dev/fb0 [bpp=16] [xres=W yres=H] [vxres=W vyres=H]
 *                     [xoff=X yoff=Y] [transp=N]
 *
 * FBIOPUT_VSCREENINFO with the given fields, then FBIOPAN_DISPLAY to the
 * offsets, then prints the mode the driver settled on as one line:
 *   fb /dev/fb0: 640x480 virt 640x960 off 0,0 bpp 16 r0:5 g5:6 b11:5 a0:0 line 1280
 * With no fields it only prints. Exit 0, or 1 with a message.
 */
#define _DEFAULT_SOURCE 1

#include <errno.h>
#include <fcntl.h>
#include <linux/fb.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

static int field(const char *arg, const char *key, unsigned *val)
{
    size_t n = strlen(key);

    if (strncmp(arg, key, n) != 0 || arg[n] != '=')
        return 0;
    *val = (unsigned)strtoul(arg + n + 1, NULL, 0);
    return 1;
}

static void print_mode(const char *dev, int fd)
{
    struct fb_var_screeninfo v;
    struct fb_fix_screeninfo f;

    if (ioctl(fd, FBIOGET_VSCREENINFO, &v) != 0 || ioctl(fd, FBIOGET_FSCREENINFO, &f) != 0) {
        fprintf(stderr, "vm_fbset: %s: get info: %s\n", dev, strerror(errno));
        exit(1);
    }
    printf("fb %s: %ux%u virt %ux%u off %u,%u bpp %u r%u:%u g%u:%u b%u:%u a%u:%u "
           "line %u visual %u mem %u\n", dev, v.xres, v.yres, v.xres_virtual,
           v.yres_virtual, v.xoffset, v.yoffset, v.bits_per_pixel, v.red.offset,
           v.red.length, v.green.offset, v.green.length, v.blue.offset, v.blue.length,
           v.transp.offset, v.transp.length, f.line_length, f.visual, f.smem_len);
}

int main(int argc, char **argv)
{
    struct fb_var_screeninfo v;
    unsigned xoff = 0, yoff = 0, t;
    int fd, i, changed = 0;

    if (argc < 2) {
        fprintf(stderr, "usage: vm_fbset DEV [bpp=N xres= yres= vxres= vyres= xoff= yoff= transp=]\n");
        return 1;
    }
    fd = open(argv[1], O_RDWR);
    if (fd < 0 || ioctl(fd, FBIOGET_VSCREENINFO, &v) != 0) {
        fprintf(stderr, "vm_fbset: %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    for (i = 2; i < argc; i++) {
        if (field(argv[i], "bpp", &t)) v.bits_per_pixel = t;
        else if (field(argv[i], "xres", &t)) v.xres = t;
        else if (field(argv[i], "yres", &t)) v.yres = t;
        else if (field(argv[i], "vxres", &t)) v.xres_virtual = t;
        else if (field(argv[i], "vyres", &t)) v.yres_virtual = t;
        else if (field(argv[i], "xoff", &t)) xoff = t;
        else if (field(argv[i], "yoff", &t)) yoff = t;
        else if (field(argv[i], "transp", &t)) v.transp.length = t;
        else {
            fprintf(stderr, "vm_fbset: unknown field '%s'\n", argv[i]);
            return 1;
        }
        changed = 1;
    }
    if (changed) {
        /* the offsets are applied by the pan below, after the mode is set */
        v.xoffset = 0;
        v.yoffset = 0;
        v.activate = FB_ACTIVATE_NOW;
        if (ioctl(fd, FBIOPUT_VSCREENINFO, &v) != 0) {
            fprintf(stderr, "vm_fbset: %s: FBIOPUT_VSCREENINFO: %s\n", argv[1], strerror(errno));
            return 1;
        }
        if (ioctl(fd, FBIOGET_VSCREENINFO, &v) != 0)
            return 1;
        v.xoffset = xoff;
        v.yoffset = yoff;
        if ((xoff || yoff) && ioctl(fd, FBIOPAN_DISPLAY, &v) != 0) {
            fprintf(stderr, "vm_fbset: %s: FBIOPAN_DISPLAY %u,%u: %s\n", argv[1], xoff,
                    yoff, strerror(errno));
            return 1;
        }
    }
    print_mode(argv[1], fd);
    close(fd);
    return 0;
}
