# scanray - top-level Makefile (GNU make).
#
#   make                       core archive + host CLI in $(O)/host/
#   make check                 build and run every test
#   make run SCENE=scenes/soft_2x2.pov   render a scene to $(O)/SCENE.png
#   make CROSS_COMPILE=aarch64-linux-gnu- O=build-arm64   cross build
#   make SANITIZE=1 check      ASan + UBSan build and tests
#   V=1 verbose, O=dir build directory, PORT=host|cortex-m
#
# CC= and CFLAGS= from the command line (Buildroot style) are honoured: the
# flags the project needs live in SR_* variables and are always added.

O ?= build
PORT ?= host
CROSS_COMPILE ?=
V ?= 0
SANITIZE ?= 0
WERROR ?= 0
FIXED_TRAP ?= 0

ifeq ($(origin CC),default)
CC = $(CROSS_COMPILE)gcc
endif
ifeq ($(origin AR),default)
AR = $(CROSS_COMPILE)ar
endif
NM ?= $(CROSS_COMPILE)nm
OBJCOPY ?= $(CROSS_COMPILE)objcopy
CFLAGS ?= -O2 -g
# Cross builds find the target's libraries (libgpiod-dev:arm64, ...) through
# multiarch: the triplet's pkg-config wrapper if there is one, else plain
# pkg-config pointed at /usr/lib/<triplet>/pkgconfig.
ifneq ($(CROSS_COMPILE),)
CROSS_TRIPLET := $(patsubst %-,%,$(CROSS_COMPILE))
ifneq ($(shell command -v $(CROSS_COMPILE)pkg-config 2>/dev/null),)
PKG_CONFIG ?= $(CROSS_COMPILE)pkg-config
else
PKG_CONFIG ?= PKG_CONFIG_LIBDIR=/usr/lib/$(CROSS_TRIPLET)/pkgconfig:/usr/share/pkgconfig pkg-config
endif
else
PKG_CONFIG ?= pkg-config
endif

ifeq ($(V),1)
Q :=
else
Q := @
endif

# Where the build runs its own binaries: natively, or under qemu-user for a
# cross build (binfmt is not relied on).
TARGET_MACHINE := $(shell $(CC) -dumpmachine 2>/dev/null)
ifneq ($(CROSS_COMPILE),)
QEMU_ARCH := $(firstword $(subst -, ,$(TARGET_MACHINE)))
QEMU_ARCH := $(patsubst arm%,arm,$(QEMU_ARCH))
# The cross toolchain's own libc comes first: with multiarch target
# packages installed (libcmocka-dev:arm64 pulls in libc6:arm64), the loader
# would otherwise mix two libc builds, and threads hang under qemu-user.
RUN_TARGET ?= qemu-$(QEMU_ARCH) -L /usr/$(patsubst %-,%,$(CROSS_COMPILE)) \
              -E LD_LIBRARY_PATH=/usr/$(patsubst %-,%,$(CROSS_COMPILE))/lib
else
RUN_TARGET ?=
endif

SR_WARN := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
ifeq ($(WERROR),1)
SR_WARN += -Werror
endif
# No -ffast-math anywhere; contraction off so float pixels match across
# architectures (an FMA rounds once where x86-64 rounds twice).
SR_FPFLAGS := -fno-math-errno -ffp-contract=off
SR_SANFLAGS :=
ifeq ($(SANITIZE),1)
SR_SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif

# The core: freestanding C99, no libc headers, no heap.
SR_CORE_CFLAGS := -std=c99 -ffreestanding $(SR_FPFLAGS) $(SR_WARN) -Wdouble-promotion \
                  -Iinclude -Isrc $(SR_SANFLAGS)
# Ports and tests: hosted C99 with POSIX.
SR_HOST_CFLAGS := -std=c99 -D_POSIX_C_SOURCE=200809L $(SR_FPFLAGS) $(SR_WARN) \
                  -Iinclude $(SR_SANFLAGS)

CORE_SRCS := $(filter-out src/mem.c src/real_fixed.c,$(wildcard src/*.c))
# The fixed-point core: the same sources with SR_FIXED=1. -Wfloat-conversion
# catches a double constant that slipped past SR_R(). FIXED_TRAP=1 makes
# every checked fixed-point operation trap on overflow (the debug build).
SR_FIXED_CFLAGS := -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Wfloat-conversion
FX_CORE_SRCS := $(CORE_SRCS) src/real_fixed.c

BUILD := $(O)/$(PORT)

ifeq ($(PORT),cortex-m)
include port/cortex-m/port.mk
else

# ---- host -------------------------------------------------------------------
HOST_PORT_SRCS :=
HOST_PORT_CFLAGS :=
HOST_PORT_LIBS :=
HOST_PORT_DEFS :=
-include port/linux-fb/module.mk
-include port/gpiod/module.mk

CORE_OBJS := $(patsubst src/%.c,$(BUILD)/core/obj/%.o,$(CORE_SRCS))
LIB := $(BUILD)/libscanray.a
FX_CORE_OBJS := $(patsubst src/%.c,$(BUILD)/core-fx/obj/%.o,$(FX_CORE_SRCS))
FX_LIB := $(BUILD)/libscanray_fixed.a
HOST_PORT_DEFS += -DSR_HAVE_FIXED_CORE=1
CLI_SRCS := $(wildcard port/host/*.c) $(HOST_PORT_SRCS)
CLI_OBJS := $(patsubst %.c,$(BUILD)/%.o,$(CLI_SRCS))
CLI := $(BUILD)/scanray
PSNR := $(BUILD)/sr_psnr

.PHONY: all check check-unit check-cli check-parity check-core-rules check-fixed check-fixed-random check-vm check-fuzz-regressions fuzz clean run help
all: $(LIB) $(FX_LIB) $(CLI)

$(BUILD)/core/obj/%.o: src/%.c $(wildcard include/scanray/*.h src/*.h) Makefile
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CFLAGS) $(SR_CORE_CFLAGS) -c -o $@ $<

# The archive holds one relocatable object linked from all core objects, so
# `nm -u` on it lists exactly what the core needs from outside (mem* only).
$(BUILD)/core/scanray.o: $(CORE_OBJS)
	$(Q)$(CC) $(SR_SANFLAGS) -r -nostdlib -o $@ $^

$(LIB): $(BUILD)/core/scanray.o
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/core-fx/obj/%.o: src/%.c $(wildcard include/scanray/*.h src/*.h) Makefile
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [fx] $<")
	$(Q)$(CC) $(CFLAGS) $(SR_CORE_CFLAGS) $(SR_FIXED_CFLAGS) -c -o $@ $<

# Both cores link into one CLI: every global symbol sr_X of the fixed core
# is renamed sr_fx_X (port/host/sr_fixed_api.h declares the public ones).
$(BUILD)/core-fx/scanray_fx.o: $(FX_CORE_OBJS)
	$(Q)$(CC) $(SR_SANFLAGS) -r -nostdlib -o $@.raw $^
	$(Q)$(NM) -g --defined-only $@.raw | awk '$$3 ~ /^sr_/ {print $$3, "sr_fx_" substr($$3, 4)} \
	    $$3 ~ /^__odr_asan\.sr_/ {print $$3, "__odr_asan.sr_fx_" substr($$3, 15)}' > $@.syms
	$(Q)$(OBJCOPY) --redefine-syms=$@.syms $@.raw $@

$(FX_LIB): $(BUILD)/core-fx/scanray_fx.o
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/%.o: %.c $(wildcard include/scanray/*.h port/*/*.h) Makefile
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) $(HOST_PORT_DEFS) $(HOST_PORT_CFLAGS) -Iport/host -c -o $@ $<

$(CLI): $(CLI_OBJS) $(LIB) $(FX_LIB)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(SR_SANFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJS) $(LIB) $(FX_LIB) $(HOST_PORT_LIBS) -lpthread

$(PSNR): tests/tools/sr_psnr.c
	@mkdir -p $(dir $@)
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -o $@ $< -lm

# ---- tests ------------------------------------------------------------------
UNIT_SRCS := $(filter-out tests/unit/test_fixed_ops.c,$(wildcard tests/unit/test_*.c))
UNIT_BINS := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(UNIT_SRCS))
UNIT_LIBS := $(shell $(PKG_CONFIG) --libs cmocka 2>/dev/null || echo -lcmocka)

# a unit test links the core archive and, if it tests a port, that port's
# sources (named in the test file's "// links:" line)
$(BUILD)/tests/%: tests/unit/%.c $(LIB) $(wildcard tests/unit/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) $(HOST_PORT_DEFS) -Isrc -Iport/host -Iport/linux-fb -Iport/gpiod -o $@ $< \
	    $(shell sed -n 's|^// links: ||p' $<) $(LIB) $(UNIT_LIBS) -lm

# the property test once more against the fixed core (its unrenamed object)
UNIT_BINS += $(BUILD)/tests/test_property_fx
$(BUILD)/tests/test_property_fx: tests/unit/test_property.c $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# sanitizer runtimes add their own symbols and data: the rules are checked
# on the plain build
# the fixed-point operations, always in their trapping form
UNIT_BINS += $(BUILD)/tests/test_fixed_ops_fx
$(BUILD)/tests/test_fixed_ops_fx: tests/unit/test_fixed_ops.c $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=1 -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

check-core-rules: $(LIB) $(FX_LIB)
ifeq ($(SANITIZE),1)
	@echo "core-rules: not checked in a SANITIZE=1 build (run plain 'make check')"
else
	$(Q)tests/core_rules.sh $(LIB) $(NM)
	$(Q)tests/core_rules.sh $(FX_LIB) $(NM)
endif

check-unit: $(UNIT_BINS)
	$(Q)tests/run_unit.sh "$(RUN_TARGET)" $(UNIT_BINS)

check-cli: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/cli/run.sh $(CLI) $(BUILD)/cli-tests

check-parity: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/parity/run.sh $(CLI) $(PSNR) $(BUILD)/parity

check-fixed: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/fixed/run.sh $(CLI) $(PSNR) $(BUILD)/fixed-tests

# random valid scenes, fixed point against float (tests/fixed/random.py):
# within 30 dB or refused at load with file:line:col. CI runs a bounded
# number in the ASan/UBSan + FIXED_TRAP=1 build.
N ?= 300
SEED ?= 1
check-fixed-random: $(CLI)
	$(Q)RUN_TARGET="$(RUN_TARGET)" python3 tests/fixed/random.py $(CLI) $(BUILD)/fixed-random $(N) $(SEED)

check: all check-core-rules check-unit check-cli check-fixed check-parity

# the real-kernel test: a static CLI in QEMU with vfb and gpio-sim
# (tests/vm/deps.sh installs the kernel, headers and source it needs)
check-vm:
	$(Q)$(MAKE) --no-print-directory O=$(O)/static LDFLAGS=-static $(O)/static/host/scanray
	$(Q)tests/vm/run.sh $(O)/static

# ---- fuzzing: libFuzzer over the scene parser (clang) ----------------------
FUZZ_CC ?= clang
FUZZ_SECONDS ?= 60
FUZZ_BIN := $(O)/fuzz/fuzz_parse
$(FUZZ_BIN): tests/fuzz/fuzz_parse.c $(CORE_SRCS) $(wildcard include/scanray/*.h src/*.h)
	@mkdir -p $(dir $@)
	$(Q)$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Iinclude -Isrc -o $@ tests/fuzz/fuzz_parse.c $(CORE_SRCS)

# every input the fuzzer ever crashed on stays as a regression test
check-fuzz-regressions: $(FUZZ_BIN)
	$(Q)tests/fuzz/replay.sh $(FUZZ_BIN) tests/fuzz/regressions

fuzz: $(FUZZ_BIN)
	$(Q)tests/fuzz/run.sh $(FUZZ_BIN) $(O)/fuzz $(FUZZ_SECONDS)

# ---- the accuracy-vs-time benchmark (tests/bench/README.md) ----------------
include tests/bench/bench.mk

# render a scene (the README's main command)
SCENE ?= scenes/soft_2x2.pov
W ?= 320
H ?= 240
run: $(CLI)
	@mkdir -p $(O)
	$(CLI) -W $(W) -H $(H) -o $(O)/$(basename $(notdir $(SCENE))).ppm $(SCENE)
	@if command -v pnmtopng >/dev/null; then \
	    pnmtopng $(O)/$(basename $(notdir $(SCENE))).ppm > $(O)/$(basename $(notdir $(SCENE))).png && \
	    echo "wrote $(O)/$(basename $(notdir $(SCENE))).png"; \
	else echo "wrote $(O)/$(basename $(notdir $(SCENE))).ppm"; fi

endif

clean:
	rm -rf $(O)

help:
	@sed -n '2,12p' Makefile
