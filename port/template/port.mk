# port/template/port.mk - a port to copy: the embedded scene rendered band
# by band into RGB565 through port/common's band sink (README.md says what
# to change for a board). As it stands it builds for the host and runs there.
#
# Included by the top-level Makefile for PORT=template (it provides O,
# BUILD=$(O)/template, Q, CC, CFLAGS, SR_CORE_CFLAGS, SR_HOST_CFLAGS,
# SR_FIXED_CFLAGS, CORE_SRCS).
#
#   make PORT=template           $(BUILD)/scanray (fixed-point core)
#   make PORT=template check     run it (and band variants), compare with the host CLI
#   make PORT=template size      text / data / bss, block and band memory
#   make PORT=template run       render into $(BUILD)/run/scanray.rgb565
#
# Knobs: SR_TPL_SCENE, SR_TPL_W, SR_TPL_H, SR_TPL_BLOCK (the core's block,
# bytes), SR_TPL_BAND_ROWS, SR_TPL_BUFFERS (1 or 2), HOSTCC.

SR_TPL := port/template
.DEFAULT_GOAL := all

SR_TPL_SCENE ?= scenes/soft_2x2.pov
SR_TPL_W ?= 160
SR_TPL_H ?= 120
SR_TPL_BLOCK ?= 32768
SR_TPL_BAND_ROWS ?= 8
SR_TPL_BUFFERS ?= 2
SR_TPL_SIZE ?= $(CROSS_COMPILE)size
HOSTCC ?= cc

# A board's math: fixed point (no FPU needed; the host CLI's --math fixed
# gives the same bytes).
SR_TPL_MATH := $(SR_FIXED_CFLAGS)
SR_TPL_CORE_OBJS := $(patsubst src/%.c,$(BUILD)/core/%.o,$(FX_CORE_SRCS))
# what the port takes from port/common/, and the board's own file
SR_TPL_COMMON_OBJS := $(BUILD)/common/sr_band.o $(BUILD)/common/sr_pixfmt.o
SR_TPL_BOARD_OBJ := $(BUILD)/board/sr_board_host.o
SR_TPL_DEFS = -DSR_TPL_WIDTH=$(SR_TPL_W) -DSR_TPL_HEIGHT=$(SR_TPL_H) -DSR_TPL_BLOCK_SIZE=$(SR_TPL_BLOCK) \
              -DSR_TPL_SCENE_NAME='"$(notdir $(SR_TPL_SCENE))"'

# Settings that change the bytes are stamped: a new value rebuilds.
SR_TPL_FLAGS := $(CC) $(CFLAGS) $(SR_TPL_MATH) $(SR_TPL_DEFS) $(SR_TPL_SCENE)
ifneq ($(strip $(file <$(BUILD)/config.flags)),$(strip $(SR_TPL_FLAGS)))
$(shell mkdir -p $(BUILD))
$(file >$(BUILD)/config.flags,$(SR_TPL_FLAGS))
endif

$(BUILD)/core/%.o: src/%.c $(wildcard include/scanray/*.h src/*.h) $(BUILD)/config.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [tpl] $<")
	$(Q)$(CC) $(CFLAGS) $(SR_CORE_CFLAGS) $(SR_TPL_MATH) -c -o $@ $<

$(BUILD)/common/%.o: port/common/%.c $(wildcard port/common/*.h include/scanray/*.h) $(BUILD)/config.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [tpl] $<")
	$(Q)$(CC) $(CFLAGS) $(SR_CORE_CFLAGS) $(SR_TPL_MATH) -Iport/common -c -o $@ $<

# the host's board file is hosted C (stdio); a board's is freestanding
$(SR_TPL_BOARD_OBJ): $(SR_TPL)/sr_board_host.c $(SR_TPL)/sr_board.h
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [tpl] $<")
	$(Q)$(CC) $(CFLAGS) $(SR_HOST_CFLAGS) -c -o $@ $<

$(BUILD)/scene.o: $(SR_TPL)/scene.S $(SR_TPL_SCENE) $(BUILD)/config.flags
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  AS [tpl] $<")
	$(Q)$(CC) -DSR_TPL_SCENE='"$(SR_TPL_SCENE)"' -c -o $@ $<

# $(call SR_TPL_IMAGE,image,band rows,buffers): main.c with that band setup,
# linked with the shared objects
define SR_TPL_IMAGE
$(1).main.o: $(SR_TPL)/main.c $(SR_TPL)/sr_board.h $(wildcard port/common/*.h include/scanray/*.h) $(BUILD)/config.flags
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC [tpl] $$<")
	$$(Q)$$(CC) $$(CFLAGS) $$(SR_CORE_CFLAGS) $$(SR_TPL_MATH) $$(SR_TPL_DEFS) -Iport/common -I$(SR_TPL) \
	    -DSR_TPL_BAND_ROWS=$(2) -DSR_TPL_BUFFERS=$(3) -c -o $$@ $$<
$(1): $(1).main.o $(SR_TPL_CORE_OBJS) $(SR_TPL_COMMON_OBJS) $(SR_TPL_BOARD_OBJ) $(BUILD)/scene.o
	@$$(if $$(Q),echo "  LD [tpl] $$@")
	$$(Q)$$(CC) $$(CFLAGS) $$(SR_SANFLAGS) $$(LDFLAGS) -o $$@ $$^
endef

SR_TPL_ELF := $(BUILD)/scanray
$(eval $(call SR_TPL_IMAGE,$(SR_TPL_ELF),$(SR_TPL_BAND_ROWS),$(SR_TPL_BUFFERS)))
# check's variants: one row, one buffer; 7 rows (not a divisor of 120: a
# short last band); the whole frame as one band
SR_TPL_VARIANTS := $(BUILD)/variants/scanray-b1x1 $(BUILD)/variants/scanray-b7x2 \
                   $(BUILD)/variants/scanray-b$(SR_TPL_H)x1
$(eval $(call SR_TPL_IMAGE,$(BUILD)/variants/scanray-b1x1,1,1))
$(eval $(call SR_TPL_IMAGE,$(BUILD)/variants/scanray-b7x2,7,2))
$(eval $(call SR_TPL_IMAGE,$(BUILD)/variants/scanray-b$(SR_TPL_H)x1,$(SR_TPL_H),1))

# the host CLI it is compared with, built natively in the same O
SR_TPL_HOST_CLI := $(O)/host/scanray

.PHONY: all check size run host-tools
all: $(SR_TPL_ELF)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) $(SR_TPL_HOST_CLI)

check: $(SR_TPL_ELF) $(SR_TPL_VARIANTS) host-tools
	$(Q)SR_TPL_W=$(SR_TPL_W) SR_TPL_H=$(SR_TPL_H) SR_TPL_SCENE=$(SR_TPL_SCENE) \
	    $(SR_TPL)/check.sh $(SR_TPL_HOST_CLI) $(SR_TPL_ELF) $(SR_TPL_VARIANTS)

size: $(SR_TPL_ELF)
	$(Q)SIZE="$(SR_TPL_SIZE)" $(SR_TPL)/size.sh $(SR_TPL_ELF)

run: $(SR_TPL_ELF)
	@mkdir -p $(BUILD)/run
	$(SR_TPL_ELF) > $(BUILD)/run/scanray.rgb565
	@echo "wrote $(BUILD)/run/scanray.rgb565 ($(SR_TPL_W)x$(SR_TPL_H) RGB565 big-endian)"
