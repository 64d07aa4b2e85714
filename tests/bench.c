/* make bench: rates of the hot kernels, as ratios and rates (never timed tests).
 *   the machine limit: the AVX-512 FMA peak on 1 and 2 threads, measured here;
 *   mobility product v = M f (matrix-free pair sum), 1 and 2 threads, against a plain reference
 *   pair sum compiled with the same flags in the same run (the machine's practical limit for this
 *   loop, cf. ../shared/design/PERFORMANCE.md: ~1.4e9 pairs/s per thread);
 *   the energy gradient (all terms) per vertex. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "energy.h"
#include "stokes.h"

/* the plain reference: the Rotne-Prager pair sum, i < j, on interleaved arrays, one thread */
static void plain_pair_sum(int n, const double *x, const double *f, double *v, double a)
{
    for (int i = 0; i < 3 * n; i++) v[i] = f[i];
    const double c3 = 0.5 * a * a * a;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            double dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1], dz = x[3 * i + 2] - x[3 * j + 2];
            double id = 1.0 / sqrt(dx * dx + dy * dy + dz * dz), id2 = id * id, t3 = c3 * id * id2;
            double iso = 0.75 * a * id + t3, rr = (0.75 * a * id - 3 * t3) * id2;
            double pj = rr * (dx * f[3 * j] + dy * f[3 * j + 1] + dz * f[3 * j + 2]);
            double pi = rr * (dx * f[3 * i] + dy * f[3 * i + 1] + dz * f[3 * i + 2]);
            v[3 * i] += iso * f[3 * j] + pj * dx; v[3 * i + 1] += iso * f[3 * j + 1] + pj * dy; v[3 * i + 2] += iso * f[3 * j + 2] + pj * dz;
            v[3 * j] += iso * f[3 * i] + pi * dx; v[3 * j + 1] += iso * f[3 * i + 1] + pi * dy; v[3 * j + 2] += iso * f[3 * i + 2] + pi * dz;
        }
}

#if defined(__x86_64__)
#include <immintrin.h>
/* the machine's FP64 peak: 16 independent AVX-512 FMA chains per thread (latency x pipes), in GFLOP/s */
__attribute__((target("avx512f,fma"))) static double fma_peak(int nth)
{
    const long iters = 20000000;
    double t0 = omp_get_wtime(), sink = 0;
#pragma omp parallel num_threads(nth) reduction(+ : sink)
    {
        __m512d acc[16], m = _mm512_set1_pd(0.999999), c = _mm512_set1_pd(1e-7);
        for (int k = 0; k < 16; k++) acc[k] = _mm512_set1_pd(1.0 + k);
        for (long it = 0; it < iters; it++)
#pragma GCC unroll 16
            for (int k = 0; k < 16; k++) acc[k] = _mm512_fmadd_pd(acc[k], m, c);
        for (int k = 0; k < 16; k++) sink += _mm512_reduce_add_pd(acc[k]);
    }
    double t = omp_get_wtime() - t0;
    if (sink == 42.0) printf("#\n"); /* keeps the loop alive */
    return 2.0 * 8 * 16 * (double)iters * nth / t / 1e9;
}
#endif

/* flops per pair of the symmetric Rotne-Prager pair sum, FMA = 2, sqrt and division = 1 each */
#define FLOPS_PER_PAIR 54.0

static double rate(int n, double seconds) { return 0.5 * n * (n - 1) / seconds; }

int main(void)
{
    const int sizes[2] = {1381, 4000};
    double peak[3] = {0, 0, 0};
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx512f")) {
        for (int k = 0; k < 3; k++) { /* the best of three: the second vCPU is shared and noisy */
            double p1 = fma_peak(1), p2 = fma_peak(2);
            peak[1] = p1 > peak[1] ? p1 : peak[1]; peak[2] = p2 > peak[2] ? p2 : peak[2];
        }
        printf("# machine limit\tthreads\tGFLOP_per_s\n");
        printf("fma_peak_avx512\t1\t%.1f\nfma_peak_avx512\t2\t%.1f\n", peak[1], peak[2]);
    }
#endif
    printf("# kernel\tN\tthreads\tpairs_per_s\tratio_to_plain_1thread\tGFLOP_per_s\tfraction_of_fma_peak\n");
    for (int s = 0; s < 2; s++) {
        int n = sizes[s];
        double *x = malloc(sizeof(double) * 3 * n), *f = malloc(sizeof(double) * 3 * n), *v = malloc(sizeof(double) * 3 * n);
        srand(5);
        for (int i = 0; i < 3 * n; i++) { x[i] = 3.0 * rand() / RAND_MAX; f[i] = rand() / (double)RAND_MAX - 0.5; }
        int reps = n < 2000 ? 60 : 8;
        double t0 = omp_get_wtime();
        for (int r = 0; r < reps; r++) plain_pair_sum(n, x, f, v, 1e-3);
        double tp = (omp_get_wtime() - t0) / reps, rp = rate(n, tp);
        printf("plain_pair_sum\t%d\t1\t%.3e\t1.00\t%.1f\t%.3f\n", n, rp, rp * FLOPS_PER_PAIR / 1e9,
               peak[1] > 0 ? rp * FLOPS_PER_PAIR / 1e9 / peak[1] : NAN);
        for (int th = 1; th <= 2; th++) {
            sd_stokes st = {1e-3, 1.0, SD_MOB_RPY, th};
            sd_stokes_ws *w = sd_stokes_ws_create(n, th);
            sd_stokes_apply(&st, w, n, x, f, v);
            t0 = omp_get_wtime();
            for (int r = 0; r < reps; r++) sd_stokes_apply(&st, w, n, x, f, v);
            double t = (omp_get_wtime() - t0) / reps;
            double g = rate(n, t) * FLOPS_PER_PAIR / 1e9;
            printf("sd_stokes_apply\t%d\t%d\t%.3e\t%.2f\t%.1f\t%.3f\n", n, th, rate(n, t), rate(n, t) / rp, g,
                   peak[th] > 0 ? g / peak[th] : NAN);
            sd_stokes_ws_free(w);
        }
        free(x); free(f); free(v);
    }
    /* energy gradient */
    const int nbs[3] = {60, 120, 240};
    printf("# kernel\tn_B\tvertices\tgradients_per_s\tvertex_gradients_per_s\n");
    for (int k = 0; k < 3; k++) {
        char err[256];
        sd_mesh *m;
        if (sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err)) { fprintf(stderr, "%s\n", err); return 1; }
        sd_model *md = sd_model_create(m, 0.24, 600, 0);
        sd_model_swell(md, 1.03, SD_SWELL_INNER_OUTER);
        double *x = malloc(sizeof(double) * 3 * m->nv), *g = malloc(sizeof(double) * 3 * m->nv);
        for (int i = 0; i < 3 * m->nv; i++) x[i] = m->x0[i] + ((i % 3) == 2 ? 0.01 * sin(i) : 0.0);
        int reps = 20000000 / m->nv;
        double t0 = omp_get_wtime();
        for (int r = 0; r < reps; r++) sd_model_energy(md, x, g, NULL);
        double t = (omp_get_wtime() - t0) / reps;
        printf("energy_gradient\t%d\t%d\t%.3e\t%.3e\n", nbs[k], m->nv, 1.0 / t, m->nv / t);
        free(x); free(g);
        sd_model_free(md);
        sd_mesh_free(m);
    }
    return 0;
}
