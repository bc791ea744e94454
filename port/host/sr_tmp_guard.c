/* sr_tmp_guard.c - the temporary output file is removed when a signal ends
 * the run: every signal whose default action terminates the process and
 * that a user or the system sends asynchronously (INT, TERM, HUP, QUIT,
 * USR1, USR2, ALRM, VTALRM, PROF, XCPU, XFSZ, POLL, PWR, the real-time
 * ones). A signal ignored when scanray started (nohup, `trap '' XFSZ`)
 * stays ignored. Faults (SEGV, BUS, FPE, ILL, ABRT, TRAP, SYS) are left to
 * the default action and to sanitizers. */
#include <pthread.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "sr_cli.h"

/* The handler's view of the run: written only with the signals blocked. */
static volatile sig_atomic_t sr_tmp_live;
static char sr_tmp_for_signal[4096 + 64];   /* PATH_MAX + ".tmp.XXXXXX" */

static const int sr_fatal_signals[] = {
    SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF,
    SIGXCPU, SIGXFSZ,
#ifdef SIGPOLL
    SIGPOLL,
#endif
#ifdef SIGPWR
    SIGPWR,
#endif
#ifdef SIGSTKFLT
    SIGSTKFLT,
#endif
};

static void sr_on_fatal_signal(int sig)
{
    if (sr_tmp_live)
        unlink(sr_tmp_for_signal);     /* async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);                        /* delivered when the handler returns */
}

static void sr_guard_one(int sig, sigset_t *set)
{
    struct sigaction old, sa;
    if (sigaction(sig, NULL, &old) != 0 || old.sa_handler == SIG_IGN)
        return;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = sr_on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(sig, &sa, NULL);
    if (set)
        sigaddset(set, sig);
}

static void sr_guard_set(sigset_t *set, int install)
{
    size_t i;
    sigemptyset(set);
    for (i = 0; i < sizeof sr_fatal_signals / sizeof sr_fatal_signals[0]; i++) {
        if (install)
            sr_guard_one(sr_fatal_signals[i], set);
        else
            sigaddset(set, sr_fatal_signals[i]);
    }
#if defined(SIGRTMIN) && defined(SIGRTMAX)
    {
        int s;
        for (s = SIGRTMIN; s <= SIGRTMAX; s++) {
            if (install)
                sr_guard_one(s, set);
            else
                sigaddset(set, s);
        }
    }
#endif
}

void sr_tmp_guard_install(void)
{
    sigset_t set;
    sr_guard_set(&set, 1);
}

void sr_tmp_guard_block(sigset_t *old)
{
    sigset_t set;
    sr_guard_set(&set, 0);
    pthread_sigmask(SIG_BLOCK, &set, old);
}

void sr_tmp_guard_unblock(const sigset_t *old)
{
    pthread_sigmask(SIG_SETMASK, old, NULL);
}

int sr_tmp_guard_arm(const char *path)
{
    size_t n = strlen(path);
    if (n >= sizeof sr_tmp_for_signal)
        return -1;
    memcpy(sr_tmp_for_signal, path, n + 1);
    sr_tmp_live = 1;
    return 0;
}

void sr_tmp_guard_disarm(void)
{
    sr_tmp_live = 0;
}
