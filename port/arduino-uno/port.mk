# port/arduino-uno/port.mk - the Arduino Uno (ATmega328P: 8-bit AVR at
# 16 MHz, 32 KB flash, 2 KB SRAM), run under simavr.
#
# Included by the top-level Makefile when PORT=arduino-uno (it provides O,
# BUILD=$(O)/arduino-uno, Q, CFLAGS, SR_CORE_CFLAGS, CORE_SRCS).
#
#   make PORT=arduino-uno          both images below
#   make PORT=arduino-uno check    run the ATmega1284P image under simavr, compare its
#                                  UART's grey rows with scanray --math fixed --format gray8
#   make PORT=arduino-uno size     the board table (flash, data, bss, stack high-water,
#                                  ram, block, used, worker) and by how many bytes the
#                                  ATmega328P image is over its flash and RAM
#   make PORT=arduino-uno run      one render into $(BUILD)/run/ (uart.txt, scanray.gray)
#
#   $(BUILD)/scanray.elf           ATmega328P: the fixed-point core without the parser,
#                                  the scene compiled by the host (scanray --compile).
#                                  It does NOT fit the chip (about 97 KB of flash for 32,
#                                  about 8 KB of RAM for 2): it is linked anyway
#                                  (--noinhibit-exec) so `size` can say by how much.
#   $(BUILD)/scanray-1284p.elf     the same program for an ATmega1284P (the same 8-bit AVR
#                                  core with 128 KB flash and 16 KB SRAM): the one that runs
#
# The program (main.c) loads the blob into a static block, renders the
# scene in Q16.16 and sends each row over the UART as 8-bit grey in hex
# (port/common's sr_pixfmt_gray8, Bayer-dithered as the host's gray8).
# Toolchain gcc-avr + avr-libc (its start-up code, its memcpy/memset);
# simulator simavr.
#
# Knobs: SR_UNO_SCENE, SR_UNO_W, SR_UNO_H (128x64), SR_UNO_BLOCK (the core's
# block on the 328P, bytes), SR_UNO_BIG_BLOCK (on the 1284P), SR_UNO_OPT,
# SR_UNO_TIMEOUT (seconds of simavr), SIMAVR, HOSTCC.

SR_UNO := port/arduino-uno

.DEFAULT_GOAL := all

SR_UNO_CC ?= avr-gcc
SR_UNO_SIZE ?= avr-size
SR_UNO_NM ?= avr-nm
SIMAVR ?= simavr
HOSTCC ?= cc

SR_UNO_SCENE ?= scenes/soft_2x2.pov
SR_UNO_W ?= 128
SR_UNO_H ?= 64
# soft_2x2's compiled scene needs 1778 bytes on the AVR (it was 1452
# before the v2 blob's tables and the transparency fields of the context)
SR_UNO_BLOCK ?= 2048
SR_UNO_BIG_BLOCK ?= 2048
SR_UNO_TIMEOUT ?= 1200
# Smallest measured (soft_2x2, 328P .text): -Os 121.6 KB; + -mcall-prologues
# 115.5 KB; + -fno-inline 105.3 KB; + -flto 93.2 KB. -fno-inline keeps
# sr_mul & co. out of line: on an 8-bit CPU each inlined 64-bit
# round-and-saturate is hundreds of bytes.
SR_UNO_OPT ?= -Os -mcall-prologues -fno-inline -flto

# The chip of each image and its limits (bytes), for size.sh
SR_UNO_MCU := atmega328p
SR_UNO_BIG_MCU := atmega1284p

SR_UNO_MATH := -DSR_FIXED=1 -Wfloat-conversion
# No parser (the scene is compiled on the host); the keyword list and the
# parser's messages are the parser's (port/cortex-m leaves them out too)
# and, with SR_UNO_TRIM=1 (the default), every feature the scene does not
# call for (scanray --compile --features: the image only ever loads this
# scene; SR_UNO_TRIM=0 keeps them all)
SR_UNO_TRIM ?= 1
SR_UNO_CONFIG = -DSR_ENABLE_PARSER=0 -DSR_ENABLE_UNSUPPORTED_KEYWORDS=0 -DSR_ENABLE_MESSAGES=0 \
                $(if $(filter 1,$(SR_UNO_TRIM)),-include $(SR_UNO_FEATURES_H))
SR_UNO_CORE_SRCS := $(CORE_SRCS) src/real_fixed.c
SR_UNO_PORT_SRCS := $(SR_UNO)/main.c port/common/sr_pixfmt.c
SR_UNO_CFLAGS := -ffunction-sections -fdata-sections -MMD -MP
SR_UNO_BLOB := $(BUILD)/compiled-scene/$(basename $(notdir $(SR_UNO_SCENE))).srb
SR_UNO_FEATURES_H := $(SR_UNO_BLOB:.srb=.features.h)
SR_UNO_DEFS = -DSR_UNO_WIDTH=$(SR_UNO_W) -DSR_UNO_HEIGHT=$(SR_UNO_H) \
              -DSR_UNO_SCENE_NAME='"$(basename $(notdir $(SR_UNO_SCENE))).srb"'

# $(call SR_UNO_STAMP,file,variable): write the variable's value to file
# unless it holds it already (a changed knob rebuilds what it affects)
define SR_UNO_STAMP
ifneq ($$(strip $$(file <$(1))),$$(strip $$($(2))))
$$(shell mkdir -p $(dir $(1)))
$$(file >$(1),$$(strip $$($(2))))
endif
endef

# $(call SR_UNO_IMAGE,variant,image,mcu,block bytes): the core and the port
# compiled for one AVR into $(BUILD)/variant/, linked with avr-libc. The
# link keeps going when the image passes the chip's flash or RAM
# (--noinhibit-exec): the linker's complaint goes to image.ld.txt, and
# size.sh reports the overrun.
define SR_UNO_IMAGE
SR_UNO_OBJS_$(1) := $(patsubst %.c,$(BUILD)/$(1)/%.o,$(SR_UNO_CORE_SRCS) $(SR_UNO_PORT_SRCS)) $(BUILD)/$(1)/scene.o
SR_UNO_FLAGS_$(1) := $(SR_UNO_CC) -mmcu=$(3) $(CFLAGS) $(SR_UNO_OPT) $(SR_CORE_CFLAGS) $(SR_UNO_MATH) \
                     $(SR_UNO_CONFIG) $(SR_UNO_CFLAGS) $(SR_UNO_DEFS) -DSR_UNO_BLOCK_SIZE=$(4) $(SR_UNO_SCENE)
$$(eval $$(call SR_UNO_STAMP,$(BUILD)/$(1)/flags,SR_UNO_FLAGS_$(1)))
$$(SR_UNO_OBJS_$(1)): $(BUILD)/$(1)/flags $(SR_UNO)/port.mk $(if $(filter 1,$(SR_UNO_TRIM)),$(SR_UNO_FEATURES_H))

$(BUILD)/$(1)/src/%.o: src/%.c
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC [uno] $$@")
	$$(Q)$$(SR_UNO_CC) -mmcu=$(3) $$(CFLAGS) $$(SR_UNO_OPT) $$(SR_CORE_CFLAGS) $$(SR_UNO_MATH) $$(SR_UNO_CONFIG) \
	    $$(SR_UNO_CFLAGS) -c -o $$@ $$<

$(BUILD)/$(1)/port/%.o: port/%.c
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  CC [uno] $$@")
	$$(Q)$$(SR_UNO_CC) -mmcu=$(3) $$(CFLAGS) $$(SR_UNO_OPT) $$(SR_CORE_CFLAGS) -Iport/common $$(SR_UNO_MATH) \
	    $$(SR_UNO_CONFIG) $$(SR_UNO_CFLAGS) $$(SR_UNO_DEFS) -DSR_UNO_BLOCK_SIZE=$(4) -c -o $$@ $$<

$(BUILD)/$(1)/scene.o: $(SR_UNO)/scene.S $(SR_UNO_BLOB)
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  AS [uno] $$@")
	$$(Q)$$(SR_UNO_CC) -mmcu=$(3) -DSR_UNO_BLOB='"$(SR_UNO_BLOB)"' -c -o $$@ $$<

$(2): $$(SR_UNO_OBJS_$(1))
	@mkdir -p $$(dir $$@)
	@$$(if $$(Q),echo "  LD [uno] $$@")
	$$(Q)$$(SR_UNO_CC) -mmcu=$(3) $$(CFLAGS) $$(SR_UNO_OPT) -Wl,--gc-sections -Wl,--noinhibit-exec \
	    -Wl,-Map,$$(@:.elf=.map) -o $$@ $$(SR_UNO_OBJS_$(1)) 2>$$(@:.elf=.ld.txt) || { cat $$(@:.elf=.ld.txt); exit 1; }
	$$(Q)if grep -q overflowed $$(@:.elf=.ld.txt); then \
	    echo "  note: $$@ is larger than the $(3) (make PORT=arduino-uno size says by how much)"; fi

-include $$(SR_UNO_OBJS_$(1):.o=.d)
endef

SR_UNO_ELF := $(BUILD)/scanray.elf
SR_UNO_ELF_BIG := $(BUILD)/scanray-1284p.elf
$(eval $(call SR_UNO_IMAGE,uno,$(SR_UNO_ELF),$(SR_UNO_MCU),$(SR_UNO_BLOCK)))
$(eval $(call SR_UNO_IMAGE,1284p,$(SR_UNO_ELF_BIG),$(SR_UNO_BIG_MCU),$(SR_UNO_BIG_BLOCK)))

# the scene, compiled by the host CLI (fixed-point section only)
SR_UNO_HOST_CLI := $(O)/host/scanray
$(SR_UNO_BLOB): $(SR_UNO_SCENE) $(wildcard src/scene_blob*.c src/scene_blob.h src/scene_features.c) | host-tools
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  COMPILE $@")
	$(Q)$(SR_UNO_HOST_CLI) --compile --math fixed -o $@ --features $(SR_UNO_FEATURES_H) $(SR_UNO_SCENE)
$(SR_UNO_FEATURES_H): $(SR_UNO_BLOB)
	@test -f $@ || { echo "$@ missing: remove $(SR_UNO_BLOB) and rebuild"; exit 1; }

SR_UNO_ENV = SIMAVR="$(SIMAVR)" SR_UNO_TIMEOUT=$(SR_UNO_TIMEOUT) SIZE="$(SR_UNO_SIZE)" NM="$(SR_UNO_NM)" \
             SR_UNO_W=$(SR_UNO_W) SR_UNO_H=$(SR_UNO_H) SR_UNO_SCENE=$(SR_UNO_SCENE)

.PHONY: all check size run host-tools
all: $(SR_UNO_ELF) $(SR_UNO_ELF_BIG)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) $(SR_UNO_HOST_CLI)

check: $(SR_UNO_ELF) $(SR_UNO_ELF_BIG) host-tools
	$(Q)$(SR_UNO_ENV) $(SR_UNO)/check.sh $(SR_UNO_ELF_BIG) $(SR_UNO_BIG_MCU) $(SR_UNO_HOST_CLI) $(SR_UNO_ELF) $(SR_UNO_MCU)

size: $(SR_UNO_ELF) $(SR_UNO_ELF_BIG)
	$(Q)$(SR_UNO_ENV) $(SR_UNO)/size.sh $(SR_UNO_ELF):$(SR_UNO_MCU):uno:$(SR_UNO_ELF_BIG):$(SR_UNO_BIG_MCU) \
	    $(SR_UNO_ELF_BIG):$(SR_UNO_BIG_MCU):1284p:$(SR_UNO_ELF_BIG):$(SR_UNO_BIG_MCU)

run: $(SR_UNO_ELF_BIG)
	@mkdir -p $(BUILD)/run
	$(Q)$(SR_UNO_ENV) $(SR_UNO)/simavr.sh $(SR_UNO_BIG_MCU) $(SR_UNO_ELF_BIG) $(BUILD)/run; \
	    st=$$?; grep -v '^px ' $(BUILD)/run/uart.txt; echo "exit status $$st, wrote $(BUILD)/run/scanray.gray"; exit $$st
