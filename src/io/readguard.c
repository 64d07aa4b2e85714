/* readguard: see readguard.h. The handler uses only write, unlink and _exit; the message is
 * composed when the guard is armed, apart from the signal number. */
#include "readguard.h"

#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static int enabled, armed;
static char head[4200];     /* "snapdisk: FILE: the HDF5 library crashed reading this file (signal " */
static size_t head_len;
static char tmp_out[4200];  /* the output to remove, when have_tmp */
static volatile sig_atomic_t have_tmp;
static const int sigs[] = {SIGSEGV, SIGBUS, SIGABRT, SIGFPE};
static char altstack[1 << 16];

static void on_fatal(int sig)
{
    static const char tail[] = "): the file is damaged\n";
    char num[16];
    int n = 0, s = sig;
    char rev[16];
    do { rev[n++] = (char)('0' + s % 10); s /= 10; } while (s && n < 15);
    for (int i = 0; i < n; i++) num[i] = rev[n - 1 - i];
    if (have_tmp) unlink(tmp_out);
    ssize_t w = write(STDERR_FILENO, head, head_len);
    w = write(STDERR_FILENO, num, (size_t)n);
    w = write(STDERR_FILENO, tail, sizeof tail - 1);
    (void)w;
    _exit(1);
}

void sd_readguard_enable(void) { enabled = 1; }

void sd_readguard_begin(const char *file)
{
    if (!enabled) return;
    int len = snprintf(head, sizeof head, "snapdisk: %s: the HDF5 library crashed reading this file (signal ", file);
    head_len = len < 0 ? 0 : (size_t)len < sizeof head ? (size_t)len : sizeof head - 1;
    have_tmp = 0;
    if (!armed) {
        /* an alternate stack, so that a stack overflow inside the library is caught too */
        stack_t ss = {.ss_sp = altstack, .ss_size = sizeof altstack, .ss_flags = 0};
        sigaltstack(&ss, NULL);
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fatal;
    sa.sa_flags = SA_ONSTACK;
    sigfillset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) sigaction(sigs[i], &sa, NULL);
    armed = 1;
}

void sd_readguard_output(const char *tmp)
{
    if (!enabled) return;
    /* the path is complete before the handler may read it */
    have_tmp = 0;
    atomic_signal_fence(memory_order_seq_cst);
    if (!tmp || !*tmp || strlen(tmp) >= sizeof tmp_out) return;
    memcpy(tmp_out, tmp, strlen(tmp) + 1);
    atomic_signal_fence(memory_order_seq_cst);
    have_tmp = 1;
}

void sd_readguard_end(void)
{
    if (!enabled || !armed) return;
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) signal(sigs[i], SIG_DFL);
    have_tmp = 0;
    armed = 0;
}
