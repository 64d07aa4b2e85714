/* make bench: rates of the hot kernels, as ratios and rates (never timed tests).
 *   the machine limit: the AVX-512 FMA peak on 1 and 2 threads, measured here;
 *   mobility product v = M f (matrix-free pair sum), 1 and 2 threads, against a plain reference
 *   pair sum compiled with the same flags in the same run (the machine's practical limit for this
 *   loop: ~0.7e9 unique pairs/s per thread on the machine of docs/targets.md, 1.4e9 ordered);
 *   the energy gradient (all terms) per vertex;
 *   the rigid translation of a chord at n_B = 120, iterative against direct. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_rng.h>
#include <string.h>

#include "energy.h"
#include "relax.h"
#include "stability.h"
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

/* Cost growth with N: each stage at n_B = 24 .. 240, the time against the vertex count, and the
 * exponent of a least-squares fit t ~ N^p (log-log). The model is fig 5's (k_in/k_out = 0.24,
 * gamma_FvK = 600) at alpha = 1.01, below the threshold: a kicked flat disk. */
static void stage_costs(void)
{
    enum { NS = 5, NST = 7 };
    const int nbs[NS] = {24, 40, 60, 120, 240};
    const char *stage[NST] = {"mesh", "energy_gradient", "minimisation", "hessian_lowest_eigenvalue", "mobility_product_1thread",
                              "hessian_build_local", "hessian_build_coloured"};
    double t[NST][NS], nvs[NS];
    printf("# stage\tn_B\tvertices\tseconds\twork\n");
    for (int k = 0; k < NS; k++) {
        char err[256];
        sd_mesh *m = NULL;
        double t0 = omp_get_wtime();
        int reps = 0;
        do { if (m) sd_mesh_free(m); if (sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err)) { fprintf(stderr, "%s\n", err); return; } reps++; }
        while (omp_get_wtime() - t0 < 0.2);
        t[0][k] = (omp_get_wtime() - t0) / reps;
        nvs[k] = m->nv;
        printf("stage_cost\t%s\t%d\t%d\t%.4e\t%d triangulations\n", stage[0], nbs[k], m->nv, t[0][k], reps);
        sd_model *md = sd_model_create(m, 0.24, 600, 0);
        sd_model_swell(md, 1.01, SD_SWELL_INNER_OUTER);
        const int n = 3 * m->nv;
        double *x = malloc(sizeof(double) * n), *g = malloc(sizeof(double) * n);
        memcpy(x, m->x0, sizeof(double) * n);
        gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(rng, 1);
        sd_kick(x, m->nv, 1e-4, rng, NULL);
        reps = 0; t0 = omp_get_wtime();
        do { sd_model_energy(md, x, g, NULL); reps++; } while (omp_get_wtime() - t0 < 0.2);
        t[1][k] = (omp_get_wtime() - t0) / reps;
        printf("stage_cost\t%s\t%d\t%d\t%.4e\t%d evaluations\n", stage[1], nbs[k], m->nv, t[1][k], reps);
        sd_relax_info ri;
        t0 = omp_get_wtime();
        sd_relax(md, x, NULL, 1e-8, 20000, &ri);
        t[2][k] = omp_get_wtime() - t0;
        printf("stage_cost\t%s\t%d\t%d\t%.4e\t%d iterations, %ld evaluations, |grad E| %.1e (%s)\n", stage[2], nbs[k], m->nv, t[2][k], ri.iter,
               ri.nfev, ri.gnorm, sd_relax_stop_name(&ri));
        sd_hess *hs = sd_hess_create(m);
        double lmin, lnr;
        t0 = omp_get_wtime();
        int hr = sd_hess_compute(hs, md, x, 0.0) || sd_hess_lowest(hs, x, &lmin, &lnr, err, sizeof err);
        t[3][k] = omp_get_wtime() - t0;
        printf("stage_cost\t%s\t%d\t%d\t%.4e\t%ld gradient evaluations, bandwidth %d%s\n", stage[3], nbs[k], m->nv, t[3][k], sd_hess_nfev(hs),
               sd_hess_bandwidth(hs), hr ? " (failed)" : "");
        /* the Hessian alone, both methods (the term-by-term default and the whole-gradient colour classes it replaced) */
        for (int meth = 0; meth < 2; meth++) {
            sd_hess_set_method(hs, meth ? SD_HESS_COLOURED : SD_HESS_LOCAL);
            reps = 0; t0 = omp_get_wtime();
            do { sd_hess_compute(hs, md, x, 0.0); reps++; } while (omp_get_wtime() - t0 < 0.3);
            t[5 + meth][k] = (omp_get_wtime() - t0) / reps;
            printf("stage_cost\t%s\t%d\t%d\t%.4e\t%d builds, %ld gradient evaluations each%s\n", stage[5 + meth], nbs[k], m->nv, t[5 + meth][k], reps,
                   sd_hess_nfev(hs), meth ? "" : " (bending-gradient equivalents)");
        }
        printf("hessian_speedup\t%d\t%.2f\tcoloured / local build time\n", nbs[k], t[6][k] / t[5][k]);
        sd_hess_free(hs);
        sd_stokes st = {0.1 * m->l0, 1.0, SD_MOB_RPY, 1};
        sd_stokes_ws *w = sd_stokes_ws_create(m->nv, 1);
        reps = 0; t0 = omp_get_wtime();
        double *v = malloc(sizeof(double) * n);
        do { sd_stokes_apply(&st, w, m->nv, x, g, v); reps++; } while (omp_get_wtime() - t0 < 0.2);
        free(v);
        t[4][k] = (omp_get_wtime() - t0) / reps;
        printf("stage_cost\t%s\t%d\t%d\t%.4e\t%d products\n", stage[4], nbs[k], m->nv, t[4][k], reps);
        sd_stokes_ws_free(w);
        gsl_rng_free(rng);
        free(x); free(g);
        sd_model_free(md);
        sd_mesh_free(m);
    }
    printf("# stage\texponent_p_of_t~N^p\tfrom_n_B\tto_n_B\n");
    for (int s = 0; s < NST; s++) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int k = 0; k < NS; k++) {
            double lx = log(nvs[k]), ly = log(t[s][k]);
            sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
        }
        printf("stage_exponent\t%s\t%.2f\t%d\t%d\n", stage[s], (NS * sxy - sx * sy) / (NS * sxx - sx * sx), nbs[0], nbs[NS - 1]);
    }
}


extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void openblas_set_num_threads(int);

/* The rigid translation of a chord (sd_stokes_rigid_translation) at n_B = 120 (4143 unknowns),
 * along twelve shapes a chord apart (a dome growing by 2e-3 R, the disk swelling by 5e-4 per chord):
 * the iterative solve (CG preconditioned by an earlier factor) per call, against the direct one it
 * replaces above 2048 unknowns, the matrix assembled and factored per call on one and on two
 * threads. */
static void rigid_translation_cost(void)
{
    char err[256];
    sd_mesh *m;
    if (sd_mesh_disk(&m, 120, 0.5, err, sizeof err)) { fprintf(stderr, "%s\n", err); return; }
    const int n = m->nv, N = 3 * n, K = 12;
    double *x = malloc(sizeof(double) * N), *dx = malloc(sizeof(double) * N), *M = malloc(sizeof(double) * (size_t)N * N);
    sd_stokes st = {0.1 * m->l0, 1.0, SD_MOB_RPY, 2};
    double t_direct[3] = {0, 0, 0}, t_it = 0;
    long s0, i0, f0, s1, i1, f1;
    sd_stokes_rt_stats(&s0, &i0, &f0);
    for (int k = 0; k < K; k++) {
        for (int i = 0; i < n; i++) {
            const double X = m->x0[3 * i], Y = m->x0[3 * i + 1], r2 = X * X + Y * Y, sc = 1.0 + 5e-4 * k;
            x[3 * i] = sc * X; x[3 * i + 1] = sc * Y; x[3 * i + 2] = 2e-3 * k * (1.0 - r2);
            dx[3 * i] = 5e-4 * X; dx[3 * i + 1] = 5e-4 * Y; dx[3 * i + 2] = 2e-3 * (1.0 - r2);
        }
        double dZ[3], t0 = omp_get_wtime();
        sd_stokes_rigid_translation(&st, n, x, dx, dZ, err, sizeof err);
        if (k > 0) t_it += omp_get_wtime() - t0; /* (the first call factors) */
        for (int th = 1; th <= 2 && k < 3; th++) {
            int info;
            t0 = omp_get_wtime();
            sd_stokes_matrix(&st, n, x, M);
            openblas_set_num_threads(th);
            dpotrf_("L", &N, M, &N, &info);
            openblas_set_num_threads(1);
            t_direct[th] += (omp_get_wtime() - t0) / 3;
        }
    }
    sd_stokes_rt_stats(&s1, &i1, &f1);
    t_it /= K - 1;
    printf("# rigid translation per chord\tn_B\tunknowns\tseconds\tratio_to_direct_1thread\twork\n");
    printf("rigid_translation_direct\t120\t%d\t%.4e\t1.00\tassembled and factored, 1 thread\n", N, t_direct[1]);
    printf("rigid_translation_direct\t120\t%d\t%.4e\t%.2f\tassembled and factored, 2 threads\n", N, t_direct[2], t_direct[2] / t_direct[1]);
    printf("rigid_translation_iterative\t120\t%d\t%.4e\t%.2f\t%.1f CG iterations per call, %ld factorisations in %ld calls (2 threads)\n", N, t_it,
           t_it / t_direct[1], (double)(i1 - i0) / (double)(s1 - s0), f1 - f0, s1 - s0);
    free(x); free(dx); free(M);
    sd_mesh_free(m);
}

/* The continuation's rigid translation below 2048 unknowns (sd_stokes_rigid_translation_warm: CG
 * preconditioned by an earlier chord's single precision factor) at fig 10's paper mesh (n_B = 60,
 * 1173 unknowns), one thread, along 40 shapes a chord apart (a dome growing by 1e-3 R, the disk
 * swelling by 5e-5 per chord), against the direct solve of sd_stokes_rigid_translation (the matrix
 * assembled and factored per call) at the same shapes. */
static void rigid_translation_warm_cost(void)
{
    char err[256];
    sd_mesh *m;
    if (sd_mesh_disk(&m, 60, 0.5, err, sizeof err)) { fprintf(stderr, "%s\n", err); return; }
    enum { K = 40 };
    const int n = m->nv, N = 3 * n;
    double *x = malloc(sizeof(double) * N), *dx = malloc(sizeof(double) * N);
    sd_stokes st = {0.1 * m->l0, 1.0, SD_MOB_RPY, 1};
    double t[2] = {0, 0}, worst = 0, dZ[2][K][3];
    long s0, i0, f0, s1 = 0, i1 = 0, f1 = 0;
    sd_stokes_rt_stats(&s0, &i0, &f0);
    /* the warm sequence first, then the direct one (a direct solve leaves no factor to the next call) */
    for (int w = 1; w >= 0; w--) {
        for (int k = 0; k < K; k++) {
            for (int i = 0; i < n; i++) {
                const double X = m->x0[3 * i], Y = m->x0[3 * i + 1], r2 = X * X + Y * Y, sc = 1.0 + 5e-5 * k;
                x[3 * i] = sc * X; x[3 * i + 1] = sc * Y; x[3 * i + 2] = 1e-3 * k * (1.0 - r2);
                dx[3 * i] = 5e-5 * X; dx[3 * i + 1] = 5e-5 * Y; dx[3 * i + 2] = 1e-3 * (1.0 - r2);
            }
            const double t0 = omp_get_wtime();
            (w ? sd_stokes_rigid_translation_warm : sd_stokes_rigid_translation)(&st, n, x, dx, dZ[w][k], err, sizeof err);
            t[w] += omp_get_wtime() - t0;
        }
        if (w) sd_stokes_rt_stats(&s1, &i1, &f1);
    }
    for (int k = 0; k < K; k++) {
        const double nr = sqrt(dZ[0][k][0] * dZ[0][k][0] + dZ[0][k][1] * dZ[0][k][1] + dZ[0][k][2] * dZ[0][k][2]);
        for (int c = 0; c < 3; c++) worst = fmax(worst, fabs(dZ[1][k][c] - dZ[0][k][c]) / nr);
    }
    printf("rigid_translation_direct\t60\t%d\t%.4e\t1.00\tassembled and factored, 1 thread\n", N, t[0] / K);
    printf("rigid_translation_warm\t60\t%d\t%.4e\t%.2f\t%.1f CG iterations per call, %ld factorisations in %d calls (1 thread; dZ within %.1e of the direct one)\n", N,
           t[1] / K, t[1] / t[0], (double)(i1 - i0) / K, f1 - f0, (int)K, worst);
    free(x); free(dx);
    sd_mesh_free(m);
}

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
    rigid_translation_cost();
    rigid_translation_warm_cost();
    stage_costs();
    return 0;
}
