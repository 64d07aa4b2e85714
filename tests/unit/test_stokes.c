/* stokes and swim: the Rotne-Prager mobility against its definition, the drag of a bead disk
 * against the exact thin-disk values, and the swimmer's force balance, kinematics and the
 * scallop theorem. */
#include "tests.h"
#include "swim.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a, const int *lda, double *b, const int *ldb, int *info);

static double *cloud(int n, double box, unsigned seed)
{
    double *x = malloc(sizeof(double) * 3 * n);
    srand(seed);
    for (int i = 0; i < 3 * n; i++) x[i] = box * rand() / (double)RAND_MAX;
    return x;
}

START_TEST(test_mobility_definition)
{
    for (int kind = 0; kind < 2; kind++) {
        sd_stokes s = {0.0137, 1.0, kind ? SD_MOB_PAPER : SD_MOB_RPY, 2};
        const double mu0 = 1.0 / (6 * M_PI * s.a), a = s.a, c = kind ? 0.25 : 0.5;
        /* two beads a distance d apart along x */
        const double d = 0.0811;
        double x[6] = {0, 0, 0, d, 0, 0}, f[6] = {0.37, -0.21, 0.55, 0, 0, 0}, v[6];
        sd_stokes_ws *w = sd_stokes_ws_create(2, 2);
        ck_assert_int_eq(sd_stokes_apply(&s, w, 2, x, f, v), 0);
        double par = mu0 * (1.5 * a / d - 2 * c * pow(a / d, 3)), perp = mu0 * (0.75 * a / d + c * pow(a / d, 3));
        ck_assert_double_eq_tol(v[3], par * f[0], 1e-14 * mu0);
        ck_assert_double_eq_tol(v[4], perp * f[1], 1e-14 * mu0);
        ck_assert_double_eq_tol(v[5], perp * f[2], 1e-14 * mu0);
        ck_assert_double_eq_tol(v[0], mu0 * f[0], 1e-14 * mu0);
        sd_stokes_ws_free(w);
        /* a cloud: matrix-free = assembled, symmetric, positive definite (no overlaps) */
        const int n = 150;
        double *X = cloud(n, 2.0, 7 + kind), *F = cloud(n, 1.0, 9), *V = malloc(sizeof(double) * 3 * n);
        for (int i = 0; i < 3 * n; i++) F[i] -= 0.5;
        ck_assert(sd_stokes_min_distance(n, X) > 2 * a);
        double *M = malloc(sizeof(double) * 9 * n * n);
        sd_stokes_matrix(&s, n, X, M);
        double asym = 0, err = 0, vmax = 0;
        for (int i = 0; i < 3 * n; i++)
            for (int j = 0; j < 3 * n; j++) asym = fmax(asym, fabs(M[(size_t)i * 3 * n + j] - M[(size_t)j * 3 * n + i]));
        /* both pair-sum kernels (AVX-512 intrinsics where the CPU has them, and the portable one) */
        for (int kt = 0; kt < 4; kt++) {
            const int th = 1 + kt % 2;
            if (kt < 2) unsetenv("SD_NO_AVX512"); else setenv("SD_NO_AVX512", "1", 1);
            s.nthreads = th;
            w = sd_stokes_ws_create(n, th);
            ck_assert_int_eq(sd_stokes_apply(&s, w, n, X, F, V), 0);
            for (int i = 0; i < 3 * n; i++) {
                double r = 0;
                for (int j = 0; j < 3 * n; j++) r += M[(size_t)i * 3 * n + j] * F[j];
                err = fmax(err, fabs(r - V[i]));
                vmax = fmax(vmax, fabs(r));
            }
            sd_stokes_ws_free(w);
        }
        unsetenv("SD_NO_AVX512");
        /* selected rows (the swimmer's frame beads): the same rows of the assembled product */
        int rows[5] = {0, 17, 42, 99, n - 1};
        double Vr[15], err_rows = 0;
        w = sd_stokes_ws_create(n, 1);
        sd_stokes_apply_rows(&s, w, n, X, F, 5, rows, Vr);
        sd_stokes_ws_free(w);
        for (int k = 0; k < 5; k++)
            for (int p = 0; p < 3; p++) {
                double r = 0;
                for (int j = 0; j < 3 * n; j++) r += M[(size_t)(3 * rows[k] + p) * 3 * n + j] * F[j];
                err_rows = fmax(err_rows, fabs(r - Vr[3 * k + p]));
            }
        int N = 3 * n, info;
        dpotrf_("L", &N, M, &N, &info);
        printf("MEASURED: mobility '%s': asymmetry %.1e, matrix-free vs assembled %.1e, rows %.1e (relative), Cholesky info %d\n",
               kind ? "paper" : "rpy", asym, err / vmax, err_rows / vmax, info);
        ck_assert(asym < 1e-15 * mu0 && err < 1e-13 * vmax && err_rows < 1e-13 * vmax && info == 0);
        free(X); free(F); free(V); free(M);
    }
}
END_TEST

START_TEST(test_mobility_overlap)
{
    /* overlapping beads: the printed tensor is refused, RPY switches to Yamakawa's form and stays PD */
    const int n = 40;
    double *X = cloud(n, 0.1, 3), *F = cloud(n, 1.0, 4), *V = malloc(sizeof(double) * 3 * n), *M = malloc(sizeof(double) * 9 * n * n);
    sd_stokes s = {0.02, 1.0, SD_MOB_PAPER, 1};
    ck_assert(sd_stokes_min_distance(n, X) < 2 * s.a);
    for (int k = 0; k < 2; k++) { /* the overlap is found by both pair-sum kernels */
        if (k) setenv("SD_NO_AVX512", "1", 1); else unsetenv("SD_NO_AVX512");
        sd_stokes_ws *wk = sd_stokes_ws_create(n, 1);
        ck_assert_int_eq(sd_stokes_apply(&s, wk, n, X, F, V), 1);
        sd_stokes_ws_free(wk);
    }
    unsetenv("SD_NO_AVX512");
    sd_stokes_ws *w = sd_stokes_ws_create(n, 1);
    s.kind = SD_MOB_RPY;
    ck_assert_int_eq(sd_stokes_apply(&s, w, n, X, F, V), 0);
    sd_stokes_matrix(&s, n, X, M);
    double err = 0, vmax = 0;
    for (int i = 0; i < 3 * n; i++) {
        double r = 0;
        for (int j = 0; j < 3 * n; j++) r += M[(size_t)i * 3 * n + j] * F[j];
        err = fmax(err, fabs(r - V[i])); vmax = fmax(vmax, fabs(r));
    }
    /* the row product takes the same regularised form for the overlapping pairs */
    int rows[3] = {0, 11, n - 1};
    double Vr[9];
    sd_stokes_apply_rows(&s, w, n, X, F, 3, rows, Vr);
    for (int k = 0; k < 3; k++)
        for (int p = 0; p < 3; p++) ck_assert_double_eq_tol(Vr[3 * k + p], V[3 * rows[k] + p], 1e-13 * vmax);
    int N = 3 * n, info;
    dpotrf_("L", &N, M, &N, &info);
    ck_assert(err < 1e-13 * vmax);
    ck_assert_int_eq(info, 0);
    /* continuity of the RPY pair tensor at r = 2a */
    double r1[3] = {2 * s.a * (1 - 1e-9), 0, 0}, r2[3] = {2 * s.a * (1 + 1e-9), 0, 0}, B1[9], B2[9];
    sd_stokes_pair(&s, r1, B1);
    sd_stokes_pair(&s, r2, B2);
    for (int k = 0; k < 9; k++) ck_assert_double_eq_tol(B1[k], B2[k], 1e-7 * B1[0]);
    sd_stokes_ws_free(w);
    free(X); free(F); free(V); free(M);
}
END_TEST

START_TEST(test_far_field)
{
    /* the Legendre projection of u_r against the Stokeslet and the force dipole in closed form */
    sd_stokes s = {0.05, 1.0, SD_MOB_RPY, 1};
    const double F = 0.7, d = 0.3, c0[3] = {0, 0, 0};
    double x1[3] = {0.0, 0.0, 0.0}, f1[3] = {0, 0, F}, c[3];
    double x2[6] = {0, 0, d, 0, 0, -d}, f2[6] = {0, 0, F, 0, 0, -F};
    double worst_s = 0, worst_d = 0;
    for (double r = 10; r <= 160; r *= 2) {
        sd_stokes_legendre(&s, 1, x1, f1, c0, r, c);
        worst_s = fmax(worst_s, fabs(c[1] * 4 * M_PI * r / F - 1));
        ck_assert(fabs(c[0]) < 1e-12 && fabs(c[2]) < 1e-12);
        sd_stokes_legendre(&s, 2, x2, f2, c0, r, c);
        worst_d = fmax(worst_d, fabs(c[2] * 2 * M_PI * r * r / (F * d) - 1));
        ck_assert(fabs(c[1]) < 1e-12 * F);
        ck_assert(c[2] > 0); /* forces pointing apart: fluid expelled along the axis, a pusher */
    }
    printf("MEASURED: far field: Stokeslet c_1 4 pi r/F - 1 <= %.1e, force dipole c_2 2 pi r^2/(F d) - 1 <= %.1e (r = 10..160)\n", worst_s, worst_d);
    ck_assert(worst_s < 1e-4);
    ck_assert(worst_d < 2e-3);
}
END_TEST

START_TEST(test_flow_pipeline)
{
    /* the flow task on a tiny disk: force-free instants, no Stokeslet, p2 independent of r */
    char log[4096];
    const char *out = sd_test_tmp("/tmp/sd_test_flow.h5");
    ck_assert_msg(sd_test_run(sd_test_tmp("run tests/scenes/flow_small.cfg -o /tmp/sd_test_flow.h5 --quiet"), log, sizeof log) == 0, "%s", log);
    const char *who[2] = {"bead9", "disk"}, *ph[3] = {"12", "23", "31"};
    double worst_f = 0, worst_s = 0, worst_p = 0;
    for (int w = 0; w < 2; w++)
        for (int k = 0; k < 3; k++) {
            char n[64];
            snprintf(n, sizeof n, "%s_%s_force_total", who[w], ph[k]);
            worst_f = fmax(worst_f, sd_test_result(out, n));
            snprintf(n, sizeof n, "%s_%s_stokeslet", who[w], ph[k]);
            worst_s = fmax(worst_s, sd_test_result(out, n));
            snprintf(n, sizeof n, "gamma_%s_%s", who[w], ph[k]);
            ck_assert(isfinite(sd_test_result(out, n)));
            if (w == 0 && k == 0) continue; /* the flat 9-bead state has p2 = 0 exactly: no relative change */
            snprintf(n, sizeof n, "%s_%s_p2_change", who[w], ph[k]);
            worst_p = fmax(worst_p, sd_test_result(out, n));
        }
    /* the flat 9-bead state: all forces in the plane z = 0 carry no zz dipole */
    double g12 = sd_test_result(out, "gamma_bead9_12");
    printf("MEASURED: flow task: |sum f|/sum|f| <= %.1e, Stokeslet/sum|f| <= %.1e at r = 80, p2 change 40->80 R <= %.1e, gamma_bead9_12 = %.1e\n",
           worst_f, worst_s, worst_p, g12);
    ck_assert(worst_f < 1e-12);
    ck_assert(worst_s < 1e-3);
    ck_assert(worst_p < 1e-2);
    ck_assert(fabs(g12) < 1e-10);
    remove(out);
}
END_TEST

/* drag of the rigid flat bead disk translating with unit velocity along dir */
static double disk_drag(int nB, int dir)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, nB, 0.5, err, sizeof err), 0);
    const int n = m->nv, N = 3 * n;
    sd_stokes s = {0.1 * m->l0, 1.0, SD_MOB_RPY, 2};
    double *M = malloc(sizeof(double) * N * N), *b = calloc(N, sizeof(double));
    sd_stokes_matrix(&s, n, m->x0, M);
    for (int i = 0; i < n; i++) b[3 * i + dir] = 1.0;
    int info, one = 1;
    dpotrf_("L", &N, M, &N, &info);
    ck_assert_int_eq(info, 0);
    dpotrs_("L", &N, &one, M, &N, b, &N, &info);
    double F = 0;
    for (int i = 0; i < n; i++) F += b[3 * i + dir];
    free(M); free(b);
    sd_mesh_free(m);
    return F;
}

START_TEST(test_disk_drag)
{
    const int nbs[3] = {20, 40, 80};
    double Fb[3], Fe[3];
    for (int k = 0; k < 3; k++) { Fb[k] = disk_drag(nbs[k], 2) / 16.0; Fe[k] = disk_drag(nbs[k], 0) / (32.0 / 3.0); }
    printf("MEASURED: bead disk (a = 0.1 l0) drag / exact thin disk: broadside (16 eta R U) n_B=20,40,80: %.3f %.3f %.3f;"
           " edgewise (32/3 eta R U): %.3f %.3f %.3f\n", Fb[0], Fb[1], Fb[2], Fe[0], Fe[1], Fe[2]);
    /* the sparse bead sheet is slightly permeable: the drag approaches the solid disk's from below */
    for (int k = 0; k < 2; k++) { ck_assert(Fb[k + 1] > Fb[k]); ck_assert(Fe[k + 1] > Fe[k]); }
    ck_assert(Fb[2] < 1.02 && Fe[2] < 1.02);
    ck_assert(Fb[2] > 0.75 && Fe[2] > 0.75);
}
END_TEST

static sd_swimmer *small_swimmer(sd_mesh **mo, sd_model **mdo, int nB)
{
    char err[256];
    ck_assert_int_eq(sd_mesh_disk(mo, nB, 0.5, err, sizeof err), 0);
    *mdo = sd_model_create(*mo, 1.0, 1066.0, 0);
    ck_assert_int_eq(sd_model_frame(*mdo, 0, 1, 4e-7, 0.01, 0.2, 0), 0);
    (*mdo)->swell = SD_SWELL_HOMOGENEOUS;
    sd_stokes st = {0.1 * (*mo)->l0, 1.0, SD_MOB_RPY, 1};
    sd_swimmer *sw = sd_swimmer_create(*mdo, &st, err, sizeof err);
    ck_assert_msg(sw != NULL, "%s", err);
    return sw;
}

START_TEST(test_swimmer_force_free)
{
    sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw = small_swimmer(&m, &md, 20);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    sd_model_set_alpha(md, 1.0371);
    sd_swimmer_kick(sw, 3e-3, rng);
    const int n3 = 3 * m->nv;
    double *v = malloc(sizeof(double) * n3), *f = malloc(sizeof(double) * n3), U[3], ce, U2[3];
    ck_assert_int_eq(sd_swimmer_velocity(sw, v, U, f, &ce), 0);
    double F[3] = {0, 0, 0}, fmax_ = 0;
    for (int i = 0; i < m->nv; i++) for (int c = 0; c < 3; c++) { F[c] += f[3 * i + c]; fmax_ = fmax(fmax_, fabs(f[3 * i + c])); }
    double vmax = fmax(fabs(U[2]), 1e-300);
    for (int k = 0; k < n3; k++) vmax = fmax(vmax, fabs(v[k]));
    printf("MEASURED: swimmer total force |sum f| = %.1e (max bead force %.1e); frame constraint |v_b - U| = %.1e (max speed %.1e)\n",
           sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]), fmax_, ce, vmax);
    ck_assert(fabs(F[0]) + fabs(F[1]) + fabs(F[2]) < 1e-12 * fmax_);
    ck_assert(ce < 1e-10 * vmax);
    /* translation invariance */
    double d[3] = {0.31, -1.7, 2.9};
    sd_swimmer_translate(sw, d);
    ck_assert_int_eq(sd_swimmer_velocity(sw, v, U2, NULL, NULL), 0);
    for (int c = 0; c < 3; c++) ck_assert_double_eq_tol(U2[c], U[c], 1e-12 * vmax);
    gsl_rng_free(rng);
    free(v); free(f);
    sd_swimmer_free(sw);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

START_TEST(test_scallop_and_kinematics)
{
    sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw = small_swimmer(&m, &md, 16);
    const int n3 = 3 * m->nv;
    char err[256];
    /* three shapes: flat, a dome, a dome with a flattened centre (free vertices only) */
    double *A = malloc(sizeof(double) * n3), *B = malloc(sizeof(double) * n3), *C = malloc(sizeof(double) * n3);
    for (int i = 0; i < m->nv; i++) {
        double r = hypot(m->x0[3 * i], m->x0[3 * i + 1]);
        for (int c = 0; c < 3; c++) A[3 * i + c] = B[3 * i + c] = C[3 * i + c] = m->x0[3 * i + c];
        if (!md->fixed[3 * i]) { B[3 * i + 2] = 0.21 * (1 - r * r); C[3 * i + 2] = 0.21 * (1 - r * r) * fmin(1.0, r / 0.5); }
    }
    double c0[3], c1[3];
    /* reciprocal: A -> B -> A, and A -> B -> C -> B -> A */
    sd_swimmer_com(sw, c0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, B, 8, err, sizeof err), 0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, C, 8, err, sizeof err), 0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, B, 8, err, sizeof err), 0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, A, 8, err, sizeof err), 0);
    sd_swimmer_com(sw, c1);
    double recip = c1[2] - c0[2];
    /* non-reciprocal loop A -> B -> C -> A */
    sd_swimmer_com(sw, c0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, B, 8, err, sizeof err), 0);
    sd_swimmer_com(sw, c1);
    double up = c1[2] - c0[2];
    ck_assert_int_eq(sd_swimmer_shape_step(sw, C, 8, err, sizeof err), 0);
    ck_assert_int_eq(sd_swimmer_shape_step(sw, A, 8, err, sizeof err), 0);
    sd_swimmer_com(sw, c1);
    double loop = c1[2] - c0[2];
    printf("MEASURED: scallop: reciprocal stroke net %.1e R (stroke moves %.3e R); non-reciprocal loop A->B->C->A net %.3e R\n", recip, up, loop);
    ck_assert(fabs(recip) < 1e-13);
    ck_assert(fabs(loop) > 1e-6);
    /* the kinematic step against the dynamics: relax from equilibrium at alpha to alpha + 1e-3 by RKF45
     * (tight tolerances) and by the straight-line kinematic step: the displacements agree to O(step^2) */
    sd_swimmer_free(sw);
    sd_model_free(md);
    sd_mesh_free(m);
    sw = small_swimmer(&m, &md, 16);
    double *x = malloc(sizeof(double) * n3);
    sd_model_set_alpha(md, 1.05);
    memcpy(x, sd_swimmer_shape(sw), sizeof(double) * n3);
    for (int i = 0; i < m->nv; i++) if (!md->fixed[3 * i]) x[3 * i + 2] += 0.1 * (1 - pow(hypot(m->x0[3 * i], m->x0[3 * i + 1]), 2));
    sd_relax_dyn_info inf;
    memcpy(sd_swimmer_shape(sw), x, sizeof(double) * n3);
    ck_assert_int_eq(sd_swimmer_relax(sw, SD_INT_RKF45, 0.01, 1e-10, 1e-9, 10000000, &inf, err, sizeof err), 0);
    memcpy(A, sd_swimmer_shape(sw), sizeof(double) * n3);
    double dyn[2], kin[2];
    for (int q = 0; q < 2; q++) {
        double da = q ? 0.004 : 0.002;
        /* dynamics */
        memcpy(sd_swimmer_shape(sw), A, sizeof(double) * n3);
        sd_model_set_alpha(md, 1.05 + da);
        sd_swimmer_com(sw, c0);
        ck_assert_int_eq(sd_swimmer_relax(sw, SD_INT_RKF45, 0.01, 1e-11, 1e-10, 10000000, &inf, err, sizeof err), 0);
        sd_swimmer_com(sw, c1);
        dyn[q] = c1[2] - c0[2];
        memcpy(B, sd_swimmer_shape(sw), sizeof(double) * n3);
        /* kinematics along the straight line */
        memcpy(sd_swimmer_shape(sw), A, sizeof(double) * n3);
        sd_swimmer_com(sw, c0);
        ck_assert_int_eq(sd_swimmer_shape_step(sw, B, 1, err, sizeof err), 0);
        sd_swimmer_com(sw, c1);
        kin[q] = c1[2] - c0[2];
        sd_model_set_alpha(md, 1.05);
    }
    double e1 = fabs(dyn[0] - kin[0]) / fabs(dyn[0]), e2 = fabs(dyn[1] - kin[1]) / fabs(dyn[1]);
    printf("MEASURED: one alpha step by dynamics vs kinematic straight line: d_alpha=0.002: %.4e vs %.4e (rel. diff %.1e);"
           " 0.004: %.4e vs %.4e (%.1e)\n", dyn[0], kin[0], e1, dyn[1], kin[1], e2);
    ck_assert(e1 < 0.02 && e2 < 0.04);
    free(A); free(B); free(C); free(x);
    sd_swimmer_free(sw);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST


START_TEST(test_permeability)
{
    const int nbs[3] = {40, 80, 120};
    double pm[3];
    for (int k = 0; k < 3; k++) {
        char err[256];
        sd_mesh *m;
        ck_assert_int_eq(sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err), 0);
        sd_stokes st = {0.1 * m->l0, 1.0, SD_MOB_RPY, 2};
        pm[k] = sd_permeability(m, &st);
        sd_mesh_free(m);
    }
    printf("MEASURED: permeability |j_S/j_P| of the bead disk (a = 0.1 l0, broadside): n_B=40 %.3f, 80 %.3f, 120 %.3f (paper: < 0.2 for n_B > 100)\n",
           pm[0], pm[1], pm[2]);
    ck_assert(pm[2] < pm[1] && pm[1] < pm[0]);
    ck_assert(pm[2] < 0.2);
}
END_TEST


START_TEST(test_swim_pipeline)
{
    char log[4096];
    /* two quasi-static cycles of a tiny disk: consecutive cycles agree, the snap moves the swimmer up */
    ck_assert_msg(sd_test_run(sd_test_tmp("run tests/scenes/swim_small.cfg -o /tmp/sd_test_swim.h5 --quiet"), log, sizeof log) == 0, "%s", log);
    char cmd[600];
    snprintf(cmd, sizeof cmd, sd_test_tmp("%s export /tmp/sd_test_swim.h5 cycles | awk '!/^#/ {print $2}'"), sd_test_bin());
    FILE *f = popen(cmd, "r");
    double c1 = NAN, c2 = NAN;
    ck_assert_int_eq(fscanf(f, "%lf %lf", &c1, &c2), 2);
    pclose(f);
    snprintf(cmd, sizeof cmd, sd_test_tmp("%s results /tmp/sd_test_swim.h5 | awk -F'\t' '$1==\"z_com_max_cycle1\" {print $2}'"), sd_test_bin());
    f = popen(cmd, "r");
    double zmax = NAN;
    ck_assert_int_eq(fscanf(f, "%lf", &zmax), 1);
    pclose(f);
    printf("MEASURED: tiny swimmer (n_B=16, quasistatic): net per cycle %.3e, %.3e R; highest z_com after the snap %.3e R\n", c1, c2, zmax);
    ck_assert(zmax > 0);
    /* The kick protocol on this 16-bead toy has two outcomes per cycle, which the kicks decide (six
     * cycles: -1.49, +5.15, +2.49, -1.54, -1.43, -1.57 e-5 R; the two kinds of snap differ in duration,
     * tau_h 1.4e3 against 1.9-2.0e3): its cycles agree in magnitude, not in sign. (They had agreed to
     * 50 % while some minimisations stopped at a failed line search; see sd_relax.) */
    ck_assert(isfinite(c1) && isfinite(c2) && c1 != 0 && c2 != 0);
    ck_assert(fabs(c2) < 10 * fabs(c1) && fabs(c1) < 10 * fabs(c2));
    remove(sd_test_tmp("/tmp/sd_test_swim.h5"));
    /* explicit Euler with a time step far beyond its stability limit: a clear error, no output */
    ck_assert_int_eq(sd_test_run(sd_test_tmp("run tests/scenes/swim_small.cfg -o /tmp/sd_test_swim.h5 --quiet --set swim.integrator=euler --set swim.dt=5.0"), log,
                             sizeof log), 1);
    ck_assert_msg(strstr(log, "time step") || strstr(log, "stability"), "message: %s", log);
    FILE *g = fopen(sd_test_tmp("/tmp/sd_test_swim.h5"), "r");
    ck_assert_msg(g == NULL, "output written after a blow-up");
}
END_TEST


START_TEST(test_driven_approaches_quasistatic)
{
    /* the continuously driven cycle (alpha changes during the dynamics, one cycle lasting T_sw) must
     * approach the quasi-static cycle as T_sw / tau_h grows */
    char log[4096];
    const char *out = sd_test_tmp("/tmp/sd_test_drive.h5");
    char args[600];
    snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o %s --quiet --threads 1", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    double qs = sd_test_result(out, "dz_com_per_cycle"), tau = sd_test_result(out, "tau_h");
    remove(out);
    const double Ts[2] = {3000.0, 10000.0};
    double d[2];
    for (int k = 0; k < 2; k++) {
        snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o %s --quiet --threads 1 --set swim.T_sw=%g", out, Ts[k]);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
        d[k] = sd_test_result(out, "dz_com_per_cycle");
        remove(out);
    }
    printf("MEASURED: net displacement per cycle: quasi-static %.3e R (tau_h = %.0f); driven T_sw = %.0f (%.1f tau_h) %.3e R, T_sw = %.0f (%.1f tau_h) %.3e R\n",
           qs, tau, Ts[0], Ts[0] / tau, d[0], Ts[1], Ts[1] / tau, d[1]);
    ck_assert(fabs(d[1] - qs) < fabs(d[0] - qs));
}
END_TEST


/* The rigid translation of a large disk (3n >= 2048 unknowns: conjugate gradients preconditioned by
 * an earlier factor) along a sequence of shapes like a branch's chords (a dome growing, the disk
 * swelling), then a jump to the mirrored dome (a snap's change), against the direct solve of the
 * assembled matrix at each shape: dZ agrees to 1e-10 of |dZ|, a uniform part of dx comes back as
 * minus itself, and most calls reuse a factor. */
START_TEST(test_rigid_translation_iterative)
{
    char err[256];
    sd_mesh *m = NULL;
    ck_assert_int_eq(sd_mesh_disk(&m, 100, 0.5, err, sizeof err), 0);
    const int n = m->nv, N = 3 * n, four = 4;
    ck_assert_int_ge(N, 2048);
    sd_stokes s = {0.1 * m->l0, 1.0, SD_MOB_RPY, 2};
    double *x = malloc(sizeof(double) * N), *dx = malloc(sizeof(double) * N), *M = malloc(sizeof(double) * (size_t)N * N),
           *R = malloc(sizeof(double) * 4 * (size_t)N);
    long s0, i0, f0, s1, i1, f1;
    sd_stokes_rt_stats(&s0, &i0, &f0);
    double worst = 0, worst_shift = 0;
    const int K = 14;
    for (int k = 0; k < K; k++) {
        /* chord k: dome height 0.004 k R (mirrored at the last), swelling 1 + 5e-4 k */
        const double h = (k == K - 1 ? -1.0 : 1.0) * 0.004 * k, sc = 1.0 + 5e-4 * k;
        for (int i = 0; i < n; i++) {
            const double X = m->x0[3 * i], Y = m->x0[3 * i + 1], r2 = X * X + Y * Y;
            x[3 * i] = sc * X; x[3 * i + 1] = sc * Y; x[3 * i + 2] = h * (1.0 - r2);
            dx[3 * i] = 5e-4 * X; dx[3 * i + 1] = 5e-4 * Y; dx[3 * i + 2] = 0.004 * (1.0 - r2) + 1e-4 * X;
        }
        double dZ[3], dZs[3], ref[3], S[9] = {0}, b[3] = {0}, Si[9];
        ck_assert_int_eq(sd_stokes_rigid_translation(&s, n, x, dx, dZ, err, sizeof err), 0);
        /* the direct solve, written out */
        sd_stokes_matrix(&s, n, x, M);
        memset(R, 0, sizeof(double) * 4 * (size_t)N);
        for (int q = 0; q < N; q++) { R[q] = dx[q]; R[(size_t)(1 + q % 3) * N + q] = 1.0; }
        int info;
        dpotrf_("L", &N, M, &N, &info);
        ck_assert_int_eq(info, 0);
        dpotrs_("L", &N, &four, M, &N, R, &N, &info);
        for (int q = 0; q < N; q++) {
            b[q % 3] += R[q];
            for (int d = 0; d < 3; d++) S[3 * (q % 3) + d] += R[(size_t)(1 + d) * N + q];
        }
        sd_inv3(S, Si);
        for (int c = 0; c < 3; c++) ref[c] = -(Si[3 * c] * b[0] + Si[3 * c + 1] * b[1] + Si[3 * c + 2] * b[2]);
        const double nr = sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]);
        for (int c = 0; c < 3; c++) worst = fmax(worst, fabs(dZ[c] - ref[c]) / nr);
        /* a uniform u added to dx: dZ - u */
        const double u[3] = {1e-3, -2e-3, 3e-3};
        for (int q = 0; q < N; q++) dx[q] += u[q % 3];
        ck_assert_int_eq(sd_stokes_rigid_translation(&s, n, x, dx, dZs, err, sizeof err), 0);
        for (int c = 0; c < 3; c++) worst_shift = fmax(worst_shift, fabs(dZs[c] - (dZ[c] - u[c])) / nr);
    }
    sd_stokes_rt_stats(&s1, &i1, &f1);
    printf("MEASURED: rigid translation, n_B = 100 (%d unknowns), %d shapes: largest difference from the direct solve %.2e of |dZ|, "
           "uniform shift returned to %.2e; %ld solves, %.1f CG iterations per solve, %ld factorisations\n",
           N, K, worst, worst_shift, s1 - s0, (double)(i1 - i0) / (double)(s1 - s0), f1 - f0);
    ck_assert_double_le(worst, 1e-10);
    ck_assert_double_le(worst_shift, 1e-10);
    ck_assert_int_eq(s1 - s0, 2 * K);
    ck_assert_int_lt(f1 - f0, (s1 - s0) / 2);
    free(x); free(dx); free(M); free(R);
    sd_mesh_free(m);
}
END_TEST

/* dZ of the rigid translation by the direct solve of the assembled matrix, written out (M: N x N, R: 4N work) */
static void rigid_direct(const sd_stokes *s, int n, const double *x, const double *dx, double *M, double *R, double *dZ)
{
    const int N = 3 * n, four = 4;
    double S[9] = {0}, b[3] = {0}, Si[9];
    int info;
    sd_stokes_matrix(s, n, x, M);
    memset(R, 0, sizeof(double) * 4 * (size_t)N);
    for (int q = 0; q < N; q++) { R[q] = dx[q]; R[(size_t)(1 + q % 3) * N + q] = 1.0; }
    dpotrf_("L", &N, M, &N, &info);
    ck_assert_int_eq(info, 0);
    dpotrs_("L", &N, &four, M, &N, R, &N, &info);
    for (int q = 0; q < N; q++) {
        b[q % 3] += R[q];
        for (int d = 0; d < 3; d++) S[3 * (q % 3) + d] += R[(size_t)(1 + d) * N + q];
    }
    sd_inv3(S, Si);
    for (int c = 0; c < 3; c++) dZ[c] = -(Si[3 * c] * b[0] + Si[3 * c + 1] * b[1] + Si[3 * c + 2] * b[2]);
}

/* sd_stokes_rigid_translation_warm below 2048 unknowns (n_B = 60, 1173: conjugate gradients with
 * a single precision factor of an earlier shape as the preconditioner) along the chords of a
 * growing, swelling dome, then a jump to the mirrored dome: dZ against the direct solve at each
 * shape to 1e-10 of |dZ|, a uniform part of dx returned as minus itself, most calls without a
 * factorisation. Then the resume: the state after chord KC - 1 saved (sd_stokes_rt_get), a direct
 * solve of sd_stokes_rigid_translation (which leaves no factor), the state set again
 * (sd_stokes_rt_set): the chords from KC on give the uninterrupted sequence's dZ bit for bit. */
START_TEST(test_rigid_translation_warm)
{
    char err[256];
    sd_mesh *m = NULL;
    ck_assert_int_eq(sd_mesh_disk(&m, 60, 0.5, err, sizeof err), 0);
    const int n = m->nv, N = 3 * n;
    ck_assert_int_lt(N, SD_DENSE_LARGE_N);
    sd_stokes s = {0.1 * m->l0, 1.0, SD_MOB_RPY, 1};
    double *x = malloc(sizeof(double) * N), *dx = malloc(sizeof(double) * N), *xf = malloc(sizeof(double) * N), *w = malloc(sizeof(double) * 3 * N),
           *M = malloc(sizeof(double) * (size_t)N * N), *R = malloc(sizeof(double) * 4 * (size_t)N);
    long s0, i0, f0, s1, i1, f1;
    enum { K = 14, KC = 6 };
    double worst = 0, worst_shift = 0, dZk[K][2][3];
    int flags[2] = {0, 0};
    const double u[3] = {1e-3, -2e-3, 3e-3};
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 0) sd_stokes_rt_stats(&s0, &i0, &f0);
        for (int k = pass ? KC : 0; k < K; k++) {
            /* chord k: dome height 0.004 k R (mirrored at the last), swelling 1 + 5e-4 k */
            const double h = (k == K - 1 ? -1.0 : 1.0) * 0.004 * k, sc = 1.0 + 5e-4 * k;
            for (int i = 0; i < n; i++) {
                const double X = m->x0[3 * i], Y = m->x0[3 * i + 1], r2 = X * X + Y * Y;
                x[3 * i] = sc * X; x[3 * i + 1] = sc * Y; x[3 * i + 2] = h * (1.0 - r2);
                dx[3 * i] = 5e-4 * X; dx[3 * i + 1] = 5e-4 * Y; dx[3 * i + 2] = 0.004 * (1.0 - r2) + 1e-4 * X;
            }
            if (pass == 1 && k == KC) {
                double dZd[3];
                ck_assert_int_eq(sd_stokes_rigid_translation(&s, n, x, dx, dZd, err, sizeof err), 0);
                ck_assert_int_eq(sd_stokes_rt_set(&s, n, xf, w, flags, err, sizeof err), 0);
            }
            double dZ[3], dZs[3], ref[3];
            ck_assert_int_eq(sd_stokes_rigid_translation_warm(&s, n, x, dx, dZ, err, sizeof err), 0);
            for (int q = 0; q < N; q++) dx[q] += u[q % 3]; /* a uniform u added to dx: dZ - u */
            ck_assert_int_eq(sd_stokes_rigid_translation_warm(&s, n, x, dx, dZs, err, sizeof err), 0);
            if (pass == 1) {
                for (int c = 0; c < 3; c++) {
                    ck_assert_msg(dZ[c] == dZk[k][0][c], "resumed chord %d: dZ[%d] = %.17g, uninterrupted %.17g", k, c, dZ[c], dZk[k][0][c]);
                    ck_assert_msg(dZs[c] == dZk[k][1][c], "resumed chord %d (shifted): dZ[%d] = %.17g, uninterrupted %.17g", k, c, dZs[c], dZk[k][1][c]);
                }
                continue;
            }
            memcpy(dZk[k][0], dZ, sizeof dZ);
            memcpy(dZk[k][1], dZs, sizeof dZs);
            if (k == KC - 1) {
                sd_stokes_rt_get(n, xf, w, flags);
                ck_assert_int_eq(flags[0], 2); /* (a single precision factor) */
            }
            for (int q = 0; q < N; q++) dx[q] -= u[q % 3];
            rigid_direct(&s, n, x, dx, M, R, ref);
            const double nr = sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]);
            for (int c = 0; c < 3; c++) {
                worst = fmax(worst, fabs(dZ[c] - ref[c]) / nr);
                worst_shift = fmax(worst_shift, fabs(dZs[c] - (dZ[c] - u[c])) / nr);
            }
        }
        if (pass == 0) sd_stokes_rt_stats(&s1, &i1, &f1);
    }
    printf("MEASURED: warm rigid translation, n_B = 60 (%d unknowns), %d shapes: largest difference from the direct solve %.2e of |dZ|, "
           "uniform shift returned to %.2e; %ld solves, %.1f CG iterations per solve, %ld factorisations\n",
           N, K, worst, worst_shift, s1 - s0, (double)(i1 - i0) / (double)(s1 - s0), f1 - f0);
    ck_assert_double_le(worst, 1e-10);
    ck_assert_double_le(worst_shift, 1e-10);
    ck_assert_int_eq(s1 - s0, 2 * K);
    ck_assert_int_lt(f1 - f0, (s1 - s0) / 4);
    free(x); free(dx); free(xf); free(w); free(M); free(R);
    sd_mesh_free(m);
}
END_TEST

Suite *suite_stokes(void)
{
    Suite *s = suite_create("stokes");
    TCase *tc = tcase_create("stokes");
    tcase_set_timeout(tc, 900);
    tcase_add_test(tc, test_mobility_definition);
    tcase_add_test(tc, test_mobility_overlap);
    tcase_add_test(tc, test_far_field);
    tcase_add_test(tc, test_flow_pipeline);
    tcase_add_test(tc, test_disk_drag);
    tcase_add_test(tc, test_swimmer_force_free);
    tcase_add_test(tc, test_rigid_translation_iterative);
    tcase_add_test(tc, test_rigid_translation_warm);
    tcase_add_test(tc, test_scallop_and_kinematics);
    tcase_add_test(tc, test_permeability);
    tcase_add_test(tc, test_swim_pipeline);
    tcase_add_test(tc, test_driven_approaches_quasistatic);
    suite_add_tcase(s, tc);
    return s;
}

/* ---- the 9-bead swimmer ---- */
#include "beads.h"

START_TEST(test_bead9)
{
    char err[256];
    sd_stokes s = {0.1, 1.0, SD_MOB_RPY, 1};
    double net, n2, dph[3];
    ck_assert_int_eq(sd_bead9_cycle(&s, 0.5, 200, NULL, dph, &net, err, sizeof err), 0);
    ck_assert_int_eq(sd_bead9_cycle(&s, 0.5, 100, NULL, NULL, &n2, err, sizeof err), 0);
    double n1;
    ck_assert_int_eq(sd_bead9_cycle(&s, 0.5, 50, NULL, NULL, &n1, err, sizeof err), 0);
    double order = log(fabs((n1 - n2) / (n2 - net))) / log(2.0);
    s.kind = SD_MOB_PAPER;
    double netp;
    ck_assert_int_eq(sd_bead9_cycle(&s, 0.5, 200, NULL, NULL, &netp, err, sizeof err), 0);
    printf("MEASURED: 9-bead (a = 0.1 R, dz = 0.5 R): net %.4e R per cycle with RPY (published -6.6e-4: ratio %.3f), %.4e with the printed"
           " a^3/4r^3 term (ratio %.3f); phases %+.3e %+.3e %+.3e; integration order %.2f\n",
           net, net / -6.6e-4, netp, netp / -6.6e-4, dph[0], dph[1], dph[2], order);
    /* the paper's phase directions: up, up (slower), quickly down */
    ck_assert(dph[0] > 0 && dph[1] > 0 && dph[2] < 0 && dph[1] < dph[0]);
    ck_assert_double_eq_tol(order, 2.0, 0.1);
    /* against the published value: the 2-digit number -6.6e-4, tolerance 5 % */
    ck_assert_double_eq_tol(net / -6.6e-4, 1.0, 0.05);
}
END_TEST

START_TEST(test_bead9_invariances)
{
    char err[256];
    sd_stokes s = {0.1, 1.0, SD_MOB_RPY, 1};
    /* scallop: the reciprocal stroke 1 -> 2 -> 1 (phase 1 forwards, then backwards) gives nothing */
    double xa[27], xb[27], xm[27], dx[27], Z[3] = {0, 0, 0}, dZ[3];
    const int K = 64;
    for (int dir = 0; dir < 2; dir++)
        for (int k = 0; k < K; k++) {
            double s0 = dir ? 1.0 - (double)k / K : (double)k / K, s1 = dir ? 1.0 - (double)(k + 1) / K : (double)(k + 1) / K;
            sd_bead9_shape(0.5, s0, xa);
            sd_bead9_shape(0.5, s1, xb);
            sd_bead9_shape(0.5, 0.5 * (s0 + s1), xm);
            for (int q = 0; q < 27; q++) { xm[q] += Z[q % 3]; dx[q] = xb[q] - xa[q]; }
            ck_assert_int_eq(sd_stokes_rigid_translation(&s, 9, xm, dx, dZ, err, sizeof err), 0);
            for (int c = 0; c < 3; c++) Z[c] += dZ[c];
        }
    printf("MEASURED: 9-bead reciprocal stroke 1->2->1: net rigid displacement %.1e R\n", Z[2]);
    ck_assert(fabs(Z[2]) < 1e-14);
    /* the reference point of the relative velocities: relative to the centre bead instead of the frame */
    sd_bead9_shape(0.5, 0.3, xa);
    sd_bead9_shape(0.5, 0.31, xb);
    for (int q = 0; q < 27; q++) dx[q] = xb[q] - xa[q];
    double dZ1[3], dZ2[3];
    ck_assert_int_eq(sd_stokes_rigid_translation(&s, 9, xa, dx, dZ1, err, sizeof err), 0);
    double cz = dx[2];
    for (int i = 0; i < 9; i++) dx[3 * i + 2] -= cz; /* the centre bead at rest in the new frame */
    ck_assert_int_eq(sd_stokes_rigid_translation(&s, 9, xa, dx, dZ2, err, sizeof err), 0);
    /* lab velocity of bead 0: dx_0 + dZ in either description */
    double v1 = xb[2] - xa[2] + dZ1[2], v2 = 0.0 + dZ2[2];
    printf("MEASURED: 9-bead lab velocity of the centre bead, frame reference %.12e, centre reference %.12e\n", v1, v2);
    ck_assert_double_eq_tol(v1, v2, 1e-14);
}
END_TEST


START_TEST(test_najafi_golestanian)
{
    /* Three beads on the z axis, arm lengths L_k = L + u_k cos(w t + phi_k). In the point-force
     * (Oseen) limit a << L and small amplitude the mean velocity along +z is
     *     V = (7/24) a u1 u2 w sin(phi1 - phi2) / L^2
     * (derived from v = mu0 (I + (3a/2) G) f, G_ij = 1/r_ij, to first order in a/L and u/L; it is
     * Golestanian & Ajdari's result). Our force-free kinematics with the full RPY tensor must give
     * it up to O(a/L) and O(u/L) corrections. */
    char err[256];
    const double L = 1.0, a = 0.01, u1 = 0.03, u2 = 0.03, ph1 = 0.5 * M_PI, ph2 = 0.0;
    sd_stokes s = {a, 1.0, SD_MOB_RPY, 1};
    const int K = 400;
    double Z[3] = {0, 0, 0};
    for (int k = 0; k < K; k++) {
        double t0 = 2 * M_PI * k / K, t1 = 2 * M_PI * (k + 1) / K, tm = 0.5 * (t0 + t1);
        double x0[9] = {0}, x1[9] = {0}, xm[9] = {0}, dx[9];
        const double *tt[3] = {&t0, &t1, &tm};
        double *xx[3] = {x0, x1, xm};
        for (int q = 0; q < 3; q++) {
            double l1 = L + u1 * cos(*tt[q] + ph1), l2 = L + u2 * cos(*tt[q] + ph2);
            xx[q][2] = -l1; xx[q][5] = 0.0; xx[q][8] = l2; /* bead 2 is the reference; any point would do */
        }
        for (int q = 0; q < 9; q++) { dx[q] = x1[q] - x0[q]; xm[q] += Z[q % 3]; }
        double dZ[3];
        ck_assert_int_eq(sd_stokes_rigid_translation(&s, 3, xm, dx, dZ, err, sizeof err), 0);
        for (int c = 0; c < 3; c++) Z[c] += dZ[c];
    }
    /* the centroid returns to the same relative place after a period: its displacement is Z_z */
    double theory = 7.0 / 24.0 * a * u1 * u2 * sin(ph1 - ph2) / (L * L) * 2 * M_PI;
    printf("MEASURED: Najafi-Golestanian swimmer (a/L = %.2f, u/L = %.2f): displacement per period %.4e, point-force theory %.4e (ratio %.3f)\n",
           a / L, u1 / L, Z[2], theory, Z[2] / theory);
    ck_assert_double_eq_tol(Z[2] / theory, 1.0, 0.05);
}
END_TEST

Suite *suite_beads(void)
{
    Suite *s = suite_create("beads");
    TCase *tc = tcase_create("beads");
    tcase_add_test(tc, test_bead9);
    tcase_add_test(tc, test_bead9_invariances);
    tcase_add_test(tc, test_najafi_golestanian);
    suite_add_tcase(s, tc);
    return s;
}
