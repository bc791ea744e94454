# port/stm32vldiscovery/port.mk - the STM32VLDISCOVERY board (STM32F100RB:
# Cortex-M3 at 24 MHz, 128 KB flash, 8 KB SRAM), run on QEMU's
# stm32vldiscovery machine.
#
# Included by the top-level Makefile when PORT=stm32vldiscovery (it provides
# O, BUILD=$(O)/stm32vldiscovery, Q, CFLAGS, SR_CORE_CFLAGS, CORE_SRCS).
#
#   make PORT=stm32vldiscovery         $(BUILD)/scanray.elf: fixed-point core, 320x240
#   make PORT=stm32vldiscovery check   run it under QEMU, compare with the host CLI
#   make PORT=stm32vldiscovery size    port/cortex-m's table: flash, data, bss,
#                                      stack high-water, ram, block, used, worker
#   make PORT=stm32vldiscovery run     render once into $(BUILD)/run/
#
# The program is port/cortex-m's (startup.c, main.c, sr_cycles.c, scene.S:
# the same reset code, stack meter, PPM sink over semihosting); this folder
# has the board's memory map (stm32f100.ld) and its QEMU command line.
#
# Knobs: SR_VL_SCENE, SR_VL_W, SR_VL_H (the embedded scene and image size),
# SR_VL_BLOCK (the core's memory block, bytes), SR_VL_STACK (stack bytes;
# the link fails if stack + data + bss pass 8 KB), SR_VL_CONFIG (extra -D
# for core and port), SR_CM_TIMEOUT, QEMU_SYSTEM_ARM, HOSTCC, CROSS_COMPILE.

SR_VL := port/stm32vldiscovery
SR_VL_CM := port/cortex-m

.DEFAULT_GOAL := all

SR_VL_CROSS := $(if $(CROSS_COMPILE),$(CROSS_COMPILE),arm-none-eabi-)
ifeq ($(origin CC),command line)
SR_VL_CC := $(CC)
else
SR_VL_CC := $(SR_VL_CROSS)gcc
endif
SR_VL_NM := $(SR_VL_CROSS)nm
SR_VL_SIZE := $(SR_VL_CROSS)size
QEMU_SYSTEM_ARM ?= qemu-system-arm
HOSTCC ?= cc

SR_VL_SCENE ?= scenes/soft_2x2.pov
SR_VL_W ?= 320
SR_VL_H ?= 240
# soft_2x2.pov needs 3480 bytes (sr_memory_used, the parse's peak); the
# stack's high-water mark is about 2.6 KB (size, check)
SR_VL_BLOCK ?= 4096
SR_VL_STACK ?= 3072
SR_VL_CONFIG ?=
SR_CM_TIMEOUT ?= 600

SR_VL_CPU := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
SR_VL_MATH := -DSR_FIXED=1 -Wfloat-conversion
SR_VL_CORE_SRCS := $(CORE_SRCS) src/real_fixed.c
SR_VL_PORT_SRCS := $(SR_VL_CM)/startup.c $(SR_VL_CM)/main.c $(SR_VL_CM)/sr_cycles.c \
                   port/common/sr_semihost.c port/common/sr_mem.c
SR_VL_LDS := $(SR_VL)/stm32f100.ld
SR_VL_DEFS = -DSR_CM_WIDTH=$(SR_VL_W) -DSR_CM_HEIGHT=$(SR_VL_H) -DSR_CM_BLOCK_SIZE=$(SR_VL_BLOCK) \
             -DSR_CM_BLOCK_KNOB='"SR_VL_BLOCK"' -DSR_CM_SCENE_NAME='"$(notdir $(SR_VL_SCENE))"' $(SR_VL_CONFIG)
# size-optimised like port/cortex-m (after CFLAGS: it wins); SR_VL_OPT=-O2 as before
SR_VL_OPT ?= -Os
SR_VL_CFLAGS := $(SR_VL_OPT) -ffunction-sections -fdata-sections -MMD -MP
SR_VL_LDFLAGS = -nostdlib -Wl,--gc-sections -Wl,--defsym,__stack_size=$(SR_VL_STACK) -Wl,-T,$(SR_VL_LDS)

SR_VL_CORE_OBJS := $(patsubst %.c,$(BUILD)/%.o,$(SR_VL_CORE_SRCS))
SR_VL_PORT_OBJS := $(patsubst %.c,$(BUILD)/%.o,$(SR_VL_PORT_SRCS)) $(BUILD)/scene.o
SR_VL_OBJS := $(SR_VL_CORE_OBJS) $(SR_VL_PORT_OBJS)

# Every setting that changes the bytes is stamped in a file, rewritten when
# it changes, so SR_VL_BLOCK=... on the command line rebuilds what it affects.
SR_VL_CORE_FLAGS := $(SR_VL_CC) $(CFLAGS) $(SR_CORE_CFLAGS) $(SR_VL_CPU) $(SR_VL_MATH) $(SR_VL_CFLAGS) $(SR_VL_CONFIG)
SR_VL_PORT_FLAGS := $(SR_VL_DEFS) $(SR_VL_SCENE)
SR_VL_LINK_FLAGS := $(SR_VL_LDFLAGS)
define SR_VL_STAMP
ifneq ($$(strip $$(file <$(1))),$$(strip $$($(2))))
$$(shell mkdir -p $(dir $(1)))
$$(file >$(1),$$(strip $$($(2))))
endif
endef
$(eval $(call SR_VL_STAMP,$(BUILD)/core.flags,SR_VL_CORE_FLAGS))
$(eval $(call SR_VL_STAMP,$(BUILD)/port.flags,SR_VL_PORT_FLAGS))
$(eval $(call SR_VL_STAMP,$(BUILD)/link.flags,SR_VL_LINK_FLAGS))
$(SR_VL_OBJS): $(BUILD)/core.flags $(SR_VL)/port.mk
$(SR_VL_PORT_OBJS): $(BUILD)/port.flags

$(BUILD)/src/%.o: src/%.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [vl] $@")
	$(Q)$(SR_VL_CC) $(CFLAGS) $(SR_CORE_CFLAGS) $(SR_VL_CPU) $(SR_VL_MATH) $(SR_VL_CFLAGS) $(SR_VL_CONFIG) -c -o $@ $<

# the port: the core's config (it reports sizeof(sr_worker)); the mem*
# loops must stay loops
$(BUILD)/port/%.o: port/%.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [vl] $@")
	$(Q)$(SR_VL_CC) $(CFLAGS) $(SR_CORE_CFLAGS) -I$(SR_VL_CM) -Iport/common $(SR_VL_CPU) $(SR_VL_MATH) \
	    $(SR_VL_CFLAGS) $(SR_VL_DEFS) -fno-tree-loop-distribute-patterns -c -o $@ $<

$(BUILD)/scene.o: $(SR_VL_CM)/scene.S $(SR_VL_SCENE)
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  AS [vl] $@")
	$(Q)$(SR_VL_CC) $(SR_VL_CPU) -DSR_CM_SCENE='"$(SR_VL_SCENE)"' -c -o $@ $<

SR_VL_ELF := $(BUILD)/scanray.elf
$(SR_VL_ELF): $(SR_VL_OBJS) $(SR_VL_LDS) $(BUILD)/link.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD [vl] $@")
	$(Q)$(SR_VL_CC) $(SR_VL_CPU) $(CFLAGS) $(SR_VL_LDFLAGS) -Wl,-Map,$(@:.elf=.map) -o $@ $(SR_VL_OBJS) -lgcc

# check's second image: the same program with a block too small for the
# scene (it must fail cleanly and name the bytes the scene needs)
SR_VL_SMALL_BLOCK := 2048
SR_VL_ELF_SMALL := $(BUILD)/test/scanray-small-block.elf
SR_VL_SMALL_MAIN := $(BUILD)/test/main-small-block.o
$(SR_VL_SMALL_MAIN): $(SR_VL_CM)/main.c $(BUILD)/core.flags $(BUILD)/port.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [vl] $@")
	$(Q)$(SR_VL_CC) $(CFLAGS) $(SR_CORE_CFLAGS) -I$(SR_VL_CM) -Iport/common $(SR_VL_CPU) $(SR_VL_MATH) \
	    $(SR_VL_CFLAGS) $(SR_VL_DEFS) -USR_CM_BLOCK_SIZE -DSR_CM_BLOCK_SIZE=$(SR_VL_SMALL_BLOCK) -c -o $@ $<
$(SR_VL_ELF_SMALL): $(SR_VL_SMALL_MAIN) $(filter-out $(BUILD)/$(SR_VL_CM)/main.o,$(SR_VL_OBJS)) $(SR_VL_LDS) $(BUILD)/link.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD [vl] $@")
	$(Q)$(SR_VL_CC) $(SR_VL_CPU) $(CFLAGS) $(SR_VL_LDFLAGS) -o $@ $(filter %.o,$^) -lgcc

-include $(SR_VL_OBJS:.o=.d) $(SR_VL_SMALL_MAIN:.o=.d)

# the host CLI and sr_psnr it is compared with, built natively in the same O
SR_VL_HOST_CLI := $(O)/host/scanray
SR_VL_HOST_PSNR := $(O)/host/sr_psnr
# port/cortex-m's scripts run this board's QEMU through these two
SR_VL_ENV = QEMU="$(QEMU_SYSTEM_ARM)" SR_CM_TIMEOUT=$(SR_CM_TIMEOUT) NM="$(SR_VL_NM)" SIZE="$(SR_VL_SIZE)" \
            SR_CM_MACHINE=stm32vldiscovery SR_CM_RUNNER=$(SR_VL)/qemu.sh \
            SR_VL_W=$(SR_VL_W) SR_VL_H=$(SR_VL_H) SR_VL_SCENE=$(SR_VL_SCENE)

.PHONY: all check size run host-tools
all: $(SR_VL_ELF)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) \
	    $(SR_VL_HOST_CLI) $(SR_VL_HOST_PSNR)

check: $(SR_VL_ELF) $(SR_VL_ELF_SMALL) host-tools
	$(Q)$(SR_VL_ENV) $(SR_VL)/check.sh $(SR_VL_ELF) $(SR_VL_HOST_CLI) $(SR_VL_HOST_PSNR) $(SR_VL_ELF_SMALL)

size: $(SR_VL_ELF)
	$(Q)$(SR_VL_ENV) $(SR_VL_CM)/size.sh $(SR_VL_ELF)

run: $(SR_VL_ELF)
	@mkdir -p $(BUILD)/run
	$(Q)$(SR_VL_ENV) $(SR_VL)/qemu.sh stm32vldiscovery $(SR_VL_ELF) $(BUILD)/run; \
	    st=$$?; cat $(BUILD)/run/stderr.txt; echo "exit status $$st, wrote $(BUILD)/run/scanray.ppm"; exit $$st
