# port/gpiod/module.mk - status LEDs (busy/done/error), for the host CLI.
# Included by the top-level Makefile when SR_PORTS names gpiod (the
# default); it only appends to HOST_PORT_* (and
# sets the SR_GPIOD_* variables it owns).
#
# The libgpiod API is chosen at build time with pkg-config:
#   SR_GPIOD_API=2  libgpiod >= 2.0 found    -> sr_leds_gpiod2.c
#   SR_GPIOD_API=1  libgpiod 1.x found       -> sr_leds_gpiod1.c (Debian 12)
#   SR_GPIOD_API=0  no libgpiod              -> sr_leds_nogpiod.c: a chip spec
#                   warns "LED support was not built", "sim" still works
# Force one with `make SR_GPIOD_API=0`. Cross builds pass the target's
# pkg-config: `make PKG_CONFIG=aarch64-linux-gnu-pkg-config`.
SR_GPIOD_PKG_CONFIG := $(if $(PKG_CONFIG),$(PKG_CONFIG),pkg-config)
ifeq ($(origin SR_GPIOD_API),undefined)
SR_GPIOD_API := $(shell if $(SR_GPIOD_PKG_CONFIG) --atleast-version=2 libgpiod 2>/dev/null; \
                  then echo 2; elif $(SR_GPIOD_PKG_CONFIG) --exists libgpiod 2>/dev/null; \
                  then echo 1; else echo 0; fi)
endif

HOST_PORT_SRCS += port/gpiod/sr_leds.c port/gpiod/sr_leds_spec.c port/gpiod/sr_leds_sim.c
ifeq ($(SR_GPIOD_API),2)
HOST_PORT_SRCS += port/gpiod/sr_leds_gpiod2.c
else ifeq ($(SR_GPIOD_API),1)
HOST_PORT_SRCS += port/gpiod/sr_leds_gpiod1.c
else
HOST_PORT_SRCS += port/gpiod/sr_leds_nogpiod.c
endif
ifneq ($(SR_GPIOD_API),0)
# --static: a static link needs Libs.private too (libgpiod has none today)
HOST_PORT_CFLAGS += $(shell $(SR_GPIOD_PKG_CONFIG) --cflags libgpiod)
HOST_PORT_LIBS   += $(shell $(SR_GPIOD_PKG_CONFIG) --static --libs libgpiod)
endif
HOST_PORT_CFLAGS += -Iport/gpiod
HOST_PORT_DEFS   += -DSR_HAVE_LEDS=1 -DSR_LEDS_GPIOD_API=$(SR_GPIOD_API)
