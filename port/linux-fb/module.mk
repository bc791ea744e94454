# port/linux-fb/module.mk - the Linux framebuffer sink, for the host CLI.
# Included by the top-level Makefile; it only appends to HOST_PORT_*.
# No library is needed: <linux/fb.h> comes with the kernel headers of libc.
HOST_PORT_SRCS   += port/linux-fb/sr_fb.c port/linux-fb/sr_pixfmt.c
HOST_PORT_CFLAGS += -Iport/linux-fb
HOST_PORT_DEFS   += -DSR_HAVE_FB=1
