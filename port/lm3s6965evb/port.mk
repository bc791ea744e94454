# port/lm3s6965evb/port.mk - the Stellaris LM3S6965 evaluation board (QEMU
# -M lm3s6965evb, Cortex-M3): the embedded scene rendered in fixed point
# straight onto the board's 128x64 OLED (SSD0323 on SSI0), row by row.
#
# Included by the top-level Makefile when PORT=lm3s6965evb (it provides O,
# BUILD=$(O)/lm3s6965evb, Q, CFLAGS, SR_CORE_CFLAGS, SR_FIXED_CFLAGS,
# FX_CORE_SRCS).
#
#   make PORT=lm3s6965evb          $(BUILD)/scanray.elf
#   make PORT=lm3s6965evb check    boot it in QEMU, capture the panel (screendump)
#                                  and the LED, compare with scanray --math fixed
#                                  --format gray4, exactly
#   make PORT=lm3s6965evb size     flash / RAM / stack (port/cortex-m's table)
#   make PORT=lm3s6965evb cycles   instructions per pixel (QEMU -icount)
#   make PORT=lm3s6965evb run      render once, panel into $(BUILD)/run/panel.ppm
#
# Knobs: SR_LM_SCENE, SR_LM_W, SR_LM_H (even width <= 128, height <= 64),
# SR_LM_BLOCK (the core's block, bytes), SR_LM_STACK (stack bytes),
# SR_LM_LED_EVERY (heartbeat: rows per LED toggle), SR_LM_SEMIHOST (1: the
# report through semihosting, for QEMU or a debugger; 0 for a board running
# on its own), SR_LM_CONFIG (extra -D for core and port), SR_LM_TIMEOUT
# (seconds per QEMU run), QEMU_SYSTEM_ARM, HOSTCC, PYTHON.
# CROSS_COMPILE defaults to arm-none-eabi-; CC= on the command line wins.

SR_LM := port/lm3s6965evb
SR_LM_CM := port/cortex-m
.DEFAULT_GOAL := all

SR_LM_CROSS := $(if $(CROSS_COMPILE),$(CROSS_COMPILE),arm-none-eabi-)
ifeq ($(origin CC),command line)
SR_LM_CC := $(CC)
else
SR_LM_CC := $(SR_LM_CROSS)gcc
endif
SR_LM_NM := $(SR_LM_CROSS)nm
SR_LM_SIZE := $(SR_LM_CROSS)size
QEMU_SYSTEM_ARM ?= qemu-system-arm
HOSTCC ?= cc
PYTHON ?= python3

SR_LM_SCENE ?= scenes/soft_2x2.pov
SR_LM_W ?= 128
SR_LM_H ?= 64
SR_LM_BLOCK ?= 8192
SR_LM_STACK ?= 8192
SR_LM_LED_EVERY ?= 8
SR_LM_SEMIHOST ?= 1
SR_LM_CONFIG ?=
SR_LM_TIMEOUT ?= 600

SR_LM_CPU := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
SR_LM_MATH := $(SR_FIXED_CFLAGS)
# size-optimised like port/cortex-m (after CFLAGS: it wins); SR_LM_OPT=-O2 as before
SR_LM_OPT ?= -Os
SR_LM_CFLAGS := $(CFLAGS) $(SR_LM_OPT) $(SR_CORE_CFLAGS) $(SR_LM_CPU) $(SR_LM_MATH) -ffunction-sections -fdata-sections \
                -MMD -MP $(SR_LM_CONFIG)
SR_LM_DEFS = -DSR_LM_WIDTH=$(SR_LM_W) -DSR_LM_HEIGHT=$(SR_LM_H) -DSR_LM_BLOCK_SIZE=$(SR_LM_BLOCK) \
             -DSR_LM_LED_EVERY=$(SR_LM_LED_EVERY) -DSR_LM_SEMIHOST=$(SR_LM_SEMIHOST)
SR_LM_LDS := $(SR_LM)/lm3s6965.ld
SR_LM_LDFLAGS = -nostdlib -Wl,--gc-sections -Wl,--defsym,__stack_size=$(SR_LM_STACK) -Wl,-T,$(SR_LM_LDS)

# the core, in fixed point
SR_LM_CORE_OBJS := $(patsubst %.c,$(BUILD)/obj/%.o,$(FX_CORE_SRCS))
# the board: port/cortex-m's reset code, stack meter and cycle counter
# (ARMv7-M, nothing MPS2 in them), port/common's semihosting, mem*, gray4
SR_LM_PORT_SRCS := $(SR_LM_CM)/startup.c $(SR_LM_CM)/sr_cycles.c port/common/sr_semihost.c \
                   port/common/sr_mem.c port/common/sr_pixfmt.c \
                   $(SR_LM)/sr_lm_board.c $(SR_LM)/sr_ssd0323.c
SR_LM_PORT_OBJS := $(patsubst %.c,$(BUILD)/obj/%.o,$(SR_LM_PORT_SRCS))

# Settings that change the bytes are stamped: a new value rebuilds.
SR_LM_FLAGS := $(SR_LM_CC) $(SR_LM_CFLAGS) $(SR_LM_DEFS) $(SR_LM_LDFLAGS) $(SR_LM_SCENE)
ifneq ($(strip $(file <$(BUILD)/config.flags)),$(strip $(SR_LM_FLAGS)))
$(shell mkdir -p $(BUILD))
$(file >$(BUILD)/config.flags,$(SR_LM_FLAGS))
endif

$(BUILD)/obj/src/%.o: src/%.c $(BUILD)/config.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [lm3s] $<")
	$(Q)$(SR_LM_CC) $(SR_LM_CFLAGS) -c -o $@ $<

# the mem* loops must stay loops
$(BUILD)/obj/port/%.o: port/%.c $(BUILD)/config.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [lm3s] $<")
	$(Q)$(SR_LM_CC) $(SR_LM_CFLAGS) -I$(SR_LM_CM) -Iport/common -I$(SR_LM) $(SR_LM_DEFS) \
	    -fno-tree-loop-distribute-patterns -c -o $@ $<

# $(call SR_LM_IMAGE,image,scene): main.c and the scene for one image,
# linked with the shared objects
define SR_LM_IMAGE
$(1:.elf=).main.o: $(SR_LM)/main.c $(BUILD)/config.flags
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC [lm3s] $$<")
	$$(Q)$$(SR_LM_CC) $$(SR_LM_CFLAGS) -I$(SR_LM_CM) -Iport/common -I$(SR_LM) $$(SR_LM_DEFS) \
	    -DSR_LM_SCENE_NAME='"$(notdir $(2))"' -c -o $$@ $$<
$(1:.elf=).scene.o: $(SR_LM_CM)/scene.S $(2) $(BUILD)/config.flags
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  AS [lm3s] $$@")
	$$(Q)$$(SR_LM_CC) $(SR_LM_CPU) -DSR_CM_SCENE='"$(2)"' -c -o $$@ $$<
$(1): $(1:.elf=).main.o $(1:.elf=).scene.o $(SR_LM_CORE_OBJS) $(SR_LM_PORT_OBJS) $(SR_LM_LDS)
	@$$(if $$(Q),echo "  LD [lm3s] $$@")
	$$(Q)$$(SR_LM_CC) $(SR_LM_CPU) $$(CFLAGS) $$(SR_LM_LDFLAGS) -Wl,-Map,$$(@:.elf=.map) -o $$@ \
	    $(1:.elf=).main.o $(1:.elf=).scene.o $(SR_LM_CORE_OBJS) $(SR_LM_PORT_OBJS) -lgcc
-include $(1:.elf=).main.d
endef

SR_LM_ELF := $(BUILD)/scanray.elf
$(eval $(call SR_LM_IMAGE,$(SR_LM_ELF),$(SR_LM_SCENE)))
# check's error case: a scene that does not parse (the LED must say error)
SR_LM_BAD_SCENE := $(SR_LM)/bad_scene.pov
SR_LM_ELF_BAD := $(BUILD)/test/scanray-bad-scene.elf
$(eval $(call SR_LM_IMAGE,$(SR_LM_ELF_BAD),$(SR_LM_BAD_SCENE)))
-include $(SR_LM_CORE_OBJS:.o=.d) $(SR_LM_PORT_OBJS:.o=.d)

# the host CLI the panel is compared with, built natively in the same O
SR_LM_HOST_CLI := $(O)/host/scanray
SR_LM_ENV = QEMU="$(QEMU_SYSTEM_ARM)" SR_LM_TIMEOUT=$(SR_LM_TIMEOUT) PYTHON="$(PYTHON)" \
            NM="$(SR_LM_NM)" SIZE="$(SR_LM_SIZE)" SR_LM_W=$(SR_LM_W) SR_LM_H=$(SR_LM_H) \
            SR_LM_SCENE=$(SR_LM_SCENE)
# port/cortex-m's size.sh and cycles.sh, running the images with this
# board's runner
SR_LM_CM_ENV = $(SR_LM_ENV) SR_CM_TIMEOUT=$(SR_LM_TIMEOUT) SR_CM_RUNNER=$(SR_LM)/qemu.sh SR_CM_MACHINE=lm3s6965evb

.PHONY: all check size cycles run host-tools
all: $(SR_LM_ELF)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) $(SR_LM_HOST_CLI)

check: $(SR_LM_ELF) $(SR_LM_ELF_BAD) host-tools
	$(Q)$(SR_LM_ENV) $(SR_LM)/check.sh $(SR_LM_ELF) $(SR_LM_ELF_BAD) $(SR_LM_HOST_CLI)

size: $(SR_LM_ELF)
	$(Q)$(SR_LM_CM_ENV) $(SR_LM_CM)/size.sh $(SR_LM_ELF)

cycles: $(SR_LM_ELF)
	$(Q)$(SR_LM_CM_ENV) $(SR_LM_CM)/cycles.sh $(SR_LM_ELF)

run: $(SR_LM_ELF)
	@mkdir -p $(BUILD)/run
	$(Q)$(SR_LM_ENV) $(SR_LM)/qemu.sh --screendump lm3s6965evb $(SR_LM_ELF) $(BUILD)/run; \
	    st=$$?; cat $(BUILD)/run/stderr.txt; echo "exit status $$st, panel in $(BUILD)/run/panel.ppm"; exit $$st
