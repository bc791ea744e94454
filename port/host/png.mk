# port/host/png.mk - PNG output of the host CLI (port/host/sr_png.c) through
# libpng. Included by the top-level Makefile; it only appends to HOST_PORT_*
# (and sets SR_PNG, which it owns).
#
#   SR_PNG=1  libpng found with pkg-config (Debian libpng-dev): -o x.png and
#             --format png write PNG
#   SR_PNG=0  no libpng: the CLI still builds; asked for a PNG it says that
#             PNG support was not built, naming libpng-dev
# Force one with `make SR_PNG=0`. Cross builds look in the target's
# pkg-config (libpng-dev:arm64 ...), as port/gpiod does.
SR_PNG_PKG_CONFIG := $(if $(PKG_CONFIG),$(PKG_CONFIG),pkg-config)
ifeq ($(origin SR_PNG),undefined)
SR_PNG := $(shell $(SR_PNG_PKG_CONFIG) --exists libpng 2>/dev/null && echo 1 || echo 0)
endif
ifeq ($(SR_PNG),1)
# --static: a static link (make check-vm) needs libpng's -lz -lm too
HOST_PORT_CFLAGS += $(shell $(SR_PNG_PKG_CONFIG) --cflags libpng)
HOST_PORT_LIBS   += $(shell $(SR_PNG_PKG_CONFIG) --static --libs libpng)
HOST_PORT_DEFS   += -DSR_HAVE_PNG=1
endif

# the encoder's unit test (tests/unit/test_png.c) links sr_png.c and libpng
$(BUILD)/tests/test_png: port/host/sr_png.c port/host/sr_png.h
ifeq ($(SR_PNG),1)
$(BUILD)/tests/test_png: SR_HOST_CFLAGS += $(shell $(SR_PNG_PKG_CONFIG) --cflags libpng)
$(BUILD)/tests/test_png: UNIT_LIBS += $(shell $(SR_PNG_PKG_CONFIG) --libs libpng)
endif
