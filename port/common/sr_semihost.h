/* sr_semihost.h - ARM semihosting (bkpt 0xab on M-profile) and RISC-V
 * semihosting (ebreak between two marker no-ops), only the calls the
 * bare-metal ports need: files, the console and exit with a status.
 *
 * The debugger or QEMU (-semihosting-config enable=on,target=native) serves
 * the calls; without one, bkpt 0xab (ebreak) faults. Paths are relative to the
 * directory QEMU runs in.
 */
#ifndef SR_SEMIHOST_H
#define SR_SEMIHOST_H

#include <stddef.h>
#include <stdint.h>

/* SYS_OPEN modes, the index into fopen's "r","rb","r+","r+b","w","wb",... */
#define SR_SEMI_MODE_RB 1
#define SR_SEMI_MODE_WB 5
#define SR_SEMI_MODE_A  8   /* on ":tt": the host's stderr */

/* A host file handle, or -1. */
int sr_semi_open(const char *path, int mode);
int sr_semi_close(int fd);
/* 0 when all len bytes were written, else the count NOT written (as the
 * SYS_WRITE call itself reports), -1 on a bad handle. */
int sr_semi_write(int fd, const void *buf, size_t len);
/* Ends the program: QEMU exits with `status` (SYS_EXIT_EXTENDED). */
void sr_semi_exit(int status) __attribute__((noreturn));

/* The console: stderr of the host (":tt" opened for append), falling back to
 * SYS_WRITE0 when it cannot be opened. */
void sr_semi_puts(const char *s);
void sr_semi_put_u64(uint64_t v);          /* decimal */
void sr_semi_put_hex(uint32_t v);          /* 0x%08x */
void sr_semi_put_kv(const char *key, uint64_t v);   /* "key=v\n" */

#endif
