# port/microbit/port.mk - scanray on the BBC micro:bit (nRF51822: Cortex-M0,
# 16 MHz, 256 KB flash, 16 KB RAM), QEMU's -M microbit.
#
# Included by the top-level Makefile for PORT=microbit (it provides O,
# BUILD=$(O)/microbit, Q, CFLAGS, SR_CORE_CFLAGS, CORE_SRCS).
#
#   make PORT=microbit          $(BUILD)/scanray.elf: the fixed-point core
#   make PORT=microbit check    run it under QEMU, compare with the host's --math fixed
#   make PORT=microbit size     flash / RAM / stack (the table of PORT=cortex-m size)
#   make PORT=microbit cycles   instructions per pixel (QEMU -icount)
#   make PORT=microbit run      render once into $(BUILD)/run/scanray.ppm
#
# Knobs: SR_MB_SCENE, SR_MB_W, SR_MB_H (default 320x240), SR_MB_BLOCK (the
# core's block, bytes), SR_MB_STACK (bytes), SR_MB_CONFIG (extra -D for core
# and port), SR_MB_TIMEOUT (seconds per QEMU run), QEMU_SYSTEM_ARM, HOSTCC.
# CROSS_COMPILE defaults to arm-none-eabi-; CC= on the command line wins.

SR_MB := port/microbit
.DEFAULT_GOAL := all

SR_MB_CROSS := $(if $(CROSS_COMPILE),$(CROSS_COMPILE),arm-none-eabi-)
ifeq ($(origin CC),command line)
SR_MB_CC := $(CC)
else
SR_MB_CC := $(SR_MB_CROSS)gcc
endif
QEMU_SYSTEM_ARM ?= qemu-system-arm
HOSTCC ?= cc

SR_MB_SCENE ?= scenes/soft_2x2.pov
SR_MB_W ?= 320
SR_MB_H ?= 240
SR_MB_BLOCK ?= 7168
SR_MB_STACK ?= 7680
SR_MB_CONFIG ?=
SR_MB_TIMEOUT ?= 900

SR_MB_CPU := -mcpu=cortex-m0 -mthumb -mfloat-abi=soft
SR_MB_MATH := -DSR_FIXED=1 -Wfloat-conversion $(SR_MB_CONFIG)
SR_MB_SRCS := $(SR_MB)/startup.c port/cortex-m/main.c port/cortex-m/sr_cycles.c \
              port/common/sr_bm_stack.c port/common/sr_semihost.c port/common/sr_mem.c
SR_MB_DEFS := -Iport/cortex-m -DSR_CM_WIDTH=$(SR_MB_W) -DSR_CM_HEIGHT=$(SR_MB_H) \
              -DSR_CM_BLOCK_SIZE=$(SR_MB_BLOCK) -DSR_CM_SCENE_NAME='"$(notdir $(SR_MB_SCENE))"'
SR_BM_SCENE := $(SR_MB_SCENE)
SR_BM_STACK := $(SR_MB_STACK)
include port/common/bare.mk

SR_MB_ELF := $(BUILD)/scanray.elf
SR_MB_ELF_FAULT := $(BUILD)/test/scanray-fault.elf
$(eval $(call SR_BM_IMAGE,m0,$(SR_MB_ELF),$(SR_MB_CC),$(SR_MB_CPU),$(SR_MB_MATH),src/real_fixed.c,$(SR_MB_SRCS),$(SR_MB)/nrf51.ld,$(SR_MB_DEFS)))
$(eval $(call SR_BM_IMAGE,fault,$(SR_MB_ELF_FAULT),$(SR_MB_CC),$(SR_MB_CPU),$(SR_MB_MATH),src/real_fixed.c,$(SR_MB_SRCS),$(SR_MB)/nrf51.ld,$(SR_MB_DEFS) -DSR_CM_FAULT_TEST=1))

# the same objects with a 2 KB stack, under the 2.6-5.6 KB the render needs:
# check's stack-overflow image
SR_MB_ELF_OVERFLOW := $(BUILD)/test/scanray-overflow.elf
$(eval $(call SR_BM_RELINK,m0,$(SR_MB_ELF_OVERFLOW),$(SR_MB_CC),$(SR_MB_CPU),$(SR_MB)/nrf51.ld,2048))

SR_MB_HOST_CLI := $(O)/host/scanray
SR_MB_HOST_PSNR := $(O)/host/sr_psnr
SR_MB_ENV = SR_BM_QEMU="$(QEMU_SYSTEM_ARM) -M microbit" SR_BM_QEMU_PKG=qemu-system-arm SR_BM_TIMEOUT=$(SR_MB_TIMEOUT) \
            NM="$(SR_MB_CROSS)nm" SIZE="$(SR_MB_CROSS)size" \
            SR_BM_W=$(SR_MB_W) SR_BM_H=$(SR_MB_H) SR_BM_SCENE=$(SR_MB_SCENE) \
            SR_BM_BOARD=microbit SR_BM_CPU=Cortex-M0/nRF51822 SR_BM_CLOCK_HZ=16000000

.PHONY: all check size cycles run host-tools
all: $(SR_MB_ELF)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) \
	    $(SR_MB_HOST_CLI) $(SR_MB_HOST_PSNR)

check: $(SR_MB_ELF) $(SR_MB_ELF_FAULT) $(SR_MB_ELF_OVERFLOW) host-tools
	$(Q)$(SR_MB_ENV) port/common/bm_check.sh microbit $(SR_MB_HOST_CLI) $(SR_MB_HOST_PSNR) \
	    $(SR_MB_ELF) $(SR_MB_ELF_FAULT) $(SR_MB_ELF_OVERFLOW)

size: $(SR_MB_ELF)
	$(Q)$(SR_MB_ENV) port/common/bm_size.sh $(SR_MB_ELF)

cycles: $(SR_MB_ELF)
	$(Q)$(SR_MB_ENV) port/common/bm_cycles.sh $(SR_MB_ELF)

run: $(SR_MB_ELF)
	$(Q)$(SR_MB_ENV) port/common/bm_qemu.sh $(SR_MB_ELF) $(BUILD)/run; \
	    st=$$?; cat $(BUILD)/run/stderr.txt; echo "exit status $$st, wrote $(BUILD)/run/scanray.ppm"; exit $$st
