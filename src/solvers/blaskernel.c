/* blaskernel: see blaskernel.h. */
#define _GNU_SOURCE
#include "blaskernel.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

extern char *openblas_get_corename(void); /* OpenBLAS (we link -lopenblas) */

/* set by sd_blas_choose on the re-executed process: the flags that chose the kernel */
#define CHOSEN_ENV "SNAPDISK_BLAS_CHOSEN"

const char *sd_blas_core(void)
{
    const char *c = openblas_get_corename();
    return c ? c : "unknown";
}

const char *sd_blas_core_source(void)
{
    const char *chosen = getenv(CHOSEN_ENV);
    if (chosen && *chosen) return chosen;
    const char *ct = getenv("OPENBLAS_CORETYPE");
    return ct && *ct ? "OPENBLAS_CORETYPE" : "openblas";
}

const char *sd_blas_pick(const char *detected, int avx2_fma, int avx512, const char **why)
{
    *why = NULL;
    if (!detected || strcasecmp(detected, "Prescott")) return NULL;
    if (avx512) { *why = "snapdisk: AVX-512F"; return "SkylakeX"; }
    if (avx2_fma) { *why = "snapdisk: AVX2+FMA"; return "Haswell"; }
    return NULL;
}

void sd_blas_choose(char **argv)
{
    const char *ct = getenv("OPENBLAS_CORETYPE"), *off = getenv("SNAPDISK_BLAS_CORE");
    if ((ct && *ct) || (off && !strcmp(off, "openblas")) || getenv(CHOSEN_ENV)) return;
    int avx2_fma = 0, avx512 = 0;
#if defined(__x86_64__)
    __builtin_cpu_init();
    avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
    avx2_fma = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#endif
    const char *why, *core = sd_blas_pick(sd_blas_core(), avx2_fma, avx512, &why);
    if (!core) return;
    if (setenv("OPENBLAS_CORETYPE", core, 1) || setenv(CHOSEN_ENV, why, 1)) return;
    execv("/proc/self/exe", argv);
    /* not re-executed (no /proc): carry on with the fallback kernels, and say which ran */
    unsetenv("OPENBLAS_CORETYPE");
    unsetenv(CHOSEN_ENV);
}

void sd_threads_choose(char **argv, int dense_large)
{
    const char *wp = getenv("OMP_WAIT_POLICY"), *off = getenv("SNAPDISK_OMP_WAIT");
    if (!dense_large || (wp && *wp) || (off && !strcmp(off, "default"))) return;
    if (setenv("OMP_WAIT_POLICY", "passive", 1)) return;
    execv("/proc/self/exe", argv);
    unsetenv("OMP_WAIT_POLICY"); /* (not re-executed: the default policy) */
}
