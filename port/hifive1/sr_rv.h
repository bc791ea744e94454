/* sr_rv.h - the HiFive1 port's RISC-V helpers. */
#ifndef SR_RV_H
#define SR_RV_H

/* Read a CSR. The toolchain's multilib is picked by -march=rv32imac, which
 * binutils 2.40 reads without Zicsr (split out of the base ISA): enable it
 * for this one instruction. */
#define SR_RV_CSRR(csr, var) \
    __asm__ volatile(".option push\n\t.option arch, +zicsr\n\tcsrr %0, " csr "\n\t.option pop" \
                     : "=r"(var))

#endif
