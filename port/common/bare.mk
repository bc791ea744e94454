# port/common/bare.mk - rules a bare-metal board port shares (included by
# port/<board>/port.mk; port/microbit and port/hifive1 use it).
#
# An image is the core (fixed or float), port/cortex-m/main.c (the embedded
# scene rendered to scanray.ppm through semihosting, the name=value report),
# port/common's semihosting and mem*, and the board's own startup, cycle
# counter and linker script. The board's startup provides what main.c needs
# from port/cortex-m/sr_cm.h: sr_cm_stack_size, sr_cm_stack_high_water and
# the sr_cycles_* counter.
#
# $(call SR_BM_IMAGE,variant,image,cc,cpu flags,core flags,extra core srcs,port srcs,linker script,defs)
# compiles into $(BUILD)/variant/ and links the image with -nostdlib and
# libgcc. Every flag is stamped in $(BUILD)/variant/*.flags, so a changed
# knob (SR_<BOARD>_W=..., a new CFLAGS) rebuilds what it affects.
# The caller provides SR_BM_SCENE (the .pov file), SR_BM_STACK (bytes).

# size-optimised like port/cortex-m (its README, "Flash"); after CFLAGS, so
# it wins over the top Makefile's -O2. SR_BM_OPT=-O2 builds as before.
SR_BM_OPT ?= -Os
SR_BM_CFLAGS := $(SR_BM_OPT) -ffunction-sections -fdata-sections -MMD -MP

# $(call SR_BM_STAMP,file,variable): write the variable's value to file
# unless it holds it already
define SR_BM_STAMP
ifneq ($$(strip $$(file <$(1))),$$(strip $$($(2))))
$$(shell mkdir -p $(dir $(1)))
$$(file >$(1),$$(strip $$($(2))))
endif
endef

define SR_BM_IMAGE
SR_BM_CORE_OBJS_$(1) := $(patsubst %.c,$(BUILD)/$(1)/%.o,$(CORE_SRCS) $(6))
SR_BM_PORT_OBJS_$(1) := $(patsubst %.c,$(BUILD)/$(1)/%.o,$(filter %.c,$(7))) \
                        $(patsubst %.S,$(BUILD)/$(1)/%.o,$(filter %.S,$(7))) $(BUILD)/$(1)/scene.o
SR_BM_OBJS_$(1) := $$(SR_BM_CORE_OBJS_$(1)) $$(SR_BM_PORT_OBJS_$(1))
SR_BM_CORE_FLAGS_$(1) := $(3) $(CFLAGS) $(SR_CORE_CFLAGS) $(4) $(5) $(SR_BM_CFLAGS)
SR_BM_PORT_FLAGS_$(1) := $(9) $(SR_BM_SCENE)
SR_BM_LINK_FLAGS_$(1) := -nostdlib -Wl,--gc-sections -Wl,--defsym,__stack_size=$(SR_BM_STACK) -Wl,-T,$(8)
$$(eval $$(call SR_BM_STAMP,$(BUILD)/$(1)/core.flags,SR_BM_CORE_FLAGS_$(1)))
$$(eval $$(call SR_BM_STAMP,$(BUILD)/$(1)/port.flags,SR_BM_PORT_FLAGS_$(1)))
$$(eval $$(call SR_BM_STAMP,$(BUILD)/$(1)/link.flags,SR_BM_LINK_FLAGS_$(1)))
$$(SR_BM_OBJS_$(1)): $(BUILD)/$(1)/core.flags
$$(SR_BM_PORT_OBJS_$(1)): $(BUILD)/$(1)/port.flags

$(BUILD)/$(1)/src/%.o: src/%.c
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(SR_BM_CORE_FLAGS_$(1)) -c -o $$@ $$<

# the port: the core's config (main.c reports sizeof(sr_worker)); the mem*
# loops must stay loops
$(BUILD)/$(1)/port/%.o: port/%.c
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC      $$@")
	$$(Q)$$(SR_BM_CORE_FLAGS_$(1)) -Iport/common $(9) -fno-tree-loop-distribute-patterns -c -o $$@ $$<

$(BUILD)/$(1)/port/%.o: port/%.S
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  AS      $$@")
	$$(Q)$(3) $(4) -c -o $$@ $$<

$(BUILD)/$(1)/scene.o: port/cortex-m/scene.S $(SR_BM_SCENE)
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  AS      $$@")
	$$(Q)$(3) $(4) -DSR_CM_SCENE='"$(SR_BM_SCENE)"' -c -o $$@ $$<

$(2): $$(SR_BM_OBJS_$(1)) $(8) $(BUILD)/$(1)/link.flags
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  LD      $$@")
	$$(Q)$(3) $(4) $$(CFLAGS) $$(SR_BM_LINK_FLAGS_$(1)) -Wl,-Map,$$(@:.elf=.map) \
	    -o $$@ $$(SR_BM_OBJS_$(1)) -lgcc

-include $$(SR_BM_OBJS_$(1):.o=.d)
endef

# $(call SR_BM_RELINK,variant,image,cc,cpu flags,linker script,stack bytes):
# the objects of an SR_BM_IMAGE variant linked again with another stack
# size (check's stack-overflow image: link only, no second core build)
define SR_BM_RELINK
SR_BM_RELINK_FLAGS_$(2) := -nostdlib -Wl,--gc-sections -Wl,--defsym,__stack_size=$(6) -Wl,-T,$(5)
$(2): $$(SR_BM_OBJS_$(1)) $(5) $(BUILD)/$(1)/link.flags
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  LD      $$@")
	$$(Q)$(3) $(4) $$(CFLAGS) $$(SR_BM_RELINK_FLAGS_$(2)) -o $$@ $$(SR_BM_OBJS_$(1)) -lgcc
endef
