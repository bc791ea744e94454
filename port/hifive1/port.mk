# port/hifive1/port.mk - scanray on the SiFive HiFive1 (FE310: RV32IMAC,
# 320 MHz, 16 KB RAM, SPI flash), QEMU's qemu-system-riscv32 -M sifive_e.
#
# Included by the top-level Makefile for PORT=hifive1 (it provides O,
# BUILD=$(O)/hifive1, Q, CFLAGS, SR_CORE_CFLAGS, CORE_SRCS).
#
#   make PORT=hifive1          $(BUILD)/scanray.elf: the fixed-point core
#   make PORT=hifive1 check    run it under QEMU, compare with the host's --math fixed
#   make PORT=hifive1 size     flash / RAM / stack (the table of PORT=cortex-m size)
#   make PORT=hifive1 cycles   instructions per pixel (QEMU -icount)
#   make PORT=hifive1 run      render once into $(BUILD)/run/scanray.ppm
#
# Knobs: SR_HF_SCENE, SR_HF_W, SR_HF_H (default 320x240), SR_HF_BLOCK (the
# core's block, bytes), SR_HF_STACK (bytes), SR_HF_CONFIG (extra -D for core
# and port), SR_HF_TIMEOUT (seconds per QEMU run), QEMU_SYSTEM_RISCV32,
# HOSTCC. CROSS_COMPILE defaults to riscv64-unknown-elf- (Debian's
# gcc-riscv64-unknown-elf, whose rv32imac/ilp32 multilib has the libgcc
# the link needs); CC= on the command line wins.

SR_HF := port/hifive1
.DEFAULT_GOAL := all

SR_HF_CROSS := $(if $(CROSS_COMPILE),$(CROSS_COMPILE),riscv64-unknown-elf-)
ifeq ($(origin CC),command line)
SR_HF_CC := $(CC)
else
SR_HF_CC := $(SR_HF_CROSS)gcc
endif
QEMU_SYSTEM_RISCV32 ?= qemu-system-riscv32
HOSTCC ?= cc

SR_HF_SCENE ?= scenes/soft_2x2.pov
SR_HF_W ?= 320
SR_HF_H ?= 240
SR_HF_BLOCK ?= 7168
SR_HF_STACK ?= 7680
SR_HF_CONFIG ?=
SR_HF_TIMEOUT ?= 900

SR_HF_CPU := -march=rv32imac -mabi=ilp32 -mcmodel=medlow
SR_HF_MATH := -DSR_FIXED=1 -Wfloat-conversion $(SR_HF_CONFIG)
SR_HF_SRCS := $(SR_HF)/start.S $(SR_HF)/startup.c $(SR_HF)/sr_rv_cycles.c port/cortex-m/main.c \
              port/common/sr_bm_stack.c port/common/sr_semihost.c port/common/sr_mem.c
SR_HF_DEFS := -Iport/cortex-m -DSR_CM_WIDTH=$(SR_HF_W) -DSR_CM_HEIGHT=$(SR_HF_H) \
              -DSR_CM_BLOCK_SIZE=$(SR_HF_BLOCK) -DSR_CM_SCENE_NAME='"$(notdir $(SR_HF_SCENE))"'
SR_BM_SCENE := $(SR_HF_SCENE)
SR_BM_STACK := $(SR_HF_STACK)
# -O2, not bare.mk's -Os: on RV32 -Os nearly doubles the instructions per
# pixel (8,629 vs ~4,800 on soft_2x2, bench of 2026-12-15) and the HiFive1's
# flash is a 16 MB SPI part, so size buys nothing here
SR_BM_OPT ?= -O2
include port/common/bare.mk

SR_HF_ELF := $(BUILD)/scanray.elf
$(eval $(call SR_BM_IMAGE,rv32,$(SR_HF_ELF),$(SR_HF_CC),$(SR_HF_CPU),$(SR_HF_MATH),src/real_fixed.c,$(SR_HF_SRCS),$(SR_HF)/fe310.ld,$(SR_HF_DEFS)))
# an image that traps on purpose (an illegal instruction in its main), to
# check the trap report
SR_HF_ELF_FAULT := $(BUILD)/test/scanray-fault.elf
$(eval $(call SR_BM_IMAGE,fault,$(SR_HF_ELF_FAULT),$(SR_HF_CC),$(SR_HF_CPU),$(SR_HF_MATH),,$(filter-out port/cortex-m/main.c,$(SR_HF_SRCS)) $(SR_HF)/sr_rv_fault.c,$(SR_HF)/fe310.ld,$(SR_HF_DEFS)))

# the same objects with a 2 KB stack, under the 2.6-5.6 KB the render needs:
# check's stack-overflow image
SR_HF_ELF_OVERFLOW := $(BUILD)/test/scanray-overflow.elf
$(eval $(call SR_BM_RELINK,rv32,$(SR_HF_ELF_OVERFLOW),$(SR_HF_CC),$(SR_HF_CPU),$(SR_HF)/fe310.ld,2048))

SR_HF_HOST_CLI := $(O)/host/scanray
SR_HF_HOST_PSNR := $(O)/host/sr_psnr
SR_HF_ENV = SR_BM_QEMU="$(QEMU_SYSTEM_RISCV32) -M sifive_e" SR_BM_QEMU_PKG=qemu-system-misc SR_BM_TIMEOUT=$(SR_HF_TIMEOUT) \
            NM="$(SR_HF_CROSS)nm" SIZE="$(SR_HF_CROSS)size" \
            SR_BM_W=$(SR_HF_W) SR_BM_H=$(SR_HF_H) SR_BM_SCENE=$(SR_HF_SCENE) \
            SR_BM_BOARD=hifive1 SR_BM_CPU=RV32IMAC/FE310 SR_BM_CLOCK_HZ=320000000

.PHONY: all check size cycles run host-tools
all: $(SR_HF_ELF)

host-tools:
	$(Q)$(MAKE) --no-print-directory PORT=host O=$(O) CROSS_COMPILE= CC=$(HOSTCC) \
	    $(SR_HF_HOST_CLI) $(SR_HF_HOST_PSNR)

check: $(SR_HF_ELF) $(SR_HF_ELF_FAULT) $(SR_HF_ELF_OVERFLOW) host-tools
	$(Q)$(SR_HF_ENV) port/common/bm_check.sh hifive1 $(SR_HF_HOST_CLI) $(SR_HF_HOST_PSNR) $(SR_HF_ELF) \
	    $(SR_HF_ELF_FAULT) $(SR_HF_ELF_OVERFLOW)

size: $(SR_HF_ELF)
	$(Q)$(SR_HF_ENV) port/common/bm_size.sh $(SR_HF_ELF)

cycles: $(SR_HF_ELF)
	$(Q)$(SR_HF_ENV) port/common/bm_cycles.sh $(SR_HF_ELF)

run: $(SR_HF_ELF)
	$(Q)$(SR_HF_ENV) port/common/bm_qemu.sh $(SR_HF_ELF) $(BUILD)/run; \
	    st=$$?; cat $(BUILD)/run/stderr.txt; echo "exit status $$st, wrote $(BUILD)/run/scanray.ppm"; exit $$st
