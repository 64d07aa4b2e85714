/* stability: the compressed band Hessian against a brute-force one, ARPACK against a dense
 * eigensolver, and the flat disk's spectrum below and above the threshold. */
#include "tests.h"
#include "relax.h"
#include "stability.h"
#include "flat.h"
#include "tasks.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void dsyev_(const char *jobz, const char *uplo, const int *n, double *a, const int *lda, double *w, double *work,
                   const int *lwork, int *info);

/* The eigenvalues (ascending, into w) of the symmetric n x n matrix A (overwritten), by LAPACK's
 * dsyev; returns its info (0: done). */
static int dense_eigenvalues(double *A, int n, double *w)
{
    int lwork = -1, info;
    double wq;
    dsyev_("N", "U", &n, A, &n, w, &wq, &lwork, &info);
    lwork = (int)wq;
    double *work = malloc(sizeof(double) * lwork);
    dsyev_("N", "U", &n, A, &n, w, work, &lwork, &info);
    free(work);
    return info;
}

/* relaxed curved state of a small disk: swollen beyond threshold, kicked, minimised */
static double *curved_state(const sd_mesh *m, sd_model *md, double alpha)
{
    double *x = malloc(sizeof(double) * 3 * (size_t)m->nv);
    memcpy(x, m->x0, sizeof(double) * 3 * (size_t)m->nv);
    for (int i = 0; i < m->nv; i++) x[3 * i + 2] = 0.05 * (1.0 - (m->x0[3 * i] * m->x0[3 * i] + m->x0[3 * i + 1] * m->x0[3 * i + 1]));
    sd_model_swell(md, alpha, SD_SWELL_INNER_OUTER);
    sd_relax_info info;
    sd_relax(md, x, NULL, 1e-10, 100000, &info);
    return x;
}

static double *dense_fd_hessian(const sd_model *md, const double *x0, double h)
{
    const int n = 3 * md->mesh->nv;
    double *H = malloc(sizeof(double) * (size_t)n * n), *x = malloc(sizeof(double) * n);
    double *gp = malloc(sizeof(double) * n), *gm = malloc(sizeof(double) * n);
    memcpy(x, x0, sizeof(double) * n);
    for (int j = 0; j < n; j++) {
        x[j] = x0[j] + h; sd_model_energy(md, x, gp, NULL);
        x[j] = x0[j] - h; sd_model_energy(md, x, gm, NULL);
        x[j] = x0[j];
        for (int i = 0; i < n; i++) H[(size_t)j * n + i] = (gp[i] - gm[i]) / (2 * h);
    }
    free(x); free(gp); free(gm);
    return H;
}

START_TEST(test_hessian_vs_dense)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 12, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 0.24, 150.0, 0);
    double *x = curved_state(m, md, 1.21);
    const int n = 3 * m->nv;
    const double h = 1e-4 * m->l0;
    sd_hess *hs = sd_hess_create(m);
    sd_hess_set_method(hs, SD_HESS_COLOURED); /* the compression itself; the local method is held to it below */
    ck_assert_int_eq(sd_hess_compute(hs, md, x, h), 0);
    double *H = dense_fd_hessian(md, x, h);
    double dmax = 0, hmax = 0, asym = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double sym = 0.5 * (H[(size_t)j * n + i] + H[(size_t)i * n + j]);
            dmax = fmax(dmax, fabs(sd_hess_get(hs, i, j) - sym));
            hmax = fmax(hmax, fabs(sym));
            asym = fmax(asym, fabs(H[(size_t)j * n + i] - H[(size_t)i * n + j]));
        }
    printf("MEASURED: band Hessian vs dense FD Hessian: max diff %.1e of max entry %.2e; asymmetry of FD %.1e (%d colours, half-bandwidth %d, %ld gradients)\n",
           dmax, hmax, asym, sd_hess_colours(hs), sd_hess_bandwidth(hs), sd_hess_nfev(hs));
    ck_assert_msg(dmax < 1e-9 * hmax, "band and dense Hessians differ by %.3e", dmax);
    ck_assert_msg(asym < 1e-6 * hmax, "FD Hessian asymmetric by %.3e", asym);
    /* dense eigenvalues of the symmetrised matrix */
    double *A = malloc(sizeof(double) * (size_t)n * n), *w = malloc(sizeof(double) * n);
    for (int i = 0; i < n; i++) for (int j = 0; j < n; j++) A[(size_t)j * n + i] = 0.5 * (H[(size_t)j * n + i] + H[(size_t)i * n + j]);
    ck_assert_int_eq(dense_eigenvalues(A, n, w), 0);
    int nzero = 0;
    for (int i = 0; i < n; i++) nzero += fabs(w[i]) < 1e-7 * w[n - 1];
    double lmin, lnr;
    ck_assert_int_eq(sd_hess_lowest(hs, x, &lmin, &lnr, err, sizeof err), 0);
    /* the smallest dense eigenvalue above the six rigid zero modes */
    double l7 = w[6];
    printf("MEASURED: dense spectrum: %d zero modes; lowest %.3e, 7th %.6e; ARPACK lambda_min %.3e, lambda_nonrigid %.6e\n", nzero,
           w[0], l7, lmin, lnr);
    ck_assert_int_eq(nzero, 6);
    ck_assert_double_eq_tol(lmin, w[0], 1e-8 * w[n - 1]);
    ck_assert_double_eq_tol(lnr, l7, 1e-8 * fabs(l7) + 1e-10 * w[n - 1]);
    free(A); free(w); free(H); free(x);
    sd_hess_free(hs);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* sd_hess_lowest_modes_from (the continuation's dome points: ARPACK from the last point's mode,
 * 12 Lanczos vectors) on the curved free disk of test_hessian_vs_dense against the dense spectrum
 * of its finite-difference Hessian: from the lowest mode itself, from it perturbed by 10 % of the
 * second, and from the second mode alone (orthogonal to the sought one: the lowest mode comes in
 * through the deterministic part mixed into the start, and here through rounding as well: without
 * the mix this disk still finds it), the lowest non-rigid eigenvalue within 1e-8 of the largest of
 * the dense one, as sd_hess_lowest_modes's; the mode returned is the same to 1e-6. */
START_TEST(test_lowest_modes_from)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 12, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 0.24, 150.0, 0);
    double *x = curved_state(m, md, 1.21);
    const int n = 3 * m->nv;
    const double h = 1e-4 * m->l0;
    sd_hess *hs = sd_hess_create(m);
    ck_assert_int_eq(sd_hess_compute(hs, md, x, h), 0);
    double *H = dense_fd_hessian(md, x, h), *w = malloc(sizeof(double) * n);
    for (int i = 0; i < n; i++) for (int j = 0; j < i; j++) H[(size_t)j * n + i] = H[(size_t)i * n + j] = 0.5 * (H[(size_t)j * n + i] + H[(size_t)i * n + j]);
    ck_assert_int_eq(dense_eigenvalues(H, n, w), 0);
    double lam[2], *vec = malloc(sizeof(double) * 2 * n), *st = malloc(sizeof(double) * n), *v1 = malloc(sizeof(double) * n);
    ck_assert_int_eq(sd_hess_lowest_modes(hs, x, 2, lam, vec, err, sizeof err), 0);
    const double scale = w[n - 1];
    ck_assert_double_eq_tol(lam[0], w[6], 1e-8 * scale);
    const double mix[3][2] = {{1.0, 0.0}, {1.0, 0.1}, {0.0, 1.0}};
    double worst = 0, worst_v = 0;
    for (int k = 0; k < 3; k++) {
        for (int i = 0; i < n; i++) st[i] = mix[k][0] * vec[i] + mix[k][1] * vec[n + i];
        double l;
        ck_assert_int_eq(sd_hess_lowest_modes_from(hs, x, 1, &l, v1, st, err, sizeof err), 0);
        double dot = 0;
        for (int i = 0; i < n; i++) dot += v1[i] * vec[i];
        printf("MEASURED: lowest mode from a start (%.1f mode 1 + %.1f mode 2): lambda %.10e, dense %.10e (difference %.1e of the largest), |<v, v_1>| %.9f\n",
               mix[k][0], mix[k][1], l, w[6], fabs(l - w[6]) / scale, fabs(dot));
        worst = fmax(worst, fabs(l - w[6]) / scale);
        worst_v = fmax(worst_v, 1.0 - fabs(dot));
    }
    ck_assert_double_le(worst, 1e-8);
    ck_assert_double_le(worst_v, 1e-6);
    free(H); free(w); free(vec); free(st); free(v1); free(x);
    sd_hess_free(hs);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

START_TEST(test_flat_spectrum)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 30, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 0.24, 600.0, 0);
    sd_hess *hs = sd_hess_create(m);
    double *x = malloc(sizeof(double) * 3 * (size_t)m->nv);
    memcpy(x, m->x0, sizeof(double) * 3 * (size_t)m->nv);
    sd_params p;
    sd_params_defaults(&p);
    double ac;
    int nfe;
    ck_assert_int_eq(sd_critical_alpha(m, &p, 0.24, 600.0, 0, 1.5, &ac, &nfe, err, sizeof err), 0);
    double lam_below, lam_above, lmin_below, lmin_above;
    /* below the threshold: only the rigid zero modes at zero, the rest positive */
    ck_assert_int_eq(sd_flat_lambda(md, 1.0 + 0.7 * (ac - 1.0), x, 1e-10, 100000, &lam_below, err, sizeof err), 0);
    ck_assert_int_eq(sd_hess_compute(hs, md, x, 0), 0);
    ck_assert_int_eq(sd_hess_lowest(hs, x, &lmin_below, NULL, err, sizeof err), 0);
    ck_assert_int_eq(sd_flat_lambda(md, 1.0 + 1.3 * (ac - 1.0), x, 1e-10, 100000, &lam_above, err, sizeof err), 0);
    ck_assert_int_eq(sd_hess_compute(hs, md, x, 0), 0);
    ck_assert_int_eq(sd_hess_lowest(hs, x, &lmin_above, NULL, err, sizeof err), 0);
    printf("MEASURED: flat disk n_B=30, alpha_c,e=%.6f: below (0.7): lambda_min %.1e, lambda_nonrigid %.3e; above (1.3): lambda_min %.3e\n",
           ac, lmin_below, lam_below, lmin_above);
    ck_assert_double_eq_tol(lmin_below, 0.0, 1e-9);
    ck_assert(lam_below > 1e-6);
    ck_assert(lmin_above < -1e-6);
    ck_assert(lam_above < -1e-6);
    free(x);
    sd_hess_free(hs);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* The default (local) Hessian, assembled term by term, against the whole-gradient coloured differences,
 * on a dome of a free disk and on a framed disk whose centre sits in the attraction's well (sigma well
 * below the mesh spacing, where the coloured method has to shrink its step); and bit for bit the same
 * on one and two threads. */
static double max_band_diff(const sd_hess *a, const sd_hess *b, int n, const int *held, double *amax)
{
    double d = 0;
    *amax = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            if (held && (held[i] || held[j])) continue;
            d = fmax(d, fabs(sd_hess_get(a, i, j) - sd_hess_get(b, i, j)));
            *amax = fmax(*amax, fabs(sd_hess_get(b, i, j)));
        }
    return d;
}

START_TEST(test_hessian_local_vs_coloured)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 18, 0.5, err, sizeof err), 0);
    const int n = 3 * m->nv;
    for (int framed = 0; framed < 2; framed++) {
        sd_model *md = sd_model_create(m, framed ? 1.0 : 0.24, framed ? 1066.0 : 150.0, 0);
        if (framed) ck_assert_int_eq(sd_model_frame(md, 0, 1, 4e-4, 0.01, 0.3, 0), 0);
        double *x = curved_state(m, md, framed ? 1.05 : 1.21);
        sd_hess *hl = sd_hess_create(m), *hc = sd_hess_create(m);
        sd_hess_set_method(hc, SD_HESS_COLOURED);
        ck_assert_int_eq(sd_hess_compute(hc, md, x, 0), 0);
        omp_set_num_threads(1);
        ck_assert_int_eq(sd_hess_compute(hl, md, x, 0), 0);
        double *band1 = malloc(sizeof(double) * (size_t)n * n);
        for (int i = 0; i < n; i++) for (int j = 0; j < n; j++) band1[(size_t)i * n + j] = sd_hess_get(hl, i, j);
        omp_set_num_threads(2);
        ck_assert_int_eq(sd_hess_compute(hl, md, x, 0), 0);
        long same = 0;
        for (int i = 0; i < n; i++) for (int j = 0; j < n; j++) same += band1[(size_t)i * n + j] == sd_hess_get(hl, i, j);
        double amax, d = max_band_diff(hl, hc, n, md->fixed, &amax), zmin = INFINITY;
        for (int i = 0; i < m->nv; i++) zmin = fmin(zmin, x[3 * i + 2]);
        printf("MEASURED: %s disk n_B=18 (z_min %.2e): local Hessian vs coloured: max diff %.2e of max entry %.3e (%.1e relative); "
               "%ld of %ld entries equal on 1 and 2 threads; %ld vs %ld gradient evaluations\n",
               framed ? "framed, attracted" : "free, dome", zmin, d, amax, d / amax, same, (long)n * n, sd_hess_nfev(hl), sd_hess_nfev(hc));
        ck_assert_msg(d < 1e-7 * amax, "local and coloured Hessians differ by %.3e (max entry %.3e)", d, amax);
        ck_assert_int_eq(same, (long)n * n);
        free(band1); free(x);
        sd_hess_free(hl); sd_hess_free(hc);
        sd_model_free(md);
    }
    sd_mesh_free(m);
}
END_TEST

/* The banded determinant of a framed disk's Hessian over its free coordinates against the dense
 * spectrum of the same block: log |det| = sum log |w_i|, sign = (-1)^(number of negative w_i), at a
 * stable flat state and at an unstable one (the flat disk swollen past alpha_c,f, several negative
 * modes). */
START_TEST(test_hessian_logdet)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 12, 0.5, err, sizeof err), 0);
    const int n = 3 * m->nv;
    sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
    ck_assert_int_eq(sd_model_frame(md, 0, 1, 4e-4, 0.01, 0.3, 0), 0);
    int *F = malloc(sizeof(int) * (size_t)n), nf = 0;
    for (int k = 0; k < n; k++) if (!md->fixed[k]) F[nf++] = k;
    const double alphas[2] = {1.0, 1.08};
    for (int q = 0; q < 2; q++) {
        sd_model_swell(md, alphas[q], SD_SWELL_INNER_OUTER);
        sd_hess *hs = sd_hess_create(m);
        ck_assert_int_eq(sd_hess_compute(hs, md, m->x0, 0), 0);
        double la;
        int sg;
        ck_assert_int_eq(sd_hess_logdet(hs, &la, &sg, err, sizeof err), 0);
        double *A = malloc(sizeof(double) * (size_t)nf * nf), *w = malloc(sizeof(double) * nf);
        for (int i = 0; i < nf; i++) for (int j = 0; j < nf; j++) A[(size_t)j * nf + i] = sd_hess_get(hs, F[i], F[j]);
        ck_assert_int_eq(dense_eigenvalues(A, nf, w), 0);
        double ld = 0;
        int neg = 0;
        for (int i = 0; i < nf; i++) { ld += log(fabs(w[i])); neg += w[i] < 0; }
        printf("MEASURED: framed disk n_B=12 at alpha = %g (%d free coordinates, %d negative eigenvalues): banded log|det H| %.12g sign %+d; dense %.12g sign %+d\n",
               alphas[q], nf, neg, la, sg, ld, neg % 2 ? -1 : 1);
        ck_assert_double_eq_tol(la, ld, 1e-9 * fabs(ld) + 1e-9);
        ck_assert_int_eq(sg, neg % 2 ? -1 : 1);
        if (q == 1) ck_assert_int_gt(neg, 0);
        free(A); free(w);
        sd_hess_free(hs);
    }
    free(F);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST


/* The rounding floor of a minimisation (relax.h): L-BFGS driven to its rounding limit (grad_tol
 * 1e-14, out of reach) on fig 5's disk (k_in/k_out = 0.24, gamma_FvK = 600), flat at alpha = 1.03
 * and curved at 1.06, stops within [0.1, SD_RELAX_FLOOR_FACTOR] times sqrt(2 lambda_max eps
 * sum |E_t|) at n_B = 24 to 80; and the Gershgorin bound lies at or above the largest eigenvalue of
 * the dense Hessian (LAPACK), within a factor of 3. */
START_TEST(test_rounding_floor)
{
    const int nbs[3] = {24, 40, 80};
    for (int k = 0; k < 3; k++)
        for (int curved = 0; curved < 2; curved++) {
            char err[256];
            sd_mesh *m = NULL;
            ck_assert_int_eq(sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err), 0);
            sd_model *md = sd_model_create(m, 0.24, 600, 0);
            const double alpha = curved ? 1.06 : 1.03;
            double *x = curved ? curved_state(m, md, alpha) : malloc(sizeof(double) * 3 * (size_t)m->nv);
            if (!curved) {
                sd_model_swell(md, alpha, SD_SWELL_INNER_OUTER);
                memcpy(x, m->x0, sizeof(double) * 3 * (size_t)m->nv);
                gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
                gsl_rng_set(rng, 1);
                sd_kick(x, m->nv, 1e-4, rng, NULL);
                gsl_rng_free(rng);
            }
            sd_relax_info ri;
            const sd_status st = sd_relax(md, x, NULL, 1e-14, 200000, &ri);
            double parts[SD_NTERMS];
            sd_model_energy(md, x, NULL, parts);
            sd_hess *hs = sd_hess_create(m);
            ck_assert_int_eq(sd_hess_compute(hs, md, x, 0.0), 0);
            const double lmax = sd_hess_gershgorin(hs), fl = sd_relax_floor(parts, lmax), ratio = ri.gnorm / fl;
            double dz = 0;
            for (int i = 0; i < m->nv; i++) dz = fmax(dz, fabs(x[3 * i + 2]));
            printf("MEASURED: rounding floor, n_B = %d, alpha = %.2f (max |z| %.3f): L-BFGS %s at |grad E| = %.3e after %d iterations, floor %.3e "
                   "(lambda_max <= %.3g), ratio %.2f\n", nbs[k], alpha, dz, sd_relax_stop_name(&ri), ri.gnorm, ri.iter, fl, lmax, ratio);
            ck_assert(st == SD_NOT_CONVERGED && ri.rounding);
            ck_assert_msg(ratio >= 0.1 && ratio <= SD_RELAX_FLOOR_FACTOR, "ratio %.3g", ratio);
            if (k == 0) {
                /* the bound against the dense spectrum */
                const int n = 3 * m->nv;
                double *A = malloc(sizeof(double) * (size_t)n * n), *w = malloc(sizeof(double) * n);
                for (int i = 0; i < n; i++)
                    for (int j = 0; j < n; j++) A[(size_t)i * n + j] = sd_hess_get(hs, i, j);
                ck_assert_int_eq(dense_eigenvalues(A, n, w), 0);
                printf("MEASURED: Gershgorin bound %.4g against the largest eigenvalue %.4g (n_B = %d)\n", lmax, w[n - 1], nbs[k]);
                ck_assert_double_ge(lmax, w[n - 1] * (1 - 1e-12));
                ck_assert_double_le(lmax, 3 * w[n - 1]);
                free(A); free(w);
            }
            sd_hess_free(hs);
            free(x);
            sd_model_free(md);
            sd_mesh_free(m);
        }
}
END_TEST

Suite *suite_stability(void)
{
    Suite *s = suite_create("stability");
    TCase *tc = tcase_create("stability");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_hessian_vs_dense);
    tcase_add_test(tc, test_lowest_modes_from);
    tcase_add_test(tc, test_flat_spectrum);
    tcase_add_test(tc, test_hessian_local_vs_coloured);
    tcase_add_test(tc, test_hessian_logdet);
    tcase_add_test(tc, test_rounding_floor);
    suite_add_tcase(s, tc);
    return s;
}
