/* blaskernel: which OpenBLAS kernel family this process runs, and the choice made when OpenBLAS
 * does not know the CPU.
 *
 * OpenBLAS (built with DYNAMIC_ARCH, as Debian's) picks its kernels from the CPU model when the
 * library loads. A CPU newer than the library gets its oldest x86-64 kernels (Prescott: SSE3), the
 * same results to rounding but slower dense factorisations and products. OPENBLAS_CORETYPE, read
 * at load time, overrides the choice. sd_blas_choose: when OpenBLAS fell back to Prescott and
 * OPENBLAS_CORETYPE is unset, set it from the CPU's own flags (SkylakeX with AVX-512F, Haswell
 * with AVX2 and FMA) and execute the program again, once; SNAPDISK_BLAS_CORE=openblas turns this
 * off. Every output records the kernel family and who chose it (root attributes blas_core,
 * blas_core_source). */
#ifndef SD_BLASKERNEL_H
#define SD_BLASKERNEL_H

/* Call first in main with main's arguments; returns only when no re-execution is needed (or it failed). */
void sd_blas_choose(char **argv);
/* The choice itself: the family to force when OpenBLAS detected `detected` on a CPU with these flags
 * (NULL: keep OpenBLAS's), and in *why the source recorded for it. */
const char *sd_blas_pick(const char *detected, int avx2_fma, int avx512, const char **why);
/* Call in a run once its scene is known, with main's arguments and whether the run's dense work is
 * large (dense systems of SD_DENSE_LARGE_N unknowns or more, whose factorisations and products run
 * on OpenBLAS's threads: the snaps of a swimming disk of n_B >= 85). There OpenMP's threads, which
 * spin between parallel regions, take the cores OpenBLAS's threads need; so when OMP_WAIT_POLICY is
 * unset, it is set to passive and the program executed again, once (SNAPDISK_OMP_WAIT=default
 * turns this off). Returns only when no re-execution is needed (or it failed). The wait policy
 * changes when a thread runs, not what it computes. */
void sd_threads_choose(char **argv, int dense_large);
/* The kernel family OpenBLAS runs ("Haswell", "Prescott", ...). */
const char *sd_blas_core(void);
/* Who chose it: "openblas" (its own detection), "OPENBLAS_CORETYPE" (the environment) or
 * "snapdisk: AVX2+FMA" / "snapdisk: AVX-512F" (sd_blas_choose, over OpenBLAS's Prescott fallback). */
const char *sd_blas_core_source(void);

#endif
