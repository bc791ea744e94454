# scanray - top-level Makefile (GNU make).
#
#   make                       core archive + host CLI in $(O)/host/
#   make check                 build and run every test
#   make run SCENE=scenes/soft_2x2.pov   render a scene to $(O)/SCENE.png
#   make CROSS_COMPILE=aarch64-linux-gnu- O=build-arm64   cross build
#   make SANITIZE=1 check      ASan + UBSan build and tests
#   V=1 verbose, O=dir build directory, PORT=host|cortex-m|template|NAME (port/NAME/port.mk)
#   SR_PORTS="linux-fb gpiod"  the CLI's optional device ports (default: all)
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
# SR_CONFIG_FLAGS: the core's compile-time switches (sr_config.h), e.g.
# SR_CONFIG_FLAGS="-DSR_ENABLE_DOF=0 -DSR_MAX_LIGHTS=4"; passed to the core
# and to everything that includes its headers, so sizes always agree.
SR_CONFIG_FLAGS ?=
# -Wswitch-enum: every switch over sr_obj_type names every type, so a new
# object type is a list of compiler errors (README: "Adding an object type").
SR_CORE_CFLAGS := -std=c99 -ffreestanding $(SR_FPFLAGS) $(SR_WARN) -Wdouble-promotion $(SR_CONFIG_FLAGS) \
                  -Wswitch-enum -Iinclude -Isrc $(SR_SANFLAGS)
# Ports and tests: hosted C99 with POSIX.
SR_HOST_CFLAGS := -std=c99 -D_POSIX_C_SOURCE=200809L $(SR_FPFLAGS) $(SR_WARN) $(SR_CONFIG_FLAGS) \
                  -Iinclude $(SR_SANFLAGS)

CORE_SRCS := $(filter-out src/real_fixed.c,$(wildcard src/*.c))
# The fixed-point core: the same sources with SR_FIXED=1. -Wfloat-conversion
# catches a double constant that slipped past SR_R(). FIXED_TRAP=1 makes
# every checked fixed-point operation trap on overflow (the debug build).
SR_FIXED_CFLAGS := -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Wfloat-conversion
FX_CORE_SRCS := $(CORE_SRCS) src/real_fixed.c

BUILD := $(O)/$(PORT)

# ---- ports: PORT=NAME builds port/NAME/port.mk's targets instead of the host's
# (a new port is a new folder: port/template/ is one to copy). The port.mk
# sees everything defined above (CORE_SRCS, SR_CORE_CFLAGS, BUILD, Q ...).
ifneq ($(PORT),host)
ifeq ($(wildcard port/$(PORT)/port.mk),)
$(error PORT=$(PORT): there is no port/$(PORT)/port.mk (ports: host $(patsubst port/%/port.mk,%,$(wildcard port/*/port.mk))))
endif
include port/$(PORT)/port.mk
else

# ---- host -------------------------------------------------------------------
# port/common/: what every port shares (pixel formats, error messages).
HOST_PORT_SRCS := port/common/sr_pixfmt.c port/common/sr_errf.c
HOST_PORT_CFLAGS := -Iport/common
HOST_PORT_LIBS :=
HOST_PORT_DEFS :=
# The CLI's optional device ports, each a port/NAME/module.mk that appends
# to HOST_PORT_*: linux-fb (--fb) and gpiod (--leds). SR_PORTS picks them
# (default: every folder that has one), e.g. `make SR_PORTS=gpiod` builds
# without the framebuffer; a port left out (or its folder deleted) makes
# its option say that it was not built.
SR_PORTS ?= $(patsubst port/%/module.mk,%,$(wildcard port/*/module.mk))
$(foreach p,$(SR_PORTS),$(if $(wildcard port/$(p)/module.mk),,$(error SR_PORTS: there is no port/$(p)/module.mk)))
include $(foreach p,$(SR_PORTS),port/$(p)/module.mk)
# PNG output of the CLI through libpng (optional, like the LED port)
-include port/host/png.mk

CORE_OBJS := $(patsubst src/%.c,$(BUILD)/core/obj/%.o,$(CORE_SRCS))
LIB := $(BUILD)/libscanray.a
FX_CORE_OBJS := $(patsubst src/%.c,$(BUILD)/core-fx/obj/%.o,$(FX_CORE_SRCS))
FX_LIB := $(BUILD)/libscanray_fixed.a
CLI_SRCS := $(wildcard port/host/*.c) $(HOST_PORT_SRCS)
CLI_OBJS := $(patsubst %.c,$(BUILD)/%.o,$(CLI_SRCS))
CLI := $(BUILD)/scanray
PSNR := $(BUILD)/sr_psnr

.PHONY: all check check-variants check-unit check-cli check-parity check-core-rules check-fixed check-fixed-random check-vm check-fuzz-regressions fuzz clean run help
all: $(LIB) $(FX_LIB) $(CLI)

$(BUILD)/core/obj/%.o: src/%.c $(wildcard include/scanray/*.h src/*.h) Makefile
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CFLAGS) $(SR_CORE_CFLAGS) -c -o $@ $<

# The public API: every function declared (not static) in include/scanray/.
# The archives export these names and nothing else (check-core-rules).
SR_PUBLIC_SYMS := $(BUILD)/public.syms
$(SR_PUBLIC_SYMS): $(wildcard include/scanray/*.h) Makefile
	@mkdir -p $(dir $@)
	$(Q)grep -hE '^[a-z][a-z0-9_ ]*[ *]sr_[a-z0-9_]+\(' include/scanray/*.h | grep -v '^static' | \
	    sed -E 's/^[^(]*[ *](sr_[a-z0-9_]+)\(.*/\1/' | sort -u > $@

# The archive holds one relocatable object linked from all core objects, so
# `nm -u` on it lists exactly what the core needs from outside (mem* only).
# Internal symbols are made local after the partial link; the unit tests,
# which call internals, link the unlocalised .raw object.
$(BUILD)/core/scanray.o.raw: $(CORE_OBJS)
	$(Q)$(CC) $(SR_SANFLAGS) -r -nostdlib -o $@ $^
$(BUILD)/core/scanray.o: $(BUILD)/core/scanray.o.raw $(SR_PUBLIC_SYMS)
	$(Q)$(OBJCOPY) --keep-global-symbols=$(SR_PUBLIC_SYMS) $< $@

$(LIB): $(BUILD)/core/scanray.o
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/core-fx/obj/%.o: src/%.c $(wildcard include/scanray/*.h src/*.h) Makefile
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [fx] $<")
	$(Q)$(CC) $(CFLAGS) $(SR_CORE_CFLAGS) $(SR_FIXED_CFLAGS) -c -o $@ $<

# Both cores link into one CLI: the fixed core's internal symbols are made
# local and each public sr_X is renamed sr_fx_X (port/host/sr_fixed_api.h
# declares them).
$(BUILD)/core-fx/scanray_fx.o: $(FX_CORE_OBJS) $(SR_PUBLIC_SYMS)
	$(Q)$(CC) $(SR_SANFLAGS) -r -nostdlib -o $@.raw $(FX_CORE_OBJS)
	$(Q)$(OBJCOPY) --keep-global-symbols=$(SR_PUBLIC_SYMS) $@.raw $@.pub
	$(Q)$(NM) -g --defined-only $@.pub | awk '$$3 ~ /^sr_/ {print $$3, "sr_fx_" substr($$3, 4)}' > $@.syms
	$(Q)$(OBJCOPY) --redefine-syms=$@.syms $@.pub $@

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
UNIT_SRCS := $(filter-out tests/unit/test_fixed_ops.c tests/unit/test_fixed_prims.c,$(wildcard tests/unit/test_*.c))
UNIT_BINS := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(UNIT_SRCS))
UNIT_LIBS := $(shell $(PKG_CONFIG) --libs cmocka 2>/dev/null || echo -lcmocka)

# a unit test links the core archive and, if it tests a port, that port's
# sources (named in the test file's "// links:" line)
# (the port sources are prerequisites too: touching one rebuilds its test)
sr_unit_links = $(shell sed -n 's|^// links: ||p' $(1))
# a test that links an optional port's files (port/NAME/...) is built only
# when SR_PORTS has NAME
sr_unit_ports = $(filter-out host common,$(foreach f,$(filter port/%,$(call sr_unit_links,$(1))),$(word 2,$(subst /, ,$(f)))))
UNIT_SRCS := $(foreach t,$(UNIT_SRCS),$(if $(filter-out $(SR_PORTS),$(call sr_unit_ports,$(t))),,$(t)))
UNIT_BINS := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(UNIT_SRCS))
.SECONDEXPANSION:
$(BUILD)/tests/%: tests/unit/%.c $(BUILD)/core/scanray.o.raw $(wildcard tests/unit/*.h) \
                  $$(call sr_unit_links,tests/unit/$$*.c) $(wildcard port/*/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) $(HOST_PORT_DEFS) -Isrc -Iport/host -Iport/common -Iport/linux-fb -Iport/gpiod -o $@ $< \
	    $(shell sed -n 's|^// links: ||p' $<) $(BUILD)/core/scanray.o.raw $(UNIT_LIBS) -lm

# the property test once more against the fixed core (its unrenamed object)
UNIT_BINS += $(BUILD)/tests/test_property_fx
$(BUILD)/tests/test_property_fx: tests/unit/test_property.c $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# the functions test once more against the fixed core (its bar is Q16.16's)
UNIT_BINS += $(BUILD)/tests/test_func_fx
$(BUILD)/tests/test_func_fx: tests/unit/test_func.c $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# the transforms test once more against the fixed core (Q16.16 tolerances)
UNIT_BINS += $(BUILD)/tests/test_transform_fx
$(BUILD)/tests/test_transform_fx: tests/unit/test_transform.c $(BUILD)/core-fx/scanray_fx.o $(wildcard tests/unit/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# the sr_worker contract: worker_app.c built with other -D flags than the
# core (as a careless application would be), against the public archive
UNIT_SRCS := $(filter-out tests/unit/test_worker_layout.c,$(UNIT_SRCS))
UNIT_BINS := $(filter-out $(BUILD)/tests/test_worker_layout,$(UNIT_BINS)) $(BUILD)/tests/test_worker_layout
SR_WORKER_APPS := lights:-USR_MAX_LIGHTS:-DSR_MAX_LIGHTS=15 noarea:-USR_ENABLE_AREA_LIGHTS:-DSR_ENABLE_AREA_LIGHTS=0 \
                  adaptive:-USR_MAX_ADAPTIVE_SIZE:-DSR_MAX_ADAPTIVE_SIZE=17
$(BUILD)/tests/test_worker_layout: tests/unit/test_worker_layout.c tests/unit/worker_app.c tests/unit/worker_app.h \
                                   $(LIB) $(wildcard include/scanray/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(foreach a,$(SR_WORKER_APPS),$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) $(subst :, ,$(wordlist 2,3,$(subst :, ,$(a)))) \
	    -DSR_APP=app_$(firstword $(subst :, ,$(a))) -c -o $@.$(firstword $(subst :, ,$(a))).o tests/unit/worker_app.c &&) true
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -o $@ $< $(foreach a,$(SR_WORKER_APPS),$@.$(firstword $(subst :, ,$(a))).o) \
	    $(LIB) $(UNIT_LIBS)

# the adaptive focal-blur test once more against the fixed core
# the scalar grid's culling in fixed point too (hostspeed)
UNIT_BINS += $(BUILD)/tests/test_shadow_cull_fx
$(BUILD)/tests/test_shadow_cull_fx: tests/unit/test_shadow_cull.c $(BUILD)/core-fx/scanray_fx.o $(wildcard tests/unit/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

UNIT_BINS += $(BUILD)/tests/test_blur_fx
$(BUILD)/tests/test_blur_fx: tests/unit/test_blur.c $(BUILD)/core-fx/scanray_fx.o $(wildcard tests/unit/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# the pattern functions once more against the fixed core
UNIT_BINS += $(BUILD)/tests/test_pattern_fx
$(BUILD)/tests/test_pattern_fx: tests/unit/test_pattern.c $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# the noise (src/noise.c) once more against the fixed core
UNIT_BINS += $(BUILD)/tests/test_noise_fx
$(BUILD)/tests/test_noise_fx: tests/unit/test_noise.c $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# compiled scenes (sr_compile, sr_create_from_blob) once more against the fixed core
UNIT_BINS += $(BUILD)/tests/test_blob_fx
$(BUILD)/tests/test_blob_fx: tests/unit/test_blob.c $(BUILD)/core-fx/scanray_fx.o $(wildcard tests/unit/*.h)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  TEST    $@")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -DSR_FIXED=1 -DSR_FIXED_TRAP=$(FIXED_TRAP) -Isrc -o $@ $< \
	    $(BUILD)/core-fx/scanray_fx.o.raw $(UNIT_LIBS) -lm

# fixed point's division and square root against their references
UNIT_BINS += $(BUILD)/tests/test_fixed_prims_fx
$(BUILD)/tests/test_fixed_prims_fx: tests/unit/test_fixed_prims.c $(BUILD)/core-fx/scanray_fx.o src/fixed_arith.h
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
	$(Q)tests/core_rules.sh $(LIB) $(NM) $(SR_PUBLIC_SYMS)
	$(Q)tests/core_rules.sh $(FX_LIB) $(NM) $(SR_PUBLIC_SYMS) sr_fx_
	$(Q)tests/core_rules.sh $(SR_INSTALL_FX_LIB) $(NM) $(SR_PUBLIC_SYMS)
endif

check-unit: $(UNIT_BINS)
	$(Q)tests/run_unit.sh "$(RUN_TARGET)" $(UNIT_BINS)

check-cli: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/cli/run.sh $(CLI) $(BUILD)/cli-tests
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/cli/output_safety.sh $(CLI) $(BUILD)/cli-tests

check-parity: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/parity/run.sh $(CLI) $(PSNR) $(BUILD)/parity

check-fixed: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/fixed/run.sh $(CLI) $(PSNR) $(BUILD)/fixed-tests

# single-feature variants of one base scene against POV-Ray at 160x120
# (tests/parity/gen.py; POV-Ray renders cached in PARITY_CACHE)
.PHONY: check-parity-gen
check-parity-gen: $(CLI) $(PSNR)
	$(Q)RUN_TARGET="$(RUN_TARGET)" python3 tests/parity/gen.py $(CLI) $(PSNR) $(BUILD)/parity-gen

check: all check-core-rules check-unit check-cli check-fixed check-parity check-parity-gen

# the frame's work known at load (src/plan.c): counted rays never above the
# worst case, budgets, the cap on a hostile scene, --budget-ms reproduced
.PHONY: check-budget
check-budget: $(CLI)
	$(Q)python3 tests/budget/run.py $(CLI) $(BUILD)/budget-tests
check: check-budget

# the CLI with an optional device port left out (SR_PORTS): it builds, renders
# the same bytes, and its --fb / --leds says the port was not built
# (tests/ports/optional.sh; two more CLI builds in $(O)/ports-*)
.PHONY: check-ports-optional
check-ports-optional: $(CLI)
	$(Q)$(MAKE) --no-print-directory O=$(O)/ports-nofb SR_PORTS=gpiod $(O)/ports-nofb/$(PORT)/scanray
	$(Q)$(MAKE) --no-print-directory O=$(O)/ports-noleds SR_PORTS=linux-fb $(O)/ports-noleds/$(PORT)/scanray
	$(Q)RUN_TARGET="$(RUN_TARGET)" tests/ports/optional.sh $(CLI) $(O)/ports-nofb/$(PORT)/scanray \
	    $(O)/ports-noleds/$(PORT)/scanray $(BUILD)/ports-tests
check: check-ports-optional

# a new sr_obj_type value is a list of compiler errors, and README's
# "Adding an object type" is that list (tests/object_types.sh)
.PHONY: check-object-types
check-object-types:
	$(Q)tests/object_types.sh $(CC)
check: check-object-types

# every SR_ENABLE_* combination built with -Werror and compared with the
# full build scene by scene (CI runs it; about 7 builds)
check-variants: $(CLI)
	$(Q)tests/variants/run.sh $(CLI) $(O)/variants

# random valid scenes, fixed point against float (tests/fixed/random.py):
# within 30 dB or refused at load with file:line:col. CI runs a bounded
# number in the ASan/UBSan + FIXED_TRAP=1 build.
N ?= 300
SEED ?= 1
check-fixed-random: $(CLI)
	$(Q)RUN_TARGET="$(RUN_TARGET)" python3 tests/fixed/random.py $(CLI) $(BUILD)/fixed-random $(N) $(SEED)


# the real-kernel test: a static CLI in QEMU with vfb and gpio-sim
# (tests/vm/deps.sh installs the kernel, headers and source it needs)
check-vm:
	$(Q)$(MAKE) --no-print-directory O=$(O)/static LDFLAGS=-static $(O)/static/host/scanray
	$(Q)tests/vm/run.sh $(O)/static

# ---- fuzzing: libFuzzer over the scene parser (clang) ----------------------
FUZZ_CC ?= clang
FUZZ_SECONDS ?= 60
FUZZ_BIN := $(O)/fuzz/fuzz_parse
# the parse-work bounds scaled down for the fuzzer, so an endless #while
# ends in milliseconds under ASan (the bounds' own tests: tests/unit/test_flow.c)
SR_FUZZ_LIMITS := -DSR_MAX_PARSE_TOKENS=200000 -DSR_MAX_LOOP_PASSES=20000
$(FUZZ_BIN): tests/fuzz/fuzz_parse.c $(CORE_SRCS) $(wildcard include/scanray/*.h src/*.h)
	@mkdir -p $(dir $@)
	$(Q)$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    $(SR_FUZZ_LIMITS) -Iinclude -Isrc -o $@ tests/fuzz/fuzz_parse.c $(CORE_SRCS)

# every input the fuzzer ever crashed on stays as a regression test
check-fuzz-regressions: $(FUZZ_BIN)
	$(Q)tests/fuzz/replay.sh $(FUZZ_BIN) tests/fuzz/regressions

fuzz: $(FUZZ_BIN)
	$(Q)tests/fuzz/run.sh $(FUZZ_BIN) $(O)/fuzz $(FUZZ_SECONDS)

# compiled scenes: libFuzzer over sr_create_from_blob, one target per math,
# seeded with the bundled scenes compiled by the CLI (tests/fuzz/blob_seeds.sh)
FUZZ_BLOB_BIN := $(O)/fuzz/fuzz_blob
FUZZ_BLOB_FX_BIN := $(O)/fuzz/fuzz_blob_fx
$(FUZZ_BLOB_BIN): tests/fuzz/fuzz_blob.c $(CORE_SRCS) $(wildcard include/scanray/*.h src/*.h)
	@mkdir -p $(dir $@)
	$(Q)$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Iinclude -Isrc -o $@ tests/fuzz/fuzz_blob.c $(CORE_SRCS)
$(FUZZ_BLOB_FX_BIN): tests/fuzz/fuzz_blob.c $(FX_CORE_SRCS) $(wildcard include/scanray/*.h src/*.h)
	@mkdir -p $(dir $@)
	$(Q)$(FUZZ_CC) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -DSR_FIXED=1 -Iinclude -Isrc -o $@ tests/fuzz/fuzz_blob.c $(FX_CORE_SRCS)
.PHONY: fuzz-blob check-fuzz-blob-regressions
check-fuzz-blob-regressions: $(FUZZ_BLOB_BIN) $(FUZZ_BLOB_FX_BIN)
	$(Q)tests/fuzz/replay.sh $(FUZZ_BLOB_BIN) tests/fuzz/regressions-blob
	$(Q)tests/fuzz/replay.sh $(FUZZ_BLOB_FX_BIN) tests/fuzz/regressions-blob
check-fuzz-regressions: check-fuzz-blob-regressions
fuzz-blob: $(FUZZ_BLOB_BIN) $(FUZZ_BLOB_FX_BIN) $(CLI)
	$(Q)tests/fuzz/blob_seeds.sh $(CLI) $(O)/fuzz/blob-seeds
	$(Q)SR_FUZZ_SEEDS=$(O)/fuzz/blob-seeds tests/fuzz/run.sh $(FUZZ_BLOB_BIN) $(O)/fuzz/blob $(FUZZ_SECONDS)
	$(Q)SR_FUZZ_SEEDS=$(O)/fuzz/blob-seeds tests/fuzz/run.sh $(FUZZ_BLOB_FX_BIN) $(O)/fuzz/blob-fx $(FUZZ_SECONDS)
fuzz: fuzz-blob

# ---- the accuracy-vs-time benchmark (tests/bench/README.md) ----------------
include tests/bench/bench.mk

# ---- install: make install [PREFIX=/usr/local] [DESTDIR=] ------------------
# The CLI, the public headers (include/scanray/), the float core
# libscanray.a and the fixed-point core libscanray_fixed.a, their pkg-config
# files scanray.pc and scanray-fixed.pc, the man page and the scenes
# (share/scanray/scenes/). The installed fixed-point core keeps the API's
# own names (sr_create ...; scanray-fixed.pc adds -DSR_FIXED=1): a program
# links one core or the other. (The build tree's libscanray_fixed.a is the
# CLI's copy, renamed sr_fx_* so both cores fit in one program.)
# LIBDIR is PREFIX/lib; with CROSS_COMPILE it is Debian's multiarch
# PREFIX/lib/TRIPLET (LIBDIR=PREFIX/lib for a plain sysroot). The .pc files
# hold PREFIX and LIBDIR, never DESTDIR: for a sysroot install, point
# PKG_CONFIG_SYSROOT_DIR at the sysroot.
PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
INCLUDEDIR ?= $(PREFIX)/include
LIBDIR ?= $(if $(CROSS_COMPILE),$(PREFIX)/lib/$(CROSS_TRIPLET),$(PREFIX)/lib)
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
MANDIR ?= $(PREFIX)/share/man
DATADIR ?= $(PREFIX)/share/scanray
INSTALL ?= install
SR_VERSION := $(shell sed -n 's/^\#define SR_VERSION_STRING "\(.*\)"$$/\1/p' include/scanray/scanray.h)
SR_PUBLIC_HEADERS := $(wildcard include/scanray/*.h)
SR_SCENES := $(wildcard scenes/*.pov)
SR_INSTALL_FX_LIB := $(BUILD)/install/libscanray_fixed.a

# the installed fixed-point archive is checked by the core rules too
check-core-rules: $(SR_INSTALL_FX_LIB)
$(SR_INSTALL_FX_LIB): $(BUILD)/core-fx/scanray_fx.o
	@mkdir -p $(dir $@)
	$(Q)cp $(BUILD)/core-fx/scanray_fx.o.pub $(BUILD)/install/scanray_fixed.o
	$(Q)rm -f $@ && $(AR) rcs $@ $(BUILD)/install/scanray_fixed.o

# a path under PREFIX is written ${prefix}/... so the .pc stays relocatable
sr_pc_dir = $(patsubst $(PREFIX)/%,$${prefix}/%,$(1))
# $(call sr_pc,NAME,LIB,MATH,DEFS): port/host/scanray.pc.in filled in, on stdout
sr_pc = sed -e 's|@NAME@|$(1)|g' -e 's|@LIB@|$(2)|g' -e 's|@MATH@|$(3)|g' -e 's|@DEFS@|$(4)|g' \
            -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@INCLUDEDIR@|$(call sr_pc_dir,$(INCLUDEDIR))|g' \
            -e 's|@LIBDIR@|$(call sr_pc_dir,$(LIBDIR))|g' -e 's|@VERSION@|$(SR_VERSION)|g' \
            port/host/scanray.pc.in

.PHONY: install uninstall check-install
install: $(LIB) $(SR_INSTALL_FX_LIB) $(CLI)
	@$(if $(Q),echo "  INSTALL $(DESTDIR)$(PREFIX)")
	$(Q)$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(INCLUDEDIR)/scanray $(DESTDIR)$(LIBDIR) \
	    $(DESTDIR)$(PKGCONFIGDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(DATADIR)/scenes
	$(Q)$(INSTALL) -m 755 $(CLI) $(DESTDIR)$(BINDIR)/scanray
	$(Q)$(INSTALL) -m 644 $(SR_PUBLIC_HEADERS) $(DESTDIR)$(INCLUDEDIR)/scanray/
	$(Q)$(INSTALL) -m 644 $(LIB) $(SR_INSTALL_FX_LIB) $(DESTDIR)$(LIBDIR)/
	$(Q)$(call sr_pc,scanray,scanray,float,) > $(BUILD)/install/scanray.pc
	$(Q)$(call sr_pc,scanray-fixed,scanray_fixed,Q16.16 fixed point,-DSR_FIXED=1) > $(BUILD)/install/scanray-fixed.pc
	$(Q)$(INSTALL) -m 644 $(BUILD)/install/scanray.pc $(BUILD)/install/scanray-fixed.pc $(DESTDIR)$(PKGCONFIGDIR)/
	$(Q)$(INSTALL) -m 644 port/host/scanray.1 $(DESTDIR)$(MANDIR)/man1/scanray.1
	$(Q)$(INSTALL) -m 644 $(SR_SCENES) $(DESTDIR)$(DATADIR)/scenes/

# removes exactly what install wrote, then scanray's own directories if empty
uninstall:
	@$(if $(Q),echo "  UNINSTALL $(DESTDIR)$(PREFIX)")
	$(Q)rm -f $(DESTDIR)$(BINDIR)/scanray \
	    $(addprefix $(DESTDIR)$(INCLUDEDIR)/scanray/,$(notdir $(SR_PUBLIC_HEADERS))) \
	    $(DESTDIR)$(LIBDIR)/libscanray.a $(DESTDIR)$(LIBDIR)/libscanray_fixed.a \
	    $(DESTDIR)$(PKGCONFIGDIR)/scanray.pc $(DESTDIR)$(PKGCONFIGDIR)/scanray-fixed.pc \
	    $(DESTDIR)$(MANDIR)/man1/scanray.1 \
	    $(addprefix $(DESTDIR)$(DATADIR)/scenes/,$(notdir $(SR_SCENES)))
	$(Q)rmdir $(DESTDIR)$(INCLUDEDIR)/scanray $(DESTDIR)$(DATADIR)/scenes $(DESTDIR)$(DATADIR) 2>/dev/null || true

# install into a temporary DESTDIR, build the README's embedding example
# against it with pkg-config alone, run it, check the man page, uninstall
# (tests/install/run.sh). A sanitizer build's archives need the sanitizer
# runtime: the example gets the same -fsanitize flags.
check-install: $(LIB) $(SR_INSTALL_FX_LIB) $(CLI)
	$(Q)MAKE="$(MAKE)" CC="$(CC)" RUN_TARGET="$(RUN_TARGET)" SR_EXTRA_CFLAGS="$(SR_SANFLAGS)" \
	    PREFIX="$(PREFIX)" BINDIR="$(BINDIR)" INCLUDEDIR="$(INCLUDEDIR)" LIBDIR="$(LIBDIR)" \
	    PKGCONFIGDIR="$(PKGCONFIGDIR)" MANDIR="$(MANDIR)" DATADIR="$(DATADIR)" \
	    tests/install/run.sh $(BUILD)/install-tests
check: check-install

# render a scene (the README's main command)
# as PNG through the CLI itself; a CLI built without libpng writes PPM
RUN_EXT := $(if $(filter 1,$(SR_PNG)),png,ppm)
SCENE ?= scenes/soft_2x2.pov
W ?= 320
H ?= 240
run: $(CLI)
	@mkdir -p $(O)
	$(CLI) -W $(W) -H $(H) -o $(O)/$(basename $(notdir $(SCENE))).$(RUN_EXT) $(SCENE)
	@echo "wrote $(O)/$(basename $(notdir $(SCENE))).$(RUN_EXT)"

endif

clean:
	rm -rf $(O)

help:
	@sed -n '2,12p' Makefile
