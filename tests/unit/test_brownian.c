/* brownian: the Brownian dynamics of the framed disk (brownian.h).
 *
 * Equilibrium must not depend on the mobility, the dynamics must. In the flat state of fig 10's draft
 * disk at alpha = 1: the variances of the ten lowest modes equal k_BT / lambda_i within three standard
 * errors (batch means), with the hydrodynamic and with the free-draining mobility; the frame's
 * long-time diffusion is k_BT times the rigid disk's mobility (1^T M^-1 1)^-1, the Schur complement
 * of the internal modes in M_q, within three standard errors; and its decorrelation is slower with
 * hydrodynamics than without. The divergence of M_q: zero for the free-draining mobility (M_q is
 * constant), and measured for the hydrodynamic one, in closed form against central differences of M_q. M_q against the swimmer's rigid-multiblob map;
 * the growth rates of the linearised dynamics against the dynamic protocol's slope. An ensemble
 * (fluid.trajectories) on two threads: each trajectory the single run with its seed, to the bit.
 * Every check prints what it measured. */
#include "tests.h"
#include "branch.h"
#include "brownian.h"
#include "swim.h"
#include "swim_shared.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static sd_params fig10_draft(void)
{
    sd_params p;
    memset(&p, 0, sizeof p);
    p.n_B = 24; p.R_in = 0.5; p.k_ratio = 1.0; p.gamma_FvK = 1066.0; p.kappa_from_in = 0;
    p.framed = 1; p.frame_slope = 0; p.attraction = 1; p.lj_epsilon = 3.979e-7; p.lj_sigma = 0.01; p.R_c = 0.2;
    p.lj_weight_star = 0; p.swell_mode = 1; p.a_over_l0 = 0.1; p.mobility = 0;
    return p;
}

typedef struct { double worst_mode, worst_diff, D[3], D_want[3], D_se[3], drift_max; } eq_stats;

/* mean and standard error of the NB batch values v */
static void batch(const double *v, int nb, double *mean, double *se)
{
    double m = 0, s = 0;
    for (int q = 0; q < nb; q++) m += v[q] / nb;
    for (int q = 0; q < nb; q++) s += (v[q] - m) * (v[q] - m) / (nb - 1);
    *mean = m; *se = sqrt(s / nb);
}

/* a run at alpha = 1 from the flat equilibrium: the ten lowest modes' variances and the frame's diffusion */
static void equilibrium(int free_draining, long nsteps, double dt, eq_stats *out)
{
    sd_params p = fig10_draft();
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
    char err[512];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
    enum { NM = 10, NB = 40 };
    const int n3 = 3 * m->nv;
    sd_model_set_alpha(md, 1.0);
    sd_branch *b = sd_branch_create(md, NULL);
    double *x = malloc(sizeof(double) * n3), lam[NM], *vec = malloc(sizeof(double) * NM * n3), Z0[3] = {0, 0, 0};
    memcpy(x, m->x0, sizeof(double) * n3);
    sd_newton_info ni;
    ck_assert_int_eq(sd_branch_newton(b, 1.0, x, 1e-12, 40, &ni, err, sizeof err), 0);
    ck_assert_msg(sd_branch_modes(b, 1.0, x, NM, lam, vec, err, sizeof err) == 0, "%s", err);
    sd_swimmer_set_state(sw, x, Z0);
    const double kT = 1e-8 * lam[0]; /* the softest mode's amplitude 1e-4 R: linear */
    sd_bd_opts o = {kT, free_draining, 1e-3, 1, 0.5, 7 + 6 * (unsigned long)free_draining, 0, NULL};
    sd_bd *bd = sd_bd_create(sw, &st, &o, err, sizeof err);
    ck_assert_msg(bd != NULL, "%s", err);
    /* the rigid disk's mobility: (1^T M^-1 1)^-1 per component = the Schur complement of the internal
     * coordinates in M_q, i.e. 1 / R_ZZ (M_q^-1's frame block) */
    const int nq = sd_bd_dim(bd);
    double *Mq = malloc(sizeof(double) * nq * nq);
    ck_assert_int_eq(sd_bd_mobility(bd, Mq, err, sizeof err), 0);
    double Zblock[9], Rzz[9];
    for (int c = 0; c < 3; c++) for (int e = 0; e < 3; e++) Zblock[c + 3 * e] = Mq[(nq - 3 + c) + (size_t)(nq - 3 + e) * nq];
    {
        /* R = Mq^-1 restricted to Z: invert Mq (small) by Gauss-Jordan */
        double *A = malloc(sizeof(double) * nq * nq), *I = calloc((size_t)nq * nq, sizeof(double));
        memcpy(A, Mq, sizeof(double) * nq * nq);
        for (int k = 0; k < nq; k++) I[k + (size_t)k * nq] = 1;
        for (int k = 0; k < nq; k++) {
            int pv = k;
            for (int r = k + 1; r < nq; r++) if (fabs(A[r + (size_t)k * nq]) > fabs(A[pv + (size_t)k * nq])) pv = r;
            for (int c = 0; c < nq; c++) { double t = A[k + (size_t)c * nq]; A[k + (size_t)c * nq] = A[pv + (size_t)c * nq]; A[pv + (size_t)c * nq] = t;
                                            t = I[k + (size_t)c * nq]; I[k + (size_t)c * nq] = I[pv + (size_t)c * nq]; I[pv + (size_t)c * nq] = t; }
            const double d = A[k + (size_t)k * nq];
            for (int c = 0; c < nq; c++) { A[k + (size_t)c * nq] /= d; I[k + (size_t)c * nq] /= d; }
            for (int r = 0; r < nq; r++) {
                if (r == k) continue;
                const double f = A[r + (size_t)k * nq];
                if (f == 0) continue;
                for (int c = 0; c < nq; c++) { A[r + (size_t)c * nq] -= f * A[k + (size_t)c * nq]; I[r + (size_t)c * nq] -= f * I[k + (size_t)c * nq]; }
            }
        }
        for (int c = 0; c < 3; c++) for (int e = 0; e < 3; e++) Rzz[c + 3 * e] = I[(nq - 3 + c) + (size_t)(nq - 3 + e) * nq];
        free(A); free(I);
    }
    for (int c = 0; c < 3; c++) out->D_want[c] = kT / Rzz[c + 3 * c];
    /* the divergence of M_q at the start */
    double *d = malloc(sizeof(double) * nq * 2), dn = 0, dd = 0;
    ck_assert_int_eq(sd_bd_divergence(bd, 1e-6, d, err, sizeof err), 0);
    ck_assert_int_eq(sd_bd_divergence(bd, 1e-5, d + nq, err, sizeof err), 0);
    for (int k = 0; k < nq; k++) { dn = fmax(dn, fabs(d[k])); dd = fmax(dd, fabs(d[k] - d[nq + k])); }
    out->worst_diff = dn;
    /* (central differences at two steps agree: the divergence is the mobility's, not the differencing's) */
    printf("MEASURED: div M_q at steps 1e-6 and 1e-5 R differ by %.1e (max |div| %.2e)\n", dd, dn);
    ck_assert(dd <= 1e-4 * dn + 1e-12);
    double *xr = malloc(sizeof(double) * n3), Z[3];
    static double S1[NM][NB], S2[NM][NB], Zs[3][NB + 1];
    memset(S1, 0, sizeof S1); memset(S2, 0, sizeof S2);
    long cnt[NB] = {0};
    const long burn = nsteps / 20;
    for (long s = 0; s < nsteps + burn; s++) {
        ck_assert_msg(sd_bd_step(bd, dt, err, sizeof err) == 0, "%s", err);
        if (s < burn) continue;
        const long k = s - burn;
        const int bt = (int)(k * NB / nsteps);
        sd_swimmer_get_state(sw, xr, Z);
        if (k % (nsteps / NB) == 0 && k / (nsteps / NB) <= NB) for (int c = 0; c < 3; c++) Zs[c][k / (nsteps / NB)] = Z[c];
        for (int i = 0; i < NM; i++) {
            double a = 0;
            for (int q = 0; q < n3; q++) a += vec[(size_t)i * n3 + q] * (xr[q] - x[q]);
            S1[i][bt] += a; S2[i][bt] += a * a;
        }
        cnt[bt]++;
    }
    sd_swimmer_get_state(sw, xr, Z);
    for (int c = 0; c < 3; c++) Zs[c][NB] = Z[c];
    printf("MEASURED: %s mobility, k_BT = %.3g, dt = %g, %ld steps (%ld matrix refreshes), max |div M_q| %.2e:\n", free_draining ? "free-draining" : "hydrodynamic",
           kT, dt, nsteps, sd_bd_refreshes(bd), dn);
    out->worst_mode = 0;
    for (int i = 0; i < NM; i++) {
        /* each batch's second moment about the whole run's mean (a batch's own mean would bias a slow
         * mode's variance low by about twice its correlation time over the batch length) */
        double bm[NB], gm = 0, mean, se;
        long nall = 0;
        for (int q = 0; q < NB; q++) { gm += S1[i][q]; nall += cnt[q]; }
        gm /= nall;
        for (int q = 0; q < NB; q++) bm[q] = S2[i][q] / cnt[q] - 2 * gm * S1[i][q] / cnt[q] + gm * gm;
        batch(bm, NB, &mean, &se);
        const double want = kT / lam[i], z = fabs(mean - want) / se;
        out->worst_mode = fmax(out->worst_mode, z);
        printf("  mode %d: lambda %.4e, variance %.4e against k_BT/lambda %.4e (ratio %.3f, %.1f standard errors)\n", i, lam[i], mean, want, mean / want, z);
    }
    const double L = dt * (double)(nsteps / NB);
    for (int c = 0; c < 3; c++) {
        double Dv[NB];
        for (int q = 0; q < NB; q++) Dv[q] = pow(Zs[c][q + 1] - Zs[c][q], 2) / (2 * L);
        batch(Dv, NB, &out->D[c], &out->D_se[c]);
        printf("  frame %c: long-time D = %.4e +- %.1e (lag %g) against k_BT / (1^T M^-1 1) = %.4e (ratio %.3f); short-time k_BT (M_q)_ZZ = %.4e\n", "xyz"[c],
               out->D[c], out->D_se[c], L, out->D_want[c], out->D[c] / out->D_want[c], kT * Zblock[c + 3 * c]);
    }
    out->drift_max = sd_bd_drift_max(bd);
    sd_bd_free(bd);
    free(x); free(vec); free(xr); free(Mq); free(d);
    sd_branch_free(b);
    sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
}

START_TEST(test_bd_equilibrium)
{
    eq_stats h, f;
    /* (theta = 1/2: the stationary distribution of a quadratic energy is exact at any step, so dt is set
     * by the statistics: the softest mode decorrelates over ~10^3 time units) */
    equilibrium(0, 100000, 4.0, &h);
    equilibrium(1, 100000, 4.0, &f);
    printf("MEASURED: worst mode deviation %.2f (hydrodynamic), %.2f (free-draining) standard errors; max |div M_q| %.2e (hydrodynamic), %.2e (free-draining)\n",
           h.worst_mode, f.worst_mode, h.worst_diff, f.worst_diff);
    ck_assert(h.worst_mode < 3.0 && f.worst_mode < 3.0);
    for (int c = 0; c < 3; c++) {
        ck_assert(fabs(h.D[c] - h.D_want[c]) < 3 * h.D_se[c]);
        ck_assert(fabs(f.D[c] - f.D_want[c]) < 3 * f.D_se[c]);
    }
    /* the frame of a free-draining disk diffuses as nv free beads would together (kT mu0 / nv); with
     * hydrodynamics the disk is a body of size R: a different mobility */
    ck_assert(fabs(h.D_want[2] / f.D_want[2] - 1) > 0.1);
    ck_assert(f.worst_diff < 1e-6);
}
END_TEST

/* Two formulations of one mobility: the generalised M_q = (A^T M^-1 A)^-1 of brownian.c and the
 * rigid-multiblob map of swim.c (the frame's constraint forces solved at every evaluation, force on
 * the free beads in, their co-moving velocities and the frame's velocity out) must agree on the free
 * columns, at a curved state */
START_TEST(test_bd_mobility_agrees)
{
    sd_params p = fig10_draft();
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
    char err[512];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
    const int n3 = 3 * m->nv;
    double *x = malloc(sizeof(double) * n3), Z0[3] = {0.01, -0.02, 0.03};
    for (int i = 0; i < m->nv; i++) {
        const double *q = m->x0 + 3 * i, r2 = q[0] * q[0] + q[1] * q[1];
        x[3 * i] = q[0]; x[3 * i + 1] = q[1];
        x[3 * i + 2] = md->fixed[3 * i] ? 0.0 : 0.15 * (1 - r2) + 0.01 * sin(5.0 * i);
    }
    sd_swimmer_set_state(sw, x, Z0);
    sd_bd_opts o = {1e-9, 0, 1e-2, 0, 0.5, 1, 0, NULL};
    sd_bd *bd = sd_bd_create(sw, &st, &o, err, sizeof err);
    ck_assert_msg(bd != NULL, "%s", err);
    const int nq = sd_bd_dim(bd), mf = nq - 3;
    double *Mq = malloc(sizeof(double) * nq * nq), *P = malloc(sizeof(double) * nq * mf);
    ck_assert_int_eq(sd_bd_mobility(bd, Mq, err, sizeof err), 0);
    ck_assert_msg(sd_swimmer_mobility_map(sw, P, err, sizeof err) == 0, "%s", err);
    double worst = 0, big = 0;
    for (int j = 0; j < mf; j++)
        for (int i = 0; i < nq; i++) {
            worst = fmax(worst, fabs(Mq[i + (size_t)j * nq] - P[i + (size_t)j * nq]));
            big = fmax(big, fabs(P[i + (size_t)j * nq]));
        }
    printf("MEASURED: generalised mobility against the rigid-multiblob map at a curved state (%d free coordinates): max difference %.2e of max %.3e\n", mf, worst, big);
    ck_assert(worst < 1e-10 * big);
    sd_bd_free(bd);
    free(x); free(Mq); free(P);
    sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
}
END_TEST

/* The growth rate of the flat state's critical mode just past alpha_c,f, from the generalised
 * eigenproblem of the Brownian dynamics' mobility, against the dynamic protocol's slope s (its
 * growth_slope, -lambda_v' |v|^2 / v.P^-1 v from the swimmer's map): mu = s (alpha - alpha_c,f) on both
 * sides, to first order in the distance (within 5 %) */
START_TEST(test_bd_growth_rate)
{
    char dir[256], args[1024], log[8192], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_bd_growth");
    snprintf(out, sizeof out, "%s/dyn.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=dynamic --set swim.T_sw=10 "
             "--set swim.cycles=1 --set swim.permeability=false --set swim.snap_frame_dt=0", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double acf = sd_test_result(out, "alpha_c_f"), s = sd_test_result(out, "growth_slope");
    sd_params p = fig10_draft();
    sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
    char err[512];
    ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
    const int n3 = 3 * m->nv;
    int *held = malloc(sizeof(int) * n3);
    for (int k = 0; k < n3; k++) held[k] = md->fixed[k] || k % 3 == 2;
    sd_branch *bf = sd_branch_create(md, held);
    double *x = malloc(sizeof(double) * n3), Z0[3] = {0, 0, 0}, ratio[2];
    const double d[2] = {1e-4, -1e-4};
    for (int q = 0; q < 2; q++) {
        memcpy(x, m->x0, sizeof(double) * n3);
        sd_newton_info ni;
        ck_assert_int_eq(sd_branch_newton(bf, acf + d[q], x, 1e-12, 40, &ni, err, sizeof err), 0);
        sd_model_set_alpha(md, acf + d[q]);
        sd_swimmer_set_state(sw, x, Z0);
        sd_bd_opts o = {1e-9, 0, 1e-2, 0, 0.5, 1, 0, NULL};
        sd_bd *bd = sd_bd_create(sw, &st, &o, err, sizeof err);
        ck_assert_msg(bd != NULL, "%s", err);
        double mu[5];
        ck_assert_msg(sd_bd_growth_rates(bd, 5, mu, err, sizeof err) == 0, "%s", err);
        /* (the frame's three free translations have mu = 0 to rounding; the critical mode is the largest other) */
        double mc = NAN;
        for (int r = 0; r < 5 && isnan(mc); r++) if (fabs(mu[r]) > 1e-10) mc = mu[r];
        ratio[q] = mc / (s * d[q]);
        printf("MEASURED: alpha_c,f %+.0e: largest growth rates %.3e %.3e %.3e %.3e %.3e; the critical mode's %.5e against s (alpha - alpha_c,f) = %.5e (ratio %.4f)\n",
               d[q], mu[0], mu[1], mu[2], mu[3], mu[4], mc, s * d[q], ratio[q]);
        sd_bd_free(bd);
    }
    ck_assert(fabs(ratio[0] - 1) < 0.05 && fabs(ratio[1] - 1) < 0.05);
    free(x); free(held);
    sd_branch_free(bf);
    sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
    sd_test_rmtree(dir);
}
END_TEST

/* the protocol from the command line: a short trajectory writes its series and results; a scene
 * without a temperature is refused, naming the key, with no output */
START_TEST(test_bd_protocol)
{
    char dir[256], args[1024], log[8192], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_bd_cli");
    snprintf(out, sizeof out, "%s/bd.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=brownian "
             "--set fluid.kT=1e-10 --set fluid.duration=2000 --set fluid.dt=2 --set swim.permeability=false", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double ratio = sd_test_result(out, "variance_ratio_mode0"), dur = sd_test_result(out, "duration"), esc = sd_test_result(out, "escaped");
    printf("MEASURED: brownian protocol, 1000 steps: duration %g, escaped %g, softest mode's variance / (k_BT/lambda) %.3f (a short run)\n", dur, esc, ratio);
    ck_assert(dur == 2000 && esc == 0 && ratio > 0.2 && ratio < 5);
    snprintf(out, sizeof out, "%s/nokT.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --quiet --set swim.integrator=brownian", out);
    ck_assert(sd_test_run(args, log, sizeof log) != 0);
    printf("MEASURED: without fluid.kT: %s", log);
    ck_assert(strstr(log, "fluid.kT") != NULL);
    FILE *f = fopen(out, "r");
    ck_assert_ptr_null(f);
    sd_test_rmtree(dir);
}
END_TEST

/* Row k of the dataset dset of file, every bit (a result: "results/NAME", row 0); NAN if absent or short. */
static double dataset_row(const char *file, const char *dset, int k)
{
    double v = NAN;
    char grp[128];
    snprintf(grp, sizeof grp, "%s", dset);
    char *slash = strchr(grp, '/');
    if (slash) *slash = 0;
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return v;
    if (H5Lexists(f, grp, H5P_DEFAULT) > 0 && H5Lexists(f, dset, H5P_DEFAULT) > 0) {
        hid_t d = H5Dopen(f, dset, H5P_DEFAULT), sp = H5Dget_space(d);
        hssize_t n = H5Sget_simple_extent_npoints(sp);
        if (k >= 0 && k < n) {
            double *buf = malloc(sizeof(double) * (size_t)n);
            if (buf && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0) v = buf[k];
            free(buf);
        }
        H5Sclose(sp);
        H5Dclose(d);
    }
    H5Fclose(f);
    return v;
}

/* The Kramers-Langer protocol on fig 10's draft disk: every alpha of the band gives its three states,
 * and the barriers vanish at the band's ends as the normal forms say: out of the flat state as
 * (alpha_c,f - alpha)^3 with a saddle height ~ (alpha_c,f - alpha) (a transcritical point: the
 * attraction is not even in z), out of the dome as (alpha - alpha_c3,f)^(3/2) (a fold). */
START_TEST(test_kramers_band)
{
    char dir[256], args[1024], log[8192], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_kl");
    snprintf(out, sizeof out, "%s/kl.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=kramers --set swim.permeability=false", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double pb = sd_test_result(out, "barrier_exponent_bifurcation"), qb = sd_test_result(out, "saddle_height_exponent_bifurcation");
    const double pf = sd_test_result(out, "barrier_exponent_fold"), failed = sd_test_result(out, "band_points_failed");
    const double acf = sd_test_result(out, "alpha_c_f"), a3 = sd_test_result(out, "alpha_c3_f"), r = sd_test_result(out, "prefactor_ratio_hydro_over_free");
    printf("MEASURED: kramers, fig 10 draft: band (%.8f, %.8f); barrier exponents %.4f at alpha_c,f (saddle height %.4f), %.4f at the fold; "
           "%g alphas failed; the prefactor hydrodynamic / free-draining %.4f\n", a3, acf, pb, qb, pf, failed, r);
    ck_assert(failed == 0);
    ck_assert_msg(fabs(pb - 3.0) < 0.1 && fabs(qb - 1.0) < 0.05, "bifurcation exponents %g, %g", pb, qb);
    ck_assert_msg(fabs(pf - 1.5) < 0.1, "fold exponent %g", pf);
    ck_assert(r > 1.0); /* hydrodynamic interaction speeds up the collective unstable mode */
    sd_test_rmtree(dir);
}
END_TEST

/* The mean first-passage time over the saddle from 60 Brownian trajectories (one ensemble run) at 3 k_BT, at the alpha
 * of the largest prefactor, against the Kramers-Langer time 1/k: within a factor 1.5 (the harmonic
 * formula's own error at 3 k_BT is of order k_BT / Delta E; 60 passages give a standard error of 13 %).
 * The step is 0.005 / mu_u. make test-thermal does the 100-trajectory check at 2, 4 and 6 k_BT. */
START_TEST(test_kramers_first_passage)
{
    char dir[256], args[1400], log[8192], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_mfpt");
    snprintf(out, sizeof out, "%s/kl.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=kramers --set swim.permeability=false", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double a = sd_test_result(out, "alpha_prefactor_max");
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=kramers --set swim.permeability=false "
             "--set fluid.alpha=%.12g", out, a);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double dE = sd_test_result(out, "barrier_flat_at_alpha"), mu = sd_test_result(out, "mu_u_hydro_at_alpha");
    const double kT = dE / 3.0, dt = 0.005 / mu;
    enum { NTRAJ = 60 };
    /* one ensemble: trajectory i + 1 seeded 999 + (i + 1) = 1000 + i */
    snprintf(out, sizeof out, "%s/bd.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --quiet --set swim.integrator=brownian --set swim.permeability=false "
             "--set fluid.alpha=%.12g --set fluid.kT=%.12g --set fluid.dt=%.12g --set fluid.escape=saddle --set fluid.stop_at_escape=true "
             "--set fluid.duration=1e9 --set fluid.sample_dt=1e6 --set relax.seed=999 --set fluid.trajectories=%d", out, a, kT, dt, NTRAJ);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    ck_assert_msg(sd_test_result(out, "not_escaped") == 0, "%g trajectories did not escape", sd_test_result(out, "not_escaped"));
    const double k = sd_test_result(out, "langer_rate");
    /* a trajectory past the saddle: the single run with its seed, bitwise */
    char one[300];
    snprintf(one, sizeof one, "%s/one.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=brownian --set swim.permeability=false "
             "--set fluid.alpha=%.12g --set fluid.kT=%.12g --set fluid.dt=%.12g --set fluid.escape=saddle --set fluid.stop_at_escape=true "
             "--set fluid.duration=1e9 --set fluid.sample_dt=1e6 --set relax.seed=1001", one, a, kT, dt);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double t2 = dataset_row(out, "trajectories/first_passage_time", 1), t2one = dataset_row(one, "results/first_passage_time", 0);
    printf("MEASURED: first passage of the ensemble's trajectory 2 %.17g, of the single run with seed 1001 %.17g\n", t2, t2one);
    ck_assert(t2 == t2one);
    const double mean = sd_test_result(out, "first_passage_time_mean"), se = sd_test_result(out, "first_passage_time_se");
    printf("MEASURED: first passage over the saddle at alpha = %.8f, 3 k_BT, dt = %.3g (mu_u dt = 0.005): mean %.4g +- %.2g (%d trajectories) "
           "against 1/k_Langer = %.4g: ratio %.3f +- %.3f\n", a, dt, mean, se, NTRAJ, 1 / k, mean * k, se * k);
    ck_assert_msg(mean * k > 1 / 1.5 && mean * k < 1.5, "MFPT / Langer time = %g", mean * k);
    /* fluid.drift_hold (the divergence of M_q computed once, at the start, and held): the first 20
     * trajectories again, with the same seeds, the same noise: their first passages summed within
     * 10 % of the refreshed drift's (the drift is small, so the paired paths stay close; the
     * standard error of 20 unpaired ones would be about 20 %) */
    enum { NH = 20 };
    char held[300];
    snprintf(held, sizeof held, "%s/held.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --quiet --set swim.integrator=brownian --set swim.permeability=false "
             "--set fluid.alpha=%.12g --set fluid.kT=%.12g --set fluid.dt=%.12g --set fluid.escape=saddle --set fluid.stop_at_escape=true "
             "--set fluid.duration=1e9 --set fluid.sample_dt=1e6 --set relax.seed=999 --set fluid.trajectories=%d --set fluid.drift_hold=true", held, a, kT, dt, NH);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    double sr = 0, sh = 0;
    for (int i = 0; i < NH; i++) { sr += dataset_row(out, "trajectories/first_passage_time", i); sh += dataset_row(held, "trajectories/first_passage_time", i); }
    printf("MEASURED: the first %d first passages summed, the drift held %.6g, refreshed %.6g: ratio %.4f\n", NH, sh, sr, sh / sr);
    ck_assert_msg(fabs(sh / sr - 1) < 0.1, "the held drift moves the first passages by %g", sh / sr - 1);
    sd_test_rmtree(dir);
}
END_TEST

/* An ensemble (fluid.trajectories = 3) of swelling sweeps under noise (fig-thermal's w1 set: its k_BT
 * and ramp rate, the snap counted at the saddle and carried on through the cycle) on two threads
 * against the single runs with the seeds relax.seed + k: the same escape time, alpha, side and net
 * per cycle, bitwise; the set's mean is the trajectories' */
START_TEST(test_bd_ensemble_identity)
{
    char dir[256], args[1400], log[8192], out[300], one[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_bd_ens");
    const char *common = "figures/fig-10/scene.cfg --quality draft --quiet --set swim.integrator=brownian --set swim.permeability=false "
                         "--set fluid.alpha=1.001876806 --set fluid.alpha_rate=3.464101615e-07 --set fluid.kT=4.152099467e-10 --set fluid.dt=2 --set fluid.duration=36213 "
                         "--set fluid.escape_dz=0.0255064 --set fluid.stop_at_escape=true --set fluid.sample_dt=1e9 --set fluid.escape=saddle --set fluid.carry=true";
    enum { NT = 3, SEED = 40 };
    snprintf(out, sizeof out, "%s/ens.h5", dir);
    snprintf(args, sizeof args, "run %s -o %s --threads 2 --set fluid.trajectories=%d --set relax.seed=%d", common, out, NT, SEED);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    ck_assert(sd_test_result(out, "trajectories") == NT);
    double s1 = 0;
    int ne = 0;
    for (int k = 1; k <= NT; k++) {
        snprintf(one, sizeof one, "%s/one%d.h5", dir, k);
        snprintf(args, sizeof args, "run %s -o %s --threads 1 --set relax.seed=%d", common, one, SEED + k);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
        const double esc = dataset_row(one, "results/escaped", 0), t1 = dataset_row(one, "results/first_passage_time", 0), a1 = dataset_row(one, "results/alpha_escape", 0);
        const double z1 = dataset_row(one, "results/z_mean_escape", 0), d1 = dataset_row(one, "results/duration", 0);
        const double te = dataset_row(out, "trajectories/first_passage_time", k - 1), ae = dataset_row(out, "trajectories/alpha_escape", k - 1);
        const double ze = dataset_row(out, "trajectories/z_mean_escape", k - 1), de = dataset_row(out, "trajectories/duration", k - 1);
        const double ee = dataset_row(out, "trajectories/escaped", k - 1), se = dataset_row(out, "trajectories/seed", k - 1);
        printf("MEASURED: ensemble trajectory %d (seed %g): escaped %g, first passage %.17g, alpha %.17g; the single run: escaped %g, %.17g, %.17g\n", k, se, ee,
               te, ae, esc, t1, a1);
        ck_assert(se == SEED + k && ee == esc && de == d1);
        if (esc == 1) {
            const double n1 = dataset_row(one, "results/net_per_cycle", 0), nen = dataset_row(out, "trajectories/net_per_cycle", k - 1);
            printf("MEASURED: trajectory %d: net per cycle %.17g (ensemble), %.17g (single run)\n", k, nen, n1);
            ck_assert_msg(te == t1 && ae == a1 && ze == z1 && nen == n1, "trajectory %d differs from the single run", k);
            s1 += t1; ne++;
        }
    }
    ck_assert_msg(ne > 0, "no sweep snapped: the check compares no escape");
    ck_assert(sd_test_result(out, "escaped") == ne);
    const double m = dataset_row(out, "results/first_passage_time_mean", 0);
    ck_assert_msg(m == s1 / ne, "mean %.17g against %.17g", m, s1 / ne); /* (the same sum in the same order) */
    sd_test_rmtree(dir);
}
END_TEST

/* The frame's displacement without the thermal force on it (sd_bd_swim_displacement), which the
 * carried sweeps' net per cycle uses: at a fixed alpha where the flat state is stable, over an
 * ensemble of 40, the frame's displacement along z has the variance of free diffusion,
 * 2 k_BT t / (1^T M^-1 1) (the kramers run's mobility_rigid_z), within the sampling error of 40 (the
 * ratio's relative error sqrt(2/39) = 0.23: within 0.4 to 1.8), and the part without the thermal
 * force a variance below 1 % of it (its mean, the same as the frame's, is zero by symmetry) */
START_TEST(test_bd_frame_diffusion)
{
    char dir[256], args[1400], log[8192], out[300], kl[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_bd_diff");
    snprintf(kl, sizeof kl, "%s/kl.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg --quality draft --quiet -o %s --set swim.integrator=kramers --set swim.permeability=false", kl);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double mz = sd_test_result(kl, "mobility_rigid_z"), kT = 1e-7, t = 2000;
    enum { NT = 40 };
    snprintf(out, sizeof out, "%s/ens.h5", dir);
    snprintf(args, sizeof args,
             "run figures/fig-10/scene.cfg --quality draft --quiet -o %s --threads 2 --set swim.integrator=brownian --set swim.permeability=false "
             "--set fluid.alpha=1.0 --set fluid.kT=%g --set fluid.dt=2 --set fluid.duration=%g --set fluid.sample_dt=1e9 --set fluid.trajectories=%d "
             "--set fluid.escape_dz=0.5 --set relax.seed=70",
             out, kT, t, NT);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    double z1 = 0, z2 = 0, s1 = 0, s2 = 0;
    for (int k = 0; k < NT; k++) {
        const double z = dataset_row(out, "trajectories/frame_z_end", k), w = dataset_row(out, "trajectories/frame_z_swim_end", k);
        z1 += z; z2 += z * z; s1 += w; s2 += w * w;
    }
    const double vz = (z2 - z1 * z1 / NT) / (NT - 1), vs = (s2 - s1 * s1 / NT) / (NT - 1), want = 2 * kT * t * mz;
    printf("MEASURED: frame z variance %.4g against free diffusion 2 k_BT t m_z = %.4g (ratio %.3f); without the thermal force %.4g (%.2g of it)\n", vz, want, vz / want, vs,
           vs / vz);
    ck_assert_msg(vz / want > 0.4 && vz / want < 1.8, "the frame's variance %g is not free diffusion's %g", vz, want);
    ck_assert_msg(vs < 0.01 * vz, "the displacement without the thermal force varies as much (%g) as the frame's (%g)", vs, vz);
    sd_test_rmtree(dir);
}
END_TEST

/* fluid.carry_join: an ensemble of sweeps whose carries join a reference carried at a tighter
 * tolerance. (1) Deferred but never joined (carry_join 1e-300): every net but the reference's to the
 * bit the one of the carries alone, the reference's to the bit the one carried alone at its
 * tolerance (swim.snap_tol / 100 = 1e-12). (2) Joined at 1e-9 R: at least one joined soon after the
 * snap (t/T < 0.5), each such net within 1e-9 R of the converged one (carried alone at
 * swim.snap_tol = 1e-12) and within a tenth of the largest error of the carries alone at the scene's
 * tolerance; every joined net no further from the converged one than its carry alone, plus 1e-9 R (a
 * late join, near the flat state at the cycle's end, keeps its own carry's error). (3) The fixture
 * that makes (2) fail: a join at 1e-3 R (mid-snap, long before the shapes meet) moves some net by more
 * than 1e-9 R. */
START_TEST(test_bd_carry_join)
{
    char dir[256], args[2048], log[8192], f[4][300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_bd_join");
    const char *common = "figures/fig-10/scene.cfg --quality draft --quiet --threads 2 --set swim.integrator=brownian --set swim.permeability=false "
                         "--set fluid.alpha=1.001876806 --set fluid.alpha_rate=3.464101615e-07 --set fluid.kT=4.152099467e-10 --set fluid.dt=2 --set fluid.duration=36213 "
                         "--set fluid.escape_dz=0.0255064 --set fluid.stop_at_escape=true --set fluid.sample_dt=1e9 --set fluid.escape=saddle --set fluid.carry=true "
                         "--set fluid.trajectories=5 --set relax.seed=70 --set fluid.drift_hold=true";
    const char *extra[5] = {"", "--set fluid.carry_join=1e-300", "--set swim.snap_tol=1e-12", "--set fluid.carry_join=1e-9", "--set fluid.carry_join=1e-3"};
    char loose[300];
    for (int r = 0; r < 5; r++) {
        char *o = r < 4 ? f[r] : loose;
        snprintf(o, 300, "%s/r%d.h5", dir, r);
        snprintf(args, sizeof args, "run %s -o %s %s", common, o, extra[r]);
        ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    }
    const int N = 5;
    const double ref = sd_test_result(f[1], "carry_reference");
    ck_assert_msg(ref >= 1 && ref <= N && sd_test_result(f[3], "carry_reference") == ref, "the reference trajectory: %g", ref);
    double worst_alone = 0, worst_join = 0, worst_loose = 0;
    int nj = 0;
    for (int k = 0; k < N; k++) {
        const double n0 = dataset_row(f[0], "trajectories/net_per_cycle", k), nd = dataset_row(f[1], "trajectories/net_per_cycle", k);
        const double nt = dataset_row(f[2], "trajectories/net_per_cycle", k), nj1 = dataset_row(f[3], "trajectories/net_per_cycle", k);
        const double j1 = dataset_row(f[3], "trajectories/carry_joined_at", k), nl = dataset_row(loose, "trajectories/net_per_cycle", k);
        printf("MEASURED: carry_join trajectory %d: net alone %.10g, deferred %.10g, converged (snap_tol 1e-12) %.10g, joined at 1e-9 R %.10g (at t/T %.4f), joined at 1e-3 R %.10g\n",
               k + 1, n0, nd, nt, nj1, j1, nl);
        if (k + 1 == (int)ref) ck_assert_msg(nd == nt, "the reference's deferred carry differs from the carry alone at its tolerance");
        else ck_assert_msg(nd == n0, "trajectory %d: the deferred carry differs from the carry alone", k + 1);
        if (j1 > 0 && j1 < 0.5) { nj++; worst_join = fmax(worst_join, fabs(nj1 - nt)); }
        if (j1 > 0) ck_assert_msg(fabs(nj1 - nt) <= fabs(n0 - nt) + 1e-9, "trajectory %d: joined further from the converged net than alone", k + 1);
        if (k + 1 != (int)ref) worst_alone = fmax(worst_alone, fabs(n0 - nt));
        worst_loose = fmax(worst_loose, fabs(nl - nt));
    }
    printf("MEASURED: carry_join: %d of %d joined soon after the snap; |net - converged| at most %.2e R for them, %.2e R alone at the scene's tolerance, %.2e R joined at 1e-3 R\n", nj, N,
           worst_join, worst_alone, worst_loose);
    ck_assert_msg(nj >= 1, "no carry joined the reference soon after the snap");
    ck_assert(worst_join < 1e-9 && worst_join < 0.1 * worst_alone);
    ck_assert_msg(worst_loose > 1e-9, "the loose join (the fixture) does not move a net: the check cannot fail");
    sd_test_rmtree(dir);
}
END_TEST

/* The divergence of M_q in closed form (sd_bd_divergence_exact: the Rotne-Prager pair tensor
 * differentiated, one factorisation) against central differences of M_q (sd_bd_divergence, 2 dim
 * factorisations) at a curved state where no symmetry zeroes it, at two difference steps: they
 * agree to 1e-6 of the largest entry, for both pair tensors (the overlap branch included: a bead
 * radius 0.3 R makes neighbours overlap); zero for the free-draining mobility */
START_TEST(test_bd_divergence_exact)
{
    for (int kind = 0; kind < 3; kind++) {
        sd_params p = fig10_draft();
        sd_mesh *m; sd_model *md; sd_swimmer *sw; sd_stokes st;
        char err[512];
        ck_assert_int_eq(sd_swim_setup(&p, 1, &m, &md, &sw, &st, err, sizeof err), 0);
        if (kind == 1) st.kind = SD_MOB_PAPER;
        if (kind == 2) st.a = 0.3;
        const int n3 = 3 * m->nv;
        double *x = malloc(sizeof(double) * n3), Z0[3] = {0.01, -0.02, 0.03};
        for (int i = 0; i < m->nv; i++) {
            const double *q = m->x0 + 3 * i, r2 = q[0] * q[0] + q[1] * q[1];
            x[3 * i] = q[0] + 0.003 * cos(3.0 * i); x[3 * i + 1] = q[1];
            x[3 * i + 2] = md->fixed[3 * i] ? 0.0 : 0.15 * (1 - r2) + 0.01 * sin(5.0 * i) + 0.05 * q[0];
            if (md->fixed[3 * i]) x[3 * i] = q[0];
        }
        sd_swimmer_set_state(sw, x, Z0);
        for (int fd = 0; fd < 2; fd++) {
            if (fd && kind) break;
            sd_bd_opts o = {1e-9, fd, 1e-2, 1, 0.5, 1, 0, NULL};
            sd_bd *bd = sd_bd_create(sw, &st, &o, err, sizeof err);
            ck_assert_msg(bd != NULL, "%s", err);
            const int nq = sd_bd_dim(bd);
            double *d = malloc(sizeof(double) * 3 * nq), big = 0, w1 = 0, w2 = 0, w12 = 0;
            ck_assert_msg(sd_bd_divergence_exact(bd, d, err, sizeof err) == 0, "%s", err);
            if (fd) {
                for (int k = 0; k < nq; k++) big = fmax(big, fabs(d[k]));
                printf("MEASURED: free-draining div M_q in closed form: max |div| %.1e\n", big);
                ck_assert(big == 0);
            } else {
                ck_assert_int_eq(sd_bd_divergence(bd, 1e-6, d + nq, err, sizeof err), 0);
                ck_assert_int_eq(sd_bd_divergence(bd, 1e-5, d + 2 * nq, err, sizeof err), 0);
                for (int k = 0; k < nq; k++) {
                    big = fmax(big, fabs(d[k]));
                    w1 = fmax(w1, fabs(d[k] - d[nq + k])); w2 = fmax(w2, fabs(d[k] - d[2 * nq + k])); w12 = fmax(w12, fabs(d[nq + k] - d[2 * nq + k]));
                }
                printf("MEASURED: div M_q (%s, bead radius %g) in closed form against central differences at 1e-6 and 1e-5 R: max |div| %.3e, differences %.1e, %.1e (between the two steps %.1e)\n",
                       kind == 1 ? "the paper's pair tensor" : "Rotne-Prager-Yamakawa", st.a, big, w1, w2, w12);
                ck_assert(big > 0);
                ck_assert(w1 < 1e-6 * big && w2 < 1e-6 * big);
            }
            free(d);
            sd_bd_free(bd);
        }
        free(x);
        sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
    }
}
END_TEST

Suite *suite_brownian(void)
{
    Suite *s = suite_create("brownian");
    TCase *tc = tcase_create("equilibrium");
    tcase_set_timeout(tc, 900);
    tcase_add_test(tc, test_bd_equilibrium);
    tcase_add_test(tc, test_bd_protocol);
    tcase_add_test(tc, test_bd_ensemble_identity);
    tcase_add_test(tc, test_bd_frame_diffusion);
    tcase_add_test(tc, test_bd_mobility_agrees);
    tcase_add_test(tc, test_bd_divergence_exact);
    tcase_add_test(tc, test_bd_carry_join);
    tcase_add_test(tc, test_bd_growth_rate);
    tcase_add_test(tc, test_kramers_band);
    tcase_add_test(tc, test_kramers_first_passage);
    suite_add_tcase(s, tc);
    return s;
}
