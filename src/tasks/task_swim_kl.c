/* The swim task with swim.integrator = "kramers": the Kramers-Langer rates of thermal snapping
 * across the framed disk's hysteresis band (src/fluid/kramers.h), no trajectory.
 *
 * At fluid.band_points alphas spread evenly over the band (alpha_c3,f, alpha_c,f), and at four more
 * near each end (a fraction 0.0025 to 0.02 of the band from it, for the barriers' exponents), the
 * flat state, the saddle and the dome; their energies, determinants and the saddle's growth rate
 * under the hydrodynamic and the free-draining mobility. Output: kramers/ (one row per alpha, the
 * rates at fluid.kT when it is > 0), and results: the band, the barriers' exponents at each end
 * (Delta E ~ delta^p: p = 3 at a transcritical bifurcation, 2 at a subcritical pitchfork, 3/2 at a
 * fold), the largest prefactor and where it is, and the values at fluid.alpha when it lies in the band.
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b, const int *ldb, int *info);

#include "brownian.h"
#include "kramers.h"
#include "mesh.h"
#include "swim_cont.h"
#include "progress.h"

enum { K_ALPHA, K_END, K_EF, K_EU, K_ED, K_BF, K_BD, K_LDF, K_LDU, K_LDD, K_LF, K_LU, K_LD, K_DZU, K_DZD, K_MUH, K_MUF,
       K_PFH, K_PFF, K_PDH, K_PDF, K_RFH, K_RFF, K_RDH, K_RDF, K_NCOL };
static const char *const k_name[K_NCOL] = {"alpha", "end", "E_flat", "E_saddle", "E_dome", "barrier_flat", "barrier_dome", "logdet_flat",
                                           "logdet_saddle", "logdet_dome", "lambda_flat", "lambda_saddle", "lambda_dome", "dz_saddle", "dz_dome",
                                           "mu_u_hydro", "mu_u_free_draining", "prefactor_flat_hydro", "prefactor_flat_free_draining",
                                           "prefactor_dome_hydro", "prefactor_dome_free_draining", "rate_flat_hydro", "rate_flat_free_draining",
                                           "rate_dome_hydro", "rate_dome_free_draining"};
static const char *const k_unit[K_NCOL] = {"1", "1", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "1", "1", "1",
                                           "k_out", "k_out", "k_out", "R", "R", "1 / (eta R / k_out)", "1 / (eta R / k_out)",
                                           "1 / (eta R / k_out)", "1 / (eta R / k_out)", "1 / (eta R / k_out)", "1 / (eta R / k_out)",
                                           "1 / (eta R / k_out)", "1 / (eta R / k_out)", "1 / (eta R / k_out)", "1 / (eta R / k_out)"};
static const char *const k_desc[K_NCOL] = {
    "swelling factor",
    "0: spread over the band, 1: near alpha_c,f, 2: near the fold alpha_c3,f (the exponents' points)",
    "energy of the stable flat state", "energy of the saddle (the unstable branch)", "energy of the stable dome",
    "E_saddle - E_flat: the barrier out of the flat state", "E_saddle - E_dome: the barrier out of the dome",
    "log |det H| of the flat state over the free coordinates", "log |det H| of the saddle", "log |det H| of the dome",
    "lowest Hessian eigenvalue of the flat state", "the saddle's negative eigenvalue", "lowest Hessian eigenvalue of the dome",
    "shape height of the saddle", "shape height of the dome",
    "growth rate of the saddle's unstable mode, hydrodynamic mobility (constrained Rotne-Prager)",
    "the same, free-draining mobility (1 / (6 pi eta a) per bead)",
    "Kramers-Langer prefactor out of the flat state, mu_u / 2 pi sqrt(det H_flat / |det H_saddle|), hydrodynamic",
    "the same, free-draining", "Kramers-Langer prefactor out of the dome, hydrodynamic", "the same, free-draining",
    "rate out of the flat state at fluid.kT, prefactor exp(-barrier / k_BT), hydrodynamic", "the same, free-draining",
    "rate out of the dome at fluid.kT, hydrodynamic", "the same, free-draining"};

/* least-squares slope of ln y against ln x over n points (NAN with fewer than 2 positive pairs) */
static double log_slope(const double *x, const double *y, int n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (!(x[i] > 0 && y[i] > 0)) continue;
        const double lx = log(x[i]), ly = log(y[i]);
        sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly; m++;
    }
    if (m < 2) return NAN;
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

static void fill_row(double *row, const sd_kl_point *q, int end, double kT)
{
    row[K_ALPHA] = q->alpha; row[K_END] = end;
    row[K_EF] = q->E[0]; row[K_EU] = q->E[1]; row[K_ED] = q->E[2];
    row[K_BF] = q->E[1] - q->E[0]; row[K_BD] = q->E[1] - q->E[2];
    row[K_LDF] = q->logdet[0]; row[K_LDU] = q->logdet[1]; row[K_LDD] = q->logdet[2];
    row[K_LF] = q->lam[0]; row[K_LU] = q->lam[1]; row[K_LD] = q->lam[2];
    row[K_DZU] = q->dz[1]; row[K_DZD] = q->dz[2];
    row[K_MUH] = q->mu_u[0]; row[K_MUF] = q->mu_u[1];
    row[K_PFH] = sd_kl_prefactor(q, 0, 0); row[K_PFF] = sd_kl_prefactor(q, 0, 1);
    row[K_PDH] = sd_kl_prefactor(q, 2, 0); row[K_PDF] = sd_kl_prefactor(q, 2, 1);
    row[K_RFH] = row[K_PFH] * exp(-row[K_BF] / kT); row[K_RFF] = row[K_PFF] * exp(-row[K_BF] / kT);
    row[K_RDH] = row[K_PDH] * exp(-row[K_BD] / kT); row[K_RDF] = row[K_PDF] * exp(-row[K_BD] / kT);
}

/* the points near each end of the band, for the exponents */
enum { NEND = 4 };

/* what the output needs besides the rows */
typedef struct {
    double acf, afo, kT, mob_z, w0;
    int failed, have_a;
    long hessians;
    sd_kl_point qa; /* the states at fluid.alpha (have_a) */
} kl_out;

/* kramers/ (n rows; the rates only at a temperature) and the results. Returns 0, or non-zero. */
static int write_output(sd_h5 *h, double *const *col, int n, const kl_out *o, char *err, size_t errlen)
{
    int rc = 0;
    char path[80];
    for (int c = 0; c < K_NCOL && !rc; c++) {
        if (c >= K_RFH && !isfinite(o->kT)) continue;
        snprintf(path, sizeof path, "kramers/%s", k_name[c]);
        if (sd_h5_series(h, path, col[c], (size_t)n, k_unit[c], k_desc[c])) rc = 1;
    }
    /* the exponents: barrier_flat against alpha_c,f - alpha near alpha_c,f; barrier_dome against alpha - alpha_c3,f near the fold */
    double x1[NEND], y1[NEND], z1[NEND], x2[NEND], y2[NEND];
    int n1 = 0, n2 = 0, imax = -1;
    double bfmax = 0, bdmax = 0;
    for (int r = 0; r < n; r++) {
        if (col[K_END][r] == 1 && n1 < NEND) { x1[n1] = o->acf - col[K_ALPHA][r]; y1[n1] = col[K_BF][r]; z1[n1] = col[K_DZU][r]; n1++; }
        if (col[K_END][r] == 2 && n2 < NEND) { x2[n2] = col[K_ALPHA][r] - o->afo; y2[n2] = col[K_BD][r]; n2++; }
        bfmax = fmax(bfmax, col[K_BF][r]); bdmax = fmax(bdmax, col[K_BD][r]);
        if (col[K_END][r] == 0 && (imax < 0 || col[K_PFH][r] > col[K_PFH][imax])) imax = r;
    }
    struct { const char *n; double v; const char *u, *d; } R[32];
    int nr = 0;
#define RES(N_, V, U, D) do { R[nr].n = (N_); R[nr].v = (V); R[nr].u = (U); R[nr].d = (D); nr++; } while (0)
    RES("alpha_c_f", o->acf, "1", "the flat state's instability (root of lambda_min on the flat branch)");
    RES("alpha_c3_f", o->afo, "1", "the fold of the branch born at alpha_c,f: where the dome ends");
    RES("band_width", o->acf - o->afo, "1", "alpha_c,f - alpha_c3,f");
    RES("band_points_failed", o->failed, "1", "alphas whose states could not be found (left out, with a warning)");
    RES("barrier_flat_max", bfmax, "k_out R^2", "the largest barrier out of the flat state over the rows (near the fold)");
    RES("barrier_dome_max", bdmax, "k_out R^2", "the largest barrier out of the dome over the rows (near alpha_c,f)");
    RES("barrier_exponent_bifurcation", log_slope(x1, y1, n1), "1",
        "p in barrier_flat ~ (alpha_c,f - alpha)^p, fitted over 0.25-2 % of the band from alpha_c,f (3: transcritical, 2: subcritical pitchfork)");
    RES("saddle_height_exponent_bifurcation", log_slope(x1, z1, n1), "1",
        "q in dz_saddle ~ (alpha_c,f - alpha)^q over the same points (1: transcritical, 1/2: pitchfork)");
    RES("barrier_exponent_fold", log_slope(x2, y2, n2), "1", "p in barrier_dome ~ (alpha - alpha_c3,f)^p, fitted over 0.25-2 % of the band from the fold (3/2: a fold)");
    if (imax >= 0) {
        RES("rate_prefactor_hydro", col[K_PFH][imax], "1 / (eta R / k_out)", "the largest Kramers-Langer prefactor out of the flat state over the band, hydrodynamic");
        RES("rate_prefactor_free_draining", col[K_PFF][imax], "1 / (eta R / k_out)", "the free-draining prefactor at the same alpha");
        RES("prefactor_ratio_hydro_over_free", col[K_PFH][imax] / col[K_PFF][imax], "1", "their ratio (the mobility's only effect on the rate)");
        RES("alpha_prefactor_max", col[K_ALPHA][imax], "1", "the alpha of the largest prefactor");
        RES("barrier_flat_at_prefactor_max", col[K_BF][imax], "k_out R^2", "the barrier out of the flat state there");
    }
    if (o->have_a) {
        RES("barrier_flat_at_alpha", o->qa.E[1] - o->qa.E[0], "k_out R^2", "at fluid.alpha: the barrier out of the flat state");
        RES("barrier_dome_at_alpha", o->qa.E[1] - o->qa.E[2], "k_out R^2", "at fluid.alpha: the barrier out of the dome");
        RES("prefactor_flat_hydro_at_alpha", sd_kl_prefactor(&o->qa, 0, 0), "1 / (eta R / k_out)", "at fluid.alpha: the prefactor out of the flat state, hydrodynamic");
        RES("prefactor_flat_free_draining_at_alpha", sd_kl_prefactor(&o->qa, 0, 1), "1 / (eta R / k_out)", "the same, free-draining");
        RES("mu_u_hydro_at_alpha", o->qa.mu_u[0], "1 / (eta R / k_out)", "at fluid.alpha: the saddle's growth rate, hydrodynamic");
        RES("dz_saddle_at_alpha", o->qa.dz[1], "R", "at fluid.alpha: the saddle's shape height");
        if (isfinite(o->kT)) {
            RES("rate_flat_hydro_at_alpha", sd_kl_prefactor(&o->qa, 0, 0) * exp(-(o->qa.E[1] - o->qa.E[0]) / o->kT), "1 / (eta R / k_out)", "at fluid.alpha and fluid.kT: the rate out of the flat state, hydrodynamic");
            RES("rate_flat_free_draining_at_alpha", sd_kl_prefactor(&o->qa, 0, 1) * exp(-(o->qa.E[1] - o->qa.E[0]) / o->kT), "1 / (eta R / k_out)", "the same, free-draining");
        }
    }
    RES("mobility_rigid_z", o->mob_z, "1 / (eta R)", "the rigid disk's mobility along z, 1 / (1^T M^-1 1) (the frame's long-time diffusion coefficient is k_BT times it)");
    RES("hessians", (double)o->hessians, "1", "Hessians computed");
    RES("wall_kramers", omp_get_wtime() - o->w0, "s", "wall time of the protocol");
    for (int q = 0; q < nr && !rc; q++)
        if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) rc = 1;
    if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
#undef RES
    return rc;
}

/* The rigid disk's mobility along z at the swimmer's state: 1 / (1^T M^-1 1), the frame's
 * long-time diffusion coefficient over k_BT (the Z-Z entry of R_q = M_q^-1). Returns it, or NAN with
 * a message. */
static double rigid_mobility_z(const sd_swim_env *env, char *err, size_t errlen)
{
    sd_bd_opts o = {1.0, 0, 1e-2, 0, 0.5, 1, 0, NULL};
    sd_bd *b = sd_bd_create(env->sw, env->st, &o, err, errlen);
    if (!b) return NAN;
    const int nq = sd_bd_dim(b);
    double *Mq = malloc(sizeof(double) * (size_t)nq * nq), *rhs = calloc((size_t)nq, sizeof(double)), mob = NAN;
    int *ip = malloc(sizeof(int) * (size_t)nq), info = 0, one = 1;
    if (!Mq || !ip || !rhs) snprintf(err, errlen, "out of memory");
    else if (!sd_bd_mobility(b, Mq, err, errlen)) {
        /* (R_q e_Z)_Z with M_q x = e_Z: x = R_q e_Z */
        rhs[nq - 1] = 1.0;
        dgesv_(&nq, &one, Mq, &nq, ip, rhs, &nq, &info);
        if (info == 0) mob = 1.0 / rhs[nq - 1];
        else snprintf(err, errlen, "the generalised mobility is singular (LAPACK dgesv info %d)", info);
    }
    free(Mq); free(ip); free(rhs);
    sd_bd_free(b);
    return mob;
}

sd_status sd_swim_kramers(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    static const double dfrac[NEND] = {0.0025, 0.005, 0.01, 0.02};
    const sd_params *p = env->p;
    const int N = p->fluid_band_points, nall = N + 2 * NEND;
    const double kT = p->fluid_kT > 0 ? p->fluid_kT : NAN, w0 = omp_get_wtime();
    sd_status rc = SD_OK;
    int n = 0, failed = 0;
    double *col[K_NCOL] = {0}, *al = malloc(sizeof(double) * (size_t)nall);
    int *end = malloc(sizeof(int) * (size_t)nall);
    for (int c = 0; c < K_NCOL; c++) if (!(col[c] = malloc(sizeof(double) * (size_t)nall))) rc = SD_ERROR;
    if (rc || !al || !end) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    sd_progress_stage(env->pr, "kramers: the band's branches", 1);
    /* at the start (the flat reference) */
    const double mob_z = rigid_mobility_z(env, err, errlen);
    if (!isfinite(mob_z)) { rc = SD_ERROR; goto done; }
    const sd_kl_input in = sd_swim_kl_input(env);
    sd_kl *k = sd_kl_create(&in, err, errlen);
    if (!k) { rc = SD_ERROR; goto done; }
    const double acf = sd_kl_alpha_cf(k), afo = sd_kl_alpha_fold(k), B = acf - afo;
    fprintf(stderr, "%skramers: band (%.8f, %.8f), width %.3g; %.1f s\n", sd_msg_prefix(), afo, acf, B, omp_get_wtime() - w0);
    for (int j = 0; j < N; j++) { al[j] = afo + B * (j + 0.5) / N; end[j] = 0; }
    for (int j = 0; j < NEND; j++) {
        al[N + j] = acf - B * dfrac[j]; end[N + j] = 1;
        al[N + NEND + j] = afo + B * dfrac[j]; end[N + NEND + j] = 2;
    }
    /* ascending alpha */
    for (int i = 1; i < nall; i++)
        for (int j = i; j > 0 && al[j] < al[j - 1]; j--) {
            double t = al[j]; al[j] = al[j - 1]; al[j - 1] = t;
            int e = end[j]; end[j] = end[j - 1]; end[j - 1] = e;
        }
    char stage[128];
    snprintf(stage, sizeof stage, "kramers n_B=%d (%d beads), %d alphas", p->n_B, env->m->nv, nall);
    sd_progress_stage(env->pr, stage, nall);
    for (int i = 0; i < nall; i++) {
        sd_kl_point q;
        char e[512] = "";
        if (sd_kl_at(k, al[i], &q, NULL, e, sizeof e)) {
            fprintf(stderr, "%swarning: kramers: %s (the point is left out)\n", sd_msg_prefix(), e);
            failed++;
        } else {
            double row[K_NCOL];
            fill_row(row, &q, end[i], kT);
            for (int c = 0; c < K_NCOL; c++) col[c][n] = row[c];
            n++;
        }
        char what[128];
        snprintf(what, sizeof what, "alpha = %.6f", al[i]);
        sd_progress_step(env->pr, what);
    }
    /* at fluid.alpha */
    sd_kl_point qa = {0};
    int have_a = 0;
    if (p->fluid_alpha > afo && p->fluid_alpha < acf) {
        char e[512] = "";
        if (sd_kl_at(k, p->fluid_alpha, &qa, NULL, e, sizeof e)) { snprintf(err, errlen, "at fluid.alpha = %g: %s", p->fluid_alpha, e); rc = SD_ERROR; goto free_k; }
        have_a = 1;
    }
    {
        const kl_out o = {acf, afo, kT, mob_z, w0, failed, have_a, sd_kl_hessians(k), qa};
        rc = write_output(h, col, n, &o, err, errlen) ? SD_ERROR : SD_OK;
    }
    if (!rc && n < 2) { snprintf(err, errlen, "kramers: only %d of %d alphas gave the three states", n, nall); rc = SD_ERROR; }
free_k:
    sd_kl_free(k);
done:
    for (int c = 0; c < K_NCOL; c++) free(col[c]);
    free(al); free(end);
    return rc;
}
