# port/cortex-m/port.mk - bare-metal images for QEMU's MPS2 boards.
#
# Included by the top-level Makefile when PORT=cortex-m (it provides O,
# BUILD=$(O)/cortex-m, Q, V, CFLAGS, SR_CORE_CFLAGS, SR_FPFLAGS, SR_WARN,
# CORE_SRCS).
#
#   make PORT=cortex-m                 the three images below
#   make PORT=cortex-m check           run them under QEMU, compare with the host CLI
#   make PORT=cortex-m size            flash / RAM / stack of each image
#   make PORT=cortex-m size-features   flash with each SR_ENABLE_* compiled out
#   make PORT=cortex-m cycles          instructions per pixel, fixed vs soft-float (-icount)
#   make PORT=cortex-m run             render once with the M3 image into $(BUILD)/run/
#
#   $(BUILD)/scanray.elf               Cortex-M3 (mps2-an385), fixed-point core
#   $(BUILD)/scanray-m3-softfloat.elf  Cortex-M3, float core in soft-float
#   $(BUILD)/scanray-m4f.elf           Cortex-M4F (mps2-an386), float core on the FPU
#   $(BUILD)/scanray-compiled.elf      Cortex-M3, fixed point, no parser: the scene
#                                      compiled by the host (scanray --compile)
#   $(BUILD)/scanray-m0.elf            Cortex-M0 (ARMv6-M) build of the fixed-point core, run on
#                                      mps2-an385 (ARMv6-M code runs unchanged on the M3 model):
#                                      for `cycles` and `check` until a real M0 board port replaces it
#
# Knobs: SR_CM_SCENE, SR_CM_W, SR_CM_H (the embedded scene and image size),
# SR_CM_BLOCK (the core's memory block, bytes), SR_CM_STACK (stack bytes),
# SR_CM_CONFIG (extra -D for core and port, e.g. -DSR_MAX_ADAPTIVE_SIZE=17),
# SR_CM_UNSUPPORTED_KEYWORDS, SR_CM_MESSAGES (0: the core without them),
# SR_CM_TIMEOUT (seconds per QEMU run), SR_CM_OPT (-Os), SR_CM_LTO (-flto
# ...; empty: no LTO), QEMU_SYSTEM_ARM, HOSTCC.
# CROSS_COMPILE defaults to arm-none-eabi-; CC= on the command line wins.

SR_CM := port/cortex-m

.DEFAULT_GOAL := all

SR_CM_CROSS := $(if $(CROSS_COMPILE),$(CROSS_COMPILE),arm-none-eabi-)
ifeq ($(origin CC),command line)
SR_CM_CC := $(CC)
else
SR_CM_CC := $(SR_CM_CROSS)gcc
endif
SR_CM_NM := $(SR_CM_CROSS)nm
SR_CM_SIZE := $(SR_CM_CROSS)size
QEMU_SYSTEM_ARM ?= qemu-system-arm
HOSTCC ?= cc

SR_CM_SCENE ?= scenes/soft_2x2.pov
SR_CM_W ?= 160
SR_CM_H ?= 120
SR_CM_BLOCK ?= 4096
# the float images' parse needs a little more (sr_memory_used() 4 208 for soft_2x2)
SR_CM_BLOCK_m3-softfloat ?= 4608
SR_CM_BLOCK_m4f ?= 4608
SR_CM_STACK ?= 8192
SR_CM_CONFIG ?=
SR_CM_TIMEOUT ?= 600

# The M3 image uses the fixed-point core as soon as it exists.
SR_CM_HAVE_FIXED := $(if $(wildcard src/real_fixed.c),1,0)
ifeq ($(SR_CM_HAVE_FIXED),1)
SR_CM_M3_MATH := -DSR_FIXED=1 -Wfloat-conversion
SR_CM_M3_SRCS := src/real_fixed.c
SR_CM_M3_KIND := fixed
else
SR_CM_M3_MATH := -DSR_FIXED=0
SR_CM_M3_SRCS :=
SR_CM_M3_KIND := float
endif

# The core's optional tables on a board (include/scanray/sr_config.h):
# colors.inc stays (every bundled scene includes it); the 331 names of
# POV-Ray's keywords outside the subset are left out (such a word reads as an
# identifier: the scene still fails at its line:col, "unknown keyword" or
# "undeclared identifier" where the host says "unsupported keyword"); so are
# the words of the parser's messages (an error keeps its status and
# line:col: "FILE:LINE:COL: syntax error (message compiled out, ...)"; the
# host CLI prints the full message for the same scene).
# SR_CM_UNSUPPORTED_KEYWORDS=1 / SR_CM_MESSAGES=1 put them back.
SR_CM_UNSUPPORTED_KEYWORDS ?= 0
SR_CM_MESSAGES ?= 0
SR_CM_BOARD_CONFIG := -DSR_ENABLE_UNSUPPORTED_KEYWORDS=$(SR_CM_UNSUPPORTED_KEYWORDS) \
                      -DSR_ENABLE_MESSAGES=$(SR_CM_MESSAGES)

SR_CM_CPU_M3 := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
SR_CM_CPU_M4F := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
SR_CM_CPU_M0 := -mcpu=cortex-m0 -mthumb -mfloat-abi=soft

# port/common/ holds what bare-metal ports share: semihosting and mem*
SR_CM_PORT_SRCS := $(SR_CM)/startup.c $(SR_CM)/main.c port/common/sr_semihost.c \
                   $(SR_CM)/sr_cycles.c port/common/sr_mem.c
SR_CM_LDS := $(SR_CM)/mps2.ld
# every setting that changes an image's bytes
SR_CM_DEFS = -DSR_CM_WIDTH=$(SR_CM_W) -DSR_CM_HEIGHT=$(SR_CM_H) -DSR_CM_BLOCK_SIZE=$(SR_CM_BLOCK) \
             -DSR_CM_SCENE_NAME='"$(notdir $(SR_CM_SCENE))"' $(SR_CM_CONFIG)
# Size-optimised by default (measured on the M3 fixed image, port/cortex-m/README.md):
# -Os, and link-time optimisation of the core (one partition: the smallest and
# the same code whatever the machine's job count). Without
# -fno-inline-functions-called-once LTO folds the shading chain into sr_trace
# and the stack's high-water mark passes 8 KB; with it the mark is -Os's. The
# port's objects are left out of LTO: the mem* the compiler calls and the
# handlers the vector table names must survive as ordinary symbols.
# SR_CM_OPT=-O2 SR_CM_LTO= builds as before.
SR_CM_OPT ?= -Os
SR_CM_LTO ?= -flto -flto-partition=one -fno-inline-functions-called-once
SR_CM_CFLAGS := -ffunction-sections -fdata-sections -MMD -MP
SR_CM_LDFLAGS = -nostdlib -Wl,--gc-sections -Wl,--defsym,__stack_size=$(SR_CM_STACK) -Wl,-T,$(SR_CM_LDS)
# an image's own stack size where it needs more (SR_CM_STACK_<variant>)
# an image's own block: SR_CM_BLOCK_<image> if set (like SR_CM_STACK_<image>)
SR_CM_DEFS_FOR = $(subst -DSR_CM_BLOCK_SIZE=$(SR_CM_BLOCK) ,-DSR_CM_BLOCK_SIZE=$(or $(SR_CM_BLOCK_$(1)),$(SR_CM_BLOCK)) ,$(SR_CM_DEFS))
SR_CM_LDFLAGS_FOR = $(subst __stack_size=$(SR_CM_STACK),__stack_size=$(or $(SR_CM_STACK_$(1)),$(SR_CM_STACK)),$(SR_CM_LDFLAGS))
# ARMv6-M keeps fewer values in registers: the M0 build's deepest frame
# chain is ~9.7 KB on soft_2x2 (6.8 KB on the M3)
SR_CM_STACK_m0 ?= 12288

# $(call SR_CM_STAMP,file,variable): write the variable's value to file
# unless the file holds it already (the name, not the value, is passed:
# flags such as -Wl,--gc-sections carry commas)
define SR_CM_STAMP
ifneq ($$(strip $$(file <$(1))),$$(strip $$($(2))))
$$(shell mkdir -p $(dir $(1)))
$$(file >$(1),$$(strip $$($(2))))
endif
endef

# $(call SR_CM_IMAGE,variant,image,cpu flags,core flags,extra core sources[,embedded file])
# compiles the core and the port into $(BUILD)/variant/ and links the image;
# the embedded file is the scene text unless given (a compiled scene).
# Its flags are kept in $(BUILD)/variant/*.flags, each rewritten when it
# changes, so SR_CM_BLOCK=... or SR_CM_STACK=... on the command line rebuilds
# just what it affects (core objects, port objects, the link).
define SR_CM_IMAGE
SR_CM_CORE_OBJS_$(1) := $(patsubst %.c,$(BUILD)/$(1)/%.o,$(CORE_SRCS) $(5))
SR_CM_PORT_OBJS_$(1) := $(patsubst %.c,$(BUILD)/$(1)/%.o,$(SR_CM_PORT_SRCS)) $(BUILD)/$(1)/scene.o
SR_CM_OBJS_$(1) := $$(SR_CM_CORE_OBJS_$(1)) $$(SR_CM_PORT_OBJS_$(1))
SR_CM_CORE_FLAGS_$(1) := $(SR_CM_CC) $(CFLAGS) $(SR_CM_OPT) $(SR_CM_LTO) $(SR_CORE_CFLAGS) $(3) $(4) $(SR_CM_CFLAGS) $(SR_CM_CONFIG)
SR_CM_PORT_FLAGS_$(1) := $(call SR_CM_DEFS_FOR,$(1)) $(SR_CM_SCENE)
SR_CM_LINK_FLAGS_$(1) := $(SR_CM_OPT) $(SR_CM_LTO) $(call SR_CM_LDFLAGS_FOR,$(1))
$$(eval $$(call SR_CM_STAMP,$(BUILD)/$(1)/core.flags,SR_CM_CORE_FLAGS_$(1)))
$$(eval $$(call SR_CM_STAMP,$(BUILD)/$(1)/port.flags,SR_CM_PORT_FLAGS_$(1)))
$$(eval $$(call SR_CM_STAMP,$(BUILD)/$(1)/link.flags,SR_CM_LINK_FLAGS_$(1)))
$$(SR_CM_OBJS_$(1)): $(BUILD)/$(1)/core.flags
$$(SR_CM_PORT_OBJS_$(1)): $(BUILD)/$(1)/port.flags

$(BUILD)/$(1)/src/%.o: src/%.c $(SR_CM)/port.mk
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(SR_CM_CC) $$(CFLAGS) $$(SR_CM_OPT) $$(SR_CM_LTO) $$(SR_CORE_CFLAGS) $(3) $(4) $$(SR_CM_CFLAGS) $$(SR_CM_CONFIG) -c -o $$@ $$<

# the port: same config as the core (it reports sizeof(sr_worker)); the
# mem* loops must stay loops
$(BUILD)/$(1)/port/%.o: port/%.c $(SR_CM)/port.mk
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(SR_CM_CC) $$(CFLAGS) $$(SR_CM_OPT) $$(SR_CORE_CFLAGS) -I$(SR_CM) -Iport/common $(3) $(4) $$(SR_CM_CFLAGS) $$(call SR_CM_DEFS_FOR,$(1)) \
	    -fno-tree-loop-distribute-patterns -c -o $$@ $$<

$(BUILD)/$(1)/scene.o: $(SR_CM)/scene.S $(if $(6),$(6),$(SR_CM_SCENE)) $(SR_CM)/port.mk
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  AS      $$@")
	$$(Q)$$(SR_CM_CC) $(3) -DSR_CM_SCENE='"$(if $(6),$(6),$(SR_CM_SCENE))"' -c -o $$@ $$<

$(2): $$(SR_CM_OBJS_$(1)) $(SR_CM_LDS) $(BUILD)/$(1)/link.flags
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  LD      $$@")
	$$(Q)$$(SR_CM_CC) $(3) $$(CFLAGS) $$(SR_CM_OPT) $$(SR_CM_LTO) $$(call SR_CM_LDFLAGS_FOR,$(1)) -Wl,-Map,$$(@:.elf=.map) \
	    -o $$@ $$(SR_CM_OBJS_$(1)) -lgcc

-include $$(SR_CM_OBJS_$(1):.o=.d)
endef

SR_CM_ELF := $(BUILD)/scanray.elf
SR_CM_ELF_SOFT := $(BUILD)/scanray-m3-softfloat.elf
SR_CM_ELF_M4F := $(BUILD)/scanray-m4f.elf
$(eval $(call SR_CM_IMAGE,m3,$(SR_CM_ELF),$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) $(SR_CM_BOARD_CONFIG),$(SR_CM_M3_SRCS)))
$(eval $(call SR_CM_IMAGE,m3-softfloat,$(SR_CM_ELF_SOFT),$(SR_CM_CPU_M3),-DSR_FIXED=0 $(SR_CM_BOARD_CONFIG),))
$(eval $(call SR_CM_IMAGE,m4f,$(SR_CM_ELF_M4F),$(SR_CM_CPU_M4F),-DSR_FIXED=0 $(SR_CM_BOARD_CONFIG),))
SR_CM_ELF_M0 := $(BUILD)/scanray-m0.elf
$(eval $(call SR_CM_IMAGE,m0,$(SR_CM_ELF_M0),$(SR_CM_CPU_M0),$(SR_CM_M3_MATH) $(SR_CM_BOARD_CONFIG),$(SR_CM_M3_SRCS)))

# The M3 image with each feature compiled out, then all of them: link only
# (soft_2x2.pov needs area lights and colors.inc, so those variants would
# not render). Then the image with each table the board leaves out put back.
SR_CM_FEATURES := dof area_lights reflection colors_inc transforms patterns default
SR_CM_FEAT_DEF_dof := -DSR_ENABLE_DOF=0
SR_CM_FEAT_DEF_area_lights := -DSR_ENABLE_AREA_LIGHTS=0
SR_CM_FEAT_DEF_reflection := -DSR_ENABLE_REFLECTION=0
SR_CM_FEAT_DEF_colors_inc := -DSR_ENABLE_COLORS_INC=0
SR_CM_FEATURES += shapes triangles
SR_CM_FEAT_DEF_shapes := -DSR_ENABLE_SHAPES=0
SR_CM_FEAT_DEF_triangles := -DSR_ENABLE_TRIANGLES=0
SR_CM_FEATURES += noise
SR_CM_FEAT_DEF_noise := -DSR_ENABLE_NOISE=0
SR_CM_FEAT_DEF_transforms := -DSR_ENABLE_TRANSFORMS=0
SR_CM_FEAT_DEF_patterns := -DSR_ENABLE_PATTERNS=0
SR_CM_FEAT_DEF_default := -DSR_ENABLE_DEFAULT=0
SR_CM_FEATURES += transparency fog
SR_CM_FEAT_DEF_transparency := -DSR_ENABLE_TRANSPARENCY=0
SR_CM_FEAT_DEF_fog := -DSR_ENABLE_FOG=0
SR_CM_FEAT_DEF_all := -DSR_ENABLE_DOF=0 -DSR_ENABLE_AREA_LIGHTS=0 -DSR_ENABLE_REFLECTION=0 -DSR_ENABLE_COLORS_INC=0 \
                      -DSR_ENABLE_SHAPES=0 -DSR_ENABLE_TRIANGLES=0 -DSR_ENABLE_TRANSFORMS=0 \
                      -DSR_ENABLE_PATTERNS=0 -DSR_ENABLE_DEFAULT=0
# CSG (union, merge) and declared objects (object { }): engineer csg
SR_CM_FEATURES += csg objects
SR_CM_FEAT_DEF_csg := -DSR_ENABLE_CSG=0
SR_CM_FEAT_DEF_objects := -DSR_ENABLE_OBJECTS=0
SR_CM_FEAT_DEF_all += -DSR_ENABLE_CSG=0 -DSR_ENABLE_OBJECTS=0
SR_CM_FEAT_DEF_all += -DSR_ENABLE_TRANSPARENCY=0 -DSR_ENABLE_FOG=0
SR_CM_FEATURES += bvh
SR_CM_FEAT_DEF_bvh := -DSR_ENABLE_BVH=0
SR_CM_FEAT_DEF_all += -DSR_ENABLE_BVH=0
SR_CM_FEAT_ELFS := $(foreach f,$(SR_CM_FEATURES) all,$(BUILD)/features/scanray-no-$(f).elf) \
                   $(BUILD)/features/scanray-with-unsupported_keywords.elf \
                   $(BUILD)/features/scanray-with-messages.elf
$(foreach f,$(SR_CM_FEATURES) all,$(eval $(call SR_CM_IMAGE,no-$(f),$(BUILD)/features/scanray-no-$(f).elf,$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) $(SR_CM_BOARD_CONFIG) $(SR_CM_FEAT_DEF_$(f)),$(SR_CM_M3_SRCS))))
$(eval $(call SR_CM_IMAGE,with-unsupported_keywords,$(BUILD)/features/scanray-with-unsupported_keywords.elf,$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) -DSR_ENABLE_UNSUPPORTED_KEYWORDS=1 -DSR_ENABLE_MESSAGES=$(SR_CM_MESSAGES),$(SR_CM_M3_SRCS)))
$(eval $(call SR_CM_IMAGE,with-messages,$(BUILD)/features/scanray-with-messages.elf,$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) -DSR_ENABLE_UNSUPPORTED_KEYWORDS=$(SR_CM_UNSUPPORTED_KEYWORDS) -DSR_ENABLE_MESSAGES=1,$(SR_CM_M3_SRCS)))

# The M3 fixed image without the parser, loading the scene compiled by the
# host CLI (scanray --compile --math fixed: only the fixed-point section) with
# sr_create_from_blob; -Os. make check: its image equals the host's bytes.
SR_CM_ELF_COMPILED := $(BUILD)/scanray-compiled.elf
SR_CM_BLOB := $(BUILD)/compiled-scene/$(basename $(notdir $(SR_CM_SCENE))).srb
SR_CM_COMPILED_DEFS := -DSR_ENABLE_PARSER=0 -DSR_CM_COMPILED=1 -Os
$(eval $(call SR_CM_IMAGE,compiled,$(SR_CM_ELF_COMPILED),$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) $(SR_CM_BOARD_CONFIG) $(SR_CM_COMPILED_DEFS),$(SR_CM_M3_SRCS),$(SR_CM_BLOB)))
$(SR_CM_BLOB): $(SR_CM_SCENE) $(wildcard src/scene_blob*.c src/scene_blob.h src/scene_features.c) | host-tools
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  COMPILE $@")
	$(Q)$(SR_CM_HOST_CLI) --compile --math $(SR_CM_M3_KIND) -o $@ --features $(SR_CM_FEATURES_H) $(SR_CM_SCENE)

# The same image trimmed to the scene: the core built with the feature
# switches the compiled scene calls for (scanray --compile --features, a
# header given to every core and port file), every other feature compiled
# out. SR_CM_ELF_COMPILED above keeps every feature (any compiled scene
# loads in it). A firmware built for a scene without area lights (the same
# header with -DSR_ENABLE_AREA_LIGHTS=0) must refuse this scene's blob:
# check.sh runs that image too.
SR_CM_FEATURES_H := $(SR_CM_BLOB:.srb=.features.h)
$(SR_CM_FEATURES_H): $(SR_CM_BLOB)
	@test -f $@ || { echo "$@ missing: remove $(SR_CM_BLOB) and rebuild"; exit 1; }
SR_CM_ELF_TRIMMED := $(BUILD)/scanray-compiled-trimmed.elf
SR_CM_ELF_REFUSE := $(BUILD)/test/scanray-compiled-noarea.elf
$(eval $(call SR_CM_IMAGE,compiled-trimmed,$(SR_CM_ELF_TRIMMED),$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) $(SR_CM_BOARD_CONFIG) $(SR_CM_COMPILED_DEFS) -include $(SR_CM_FEATURES_H),$(SR_CM_M3_SRCS),$(SR_CM_BLOB)))
$(eval $(call SR_CM_IMAGE,compiled-noarea,$(SR_CM_ELF_REFUSE),$(SR_CM_CPU_M3),$(SR_CM_M3_MATH) $(SR_CM_BOARD_CONFIG) $(SR_CM_COMPILED_DEFS) -DSR_ENABLE_AREA_LIGHTS=0 -include $(SR_CM_FEATURES_H),$(SR_CM_M3_SRCS),$(SR_CM_BLOB)))
$(SR_CM_OBJS_compiled-trimmed) $(SR_CM_OBJS_compiled-noarea): $(SR_CM_FEATURES_H)

# an image that faults on purpose, to check the fault report
SR_CM_ELF_FAULT := $(BUILD)/test/scanray-fault.elf
$(eval $(call SR_CM_IMAGE,fault,$(SR_CM_ELF_FAULT),$(SR_CM_CPU_M3),-DSR_FIXED=0 $(SR_CM_BOARD_CONFIG) -DSR_CM_FAULT_TEST=1,))

SR_CM_IMAGES := $(SR_CM_ELF) $(SR_CM_ELF_SOFT) $(SR_CM_ELF_M4F) $(SR_CM_ELF_COMPILED) $(SR_CM_ELF_TRIMMED)

# The host CLI and sr_psnr the images are compared with, built natively in
# the same O (a sub-make: this Makefile pass only knows the cortex-m rules).
SR_CM_HOST_CLI := $(O)/host/scanray
SR_CM_HOST_PSNR := $(O)/host/sr_psnr
SR_CM_ENV = QEMU="$(QEMU_SYSTEM_ARM)" SR_CM_TIMEOUT=$(SR_CM_TIMEOUT) NM="$(SR_CM_NM)" SIZE="$(SR_CM_SIZE)" \
            SR_CM_W=$(SR_CM_W) SR_CM_H=$(SR_CM_H) SR_CM_SCENE=$(SR_CM_SCENE) SR_CM_M3_KIND=$(SR_CM_M3_KIND) \
            SR_CM_COMPILED=$(SR_CM_ELF_COMPILED) SR_CM_COMPILED_TRIMMED=$(SR_CM_ELF_TRIMMED) \
            SR_CM_COMPILED_REFUSE=$(SR_CM_ELF_REFUSE)

.PHONY: all check size size-features cycles run host-tools
all: $(SR_CM_IMAGES)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) \
	    $(SR_CM_HOST_CLI) $(SR_CM_HOST_PSNR)

check: $(SR_CM_IMAGES) $(SR_CM_ELF_FAULT) $(SR_CM_ELF_M0) $(SR_CM_ELF_REFUSE) host-tools
	$(Q)$(SR_CM_ENV) $(SR_CM)/check.sh $(SR_CM_ELF) $(SR_CM_ELF_SOFT) $(SR_CM_ELF_M4F) \
	    $(SR_CM_HOST_CLI) $(SR_CM_HOST_PSNR) $(SR_CM_ELF_FAULT) $(SR_CM_ELF_M0)

size: $(SR_CM_IMAGES)
	$(Q)$(SR_CM_ENV) $(SR_CM)/size.sh $(SR_CM_ELF) $(SR_CM_ELF_SOFT) $(SR_CM_ELF_M4F) $(SR_CM_ELF_COMPILED) \
	    $(SR_CM_ELF_TRIMMED)

size-features: $(SR_CM_ELF) $(SR_CM_FEAT_ELFS)
	$(Q)$(SR_CM_ENV) $(SR_CM)/size.sh --static $(SR_CM_ELF) $(SR_CM_FEAT_ELFS)

cycles: $(SR_CM_IMAGES) $(SR_CM_ELF_M0)
	$(Q)$(SR_CM_ENV) $(SR_CM)/cycles.sh $(SR_CM_ELF) $(SR_CM_ELF_SOFT) $(SR_CM_ELF_M4F) $(SR_CM_ELF_M0)

run: $(SR_CM_ELF)
	@mkdir -p $(BUILD)/run
	$(Q)$(SR_CM_ENV) $(SR_CM)/qemu.sh mps2-an385 $(SR_CM_ELF) $(BUILD)/run; \
	    st=$$?; cat $(BUILD)/run/stderr.txt; echo "exit status $$st, wrote $(BUILD)/run/scanray.ppm"; exit $$st
