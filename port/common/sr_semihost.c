/* sr_semihost.c - ARM and RISC-V semihosting calls, without newlib.
 *
 * ARM (M-profile): r0 = operation, r1 = pointer to its argument block, then
 * `bkpt 0xab` (the Thumb encoding); the result comes back in r0.
 * RISC-V (the RISC-V semihosting spec, QEMU >= 7.0): a0 and a1 the same,
 * then the uncompressed sequence `slli x0,x0,0x1f; ebreak; srai x0,x0,7`
 * (the two no-ops around ebreak mark it as a semihosting call; they must
 * not straddle a page, hence the alignment); the result in a0. The
 * operations and their argument blocks are ARM's on both.
 */
#include "sr_semihost.h"

#define SYS_OPEN           0x01
#define SYS_CLOSE          0x02
#define SYS_WRITE0         0x04
#define SYS_WRITE          0x05
#define SYS_EXIT           0x18
#define SYS_EXIT_EXTENDED  0x20
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

#if defined(__riscv)
static int sr_semi_call(int op, const void *arg)
{
    register int a0 __asm__("a0") = op;
    register const void *a1 __asm__("a1") = arg;
    __asm__ volatile(".option push\n\t.option norvc\n\t.balign 16\n\t"
                     "slli x0, x0, 0x1f\n\tebreak\n\tsrai x0, x0, 7\n\t.option pop"
                     : "+r"(a0) : "r"(a1) : "memory");
    return a0;
}
#else
static int sr_semi_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
#endif

static size_t sr_strlen(const char *s)
{
    size_t n = 0;
    while (s[n])
        n++;
    return n;
}

int sr_semi_open(const char *path, int mode)
{
    uint32_t blk[3];
    blk[0] = (uint32_t)(uintptr_t)path;
    blk[1] = (uint32_t)mode;
    blk[2] = (uint32_t)sr_strlen(path);
    return sr_semi_call(SYS_OPEN, blk);
}

int sr_semi_close(int fd)
{
    uint32_t blk[1];
    blk[0] = (uint32_t)fd;
    return sr_semi_call(SYS_CLOSE, blk);
}

int sr_semi_write(int fd, const void *buf, size_t len)
{
    uint32_t blk[3];
    blk[0] = (uint32_t)fd;
    blk[1] = (uint32_t)(uintptr_t)buf;
    blk[2] = (uint32_t)len;
    return sr_semi_call(SYS_WRITE, blk);
}

void sr_semi_exit(int status)
{
    uint32_t blk[2];
    blk[0] = ADP_STOPPED_APPLICATION_EXIT;
    blk[1] = (uint32_t)status;
    sr_semi_call(SYS_EXIT_EXTENDED, blk);
    /* a host without the extended call: plain SYS_EXIT only tells
     * success (ApplicationExit) from failure (any other reason) */
    sr_semi_call(SYS_EXIT, (const void *)(uintptr_t)(status == 0 ? ADP_STOPPED_APPLICATION_EXIT
                                                                  : 0x20023u /* RunTimeErrorUnknown */));
    for (;;)
        ;
}

/* The console handle, opened on first use: -2 = not tried yet, -1 = could
 * not be opened (use SYS_WRITE0). The semihosting layer's only state. */
static int sr_semi_err_fd = -2;

void sr_semi_puts(const char *s)
{
    if (sr_semi_err_fd == -2)
        sr_semi_err_fd = sr_semi_open(":tt", SR_SEMI_MODE_A);
    if (sr_semi_err_fd >= 0)
        sr_semi_write(sr_semi_err_fd, s, sr_strlen(s));
    else
        sr_semi_call(SYS_WRITE0, s);
}

void sr_semi_put_u64(uint64_t v)
{
    char buf[21];
    int i = (int)sizeof buf - 1;
    buf[i] = '\0';
    do {
        buf[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v);
    sr_semi_puts(buf + i);
}

void sr_semi_put_hex(uint32_t v)
{
    static const char digits[] = "0123456789abcdef";
    char buf[11];
    int i;
    buf[0] = '0';
    buf[1] = 'x';
    for (i = 0; i < 8; i++)
        buf[2 + i] = digits[(v >> (28 - 4 * i)) & 0xfu];
    buf[10] = '\0';
    sr_semi_puts(buf);
}

void sr_semi_put_kv(const char *key, uint64_t v)
{
    sr_semi_puts(key);
    sr_semi_puts("=");
    sr_semi_put_u64(v);
    sr_semi_puts("\n");
}
