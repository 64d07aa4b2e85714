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
/* The kernel family OpenBLAS runs ("Haswell", "Prescott", ...). */
const char *sd_blas_core(void);
/* Who chose it: "openblas" (its own detection), "OPENBLAS_CORETYPE" (the environment) or
 * "snapdisk: AVX2+FMA" / "snapdisk: AVX-512F" (sd_blas_choose, over OpenBLAS's Prescott fallback). */
const char *sd_blas_core_source(void);

#endif
