# port/linux-fb/module.mk - the Linux framebuffer sink, for the host CLI.
# Included by the top-level Makefile when SR_PORTS names linux-fb (the
# default); it only appends to HOST_PORT_*. The pixel formats it converts to
# are port/common/sr_pixfmt.c's, shared with the CLI's --format.
# No library is needed: <linux/fb.h> comes with the kernel headers of libc.
HOST_PORT_SRCS   += port/linux-fb/sr_fb.c
HOST_PORT_CFLAGS += -Iport/linux-fb
HOST_PORT_DEFS   += -DSR_HAVE_FB=1
