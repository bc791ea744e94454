/* sr_rv_fault.c - the main() of make check's fault image: an illegal
 * instruction, which the trap handler (start.S, startup.c) must report
 * through semihosting before exiting with status 3. */
#include "sr_cm.h"

int main(void)
{
    __asm__ volatile("unimp");
    return 0;
}
