/* The swim task with swim.integrator = "curve": the band's two ends, the flat state's instability
 * alpha_c,f(p) and the dome's fold alpha_c3,f(p), continued in a second parameter p (curve.parameter:
 * frame.epsilon or material.gamma_FvK) in one run, each point the root of a minimally augmented
 * system (src/solvers/twopar.h).
 *
 * At p = curve.start the band is found once as the kramers protocol finds it (kramers.h: the flat
 * branch's walk to alpha_c,f, the branch born there followed through its fold); from there every
 * point p_i (curve.steps + 1 of them, curve.spacing) starts from the secant predictor through the two
 * points before it (the first step: from the point before it) and is located by Newton:
 *   alpha_c,f: g(alpha) = 0 of the flat state's bordered Hessian (sd_tp_flat_locate);
 *   alpha_c3,f: grad E = 0, g = 0 in (x, alpha) (sd_tp_fold_locate).
 * At each point also: the lowest two eigenvalues of the full Hessian at both (one ~ 0; the other > 0
 * where the root is the lowest mode's, < 0 where another mode lost stability first: a warning, counted,
 * and where it crosses 0 interpolated), the fold's height, and the bifurcating branch's initial direction in alpha
 * at alpha_c,f, dalpha/ds = -E'''[phi,phi,phi] / (2 dlambda/dalpha) with phi the unit critical mode
 * oriented towards the fold's state (the dome's side) and dlambda/dalpha its eigenvalue's derivative
 * along the flat branch (negative: subcritical on the dome's side, the branch turns back: a band).
 * With curve.compare the one-parameter band (kramers.h) is found at every point too: the agreement and
 * the cost ratio of the two ways.
 *
 * Output: curve/ (one row per point) and the results (see docs/continuation.md).
 */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatinst.h"
#include "kramers.h"
#include "progress.h"
#include "swim_cont.h"
#include "twopar.h"

enum { C_P, C_ACF, C_A3, C_BAND, C_ITCF, C_ITF, C_GCF, C_GF, C_DACF, C_DAF, C_GRADF, C_L1CF, C_L2CF, C_L1F, C_L2F, C_CUB, C_DLAM, C_DIR, C_DZF, C_LOTH, C_WPT,
       C_KACF, C_KA3, C_WKL, C_NCOL };
static const char *const c_name[C_NCOL] = {"p", "alpha_c_f", "alpha_c3_f", "band_width", "newton_iter_c_f", "newton_iter_fold", "g_c_f", "g_fold",
                                           "dalpha_c_f", "dalpha_fold", "gradnorm_fold", "lambda1_c_f", "lambda2_c_f", "lambda1_fold", "lambda2_fold",
                                           "cubic", "dlambda_dalpha", "direction", "dz_fold", "lambda_other_c_f", "wall_point", "kramers_alpha_c_f", "kramers_alpha_c3_f", "wall_kramers"};
static const char *const c_unit[C_NCOL] = {"(curve.parameter's)", "1", "1", "1", "1", "1", "k_out", "k_out", "1", "1", "k_out R", "k_out", "k_out",
                                           "k_out", "k_out", "k_out / R", "k_out", "1 / R", "R", "k_out", "s", "1", "1", "s"};
static const char *const c_desc[C_NCOL] = {
    "the second parameter (curve.parameter) at the point",
    "the flat state's instability: the root of the bordered test function g on the flat branch",
    "the dome's fold: the root of grad E = 0, g = 0 in (x, alpha)",
    "alpha_c,f - alpha_c3,f",
    "Newton iterations of alpha_c,f",
    "Newton iterations of the fold",
    "the test function at alpha_c,f's last iterate",
    "the test function at the fold's last iterate",
    "alpha_c,f's last Newton step in alpha (below curve.alpha_tol)",
    "the fold's last Newton step in alpha (below curve.alpha_tol)",
    "|grad E|_2 at the fold (below continuation.newton_tol)",
    "the lowest eigenvalue of the full Hessian at alpha_c,f (~ 0)",
    "the second eigenvalue there (> 0: the root is the lowest mode's)",
    "the lowest eigenvalue at the fold (~ 0)",
    "the second eigenvalue at the fold",
    "E'''[phi, phi, phi] at alpha_c,f, phi the unit critical mode towards the dome (the transcritical coefficient)",
    "d lambda_min / d alpha along the flat branch at alpha_c,f",
    "the bifurcating branch's initial direction in alpha on the dome's side, -cubic / (2 dlambda_dalpha) (< 0: subcritical, a band)",
    "the shape height of the fold's state (max z - min z; 0 would be the flat state, which also solves the fold's system at alpha_c,f)",
    "of lambda1_c_f and lambda2_c_f the one farther from 0: the lowest eigenvalue of another mode at alpha_c,f (< 0: another mode lost stability at a lower alpha, the point is not the flat state's first instability)",
    "wall time of the point's two locations (the first point: with the start's one-parameter band)",
    "curve.compare: alpha_c,f of the one-parameter band at the point (0: the one-parameter protocol finds no band there)",
    "curve.compare: alpha_c3,f of the one-parameter band at the point (0: no band)",
    "curve.compare: wall time of the one-parameter band at the point (0: no band)"};

static void set_param(const sd_params *p, sd_model *md, double v)
{
    if (p->curve_param == SD_CURVE_EPSILON) md->lj_eps = v;
    else md->kappa = sd_kappa_from_gamma(p->kappa_from_in ? p->k_ratio : 1.0, v);
}

static double point_p(const sd_params *p, int i)
{
    const double f = (double)i / p->curve_steps;
    if (i == p->curve_steps) return p->curve_end;
    return p->curve_log ? p->curve_start * pow(p->curve_end / p->curve_start, f) : p->curve_start + f * (p->curve_end - p->curve_start);
}

/* least-squares slope of ln y (ln |y| with absy) against ln x over the points with both > 0 (NAN with fewer than 2) */
static double log_slope(const double *x, const double *yv, int n, int absy)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int i = 0; i < n; i++) {
        const double y = absy ? fabs(yv[i]) : yv[i];
        if (!(x[i] > 0 && y > 0)) continue;
        const double lx = log(x[i]), ly = log(y);
        sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly; m++;
    }
    if (m < 2) return NAN;
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

static double dotn(const double *a, const double *b, int n)
{
    double s = 0;
    for (int k = 0; k < n; k++) s += a[k] * b[k];
    return s;
}

/* the one-parameter band at the model's current parameters: alpha_c,f and alpha_c3,f, the fold's
 * state into xfold, the flat state at alpha_c,f and its mode into xc and phi (NULL: not kept).
 * Returns 0, or 1 with a message. */
static int one_param(const sd_swim_env *env, double *acf, double *a3, double *xfold, double *xc, double *phi, char *err, size_t errlen)
{
    const sd_kl_input in = sd_swim_kl_input(env);
    sd_kl *k = sd_kl_create(&in, err, errlen);
    if (!k) return 1;
    *acf = sd_kl_alpha_cf(k);
    *a3 = sd_kl_alpha_fold(k);
    if (xfold) sd_kl_fold_state(k, xfold);
    if (xc) sd_kl_critical_state(k, xc, phi);
    sd_kl_free(k);
    return 0;
}

sd_status sd_swim_curve(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen)
{
    const sd_params *p = env->p;
    const int N = p->curve_steps + 1, n3 = 3 * env->m->nv;
    const double w0 = omp_get_wtime(), atol = p->curve_alpha_tol;
    sd_status rc = SD_OK;
    char e[1024] = "";
    double *col[C_NCOL] = {0};
    double *buf = malloc(sizeof(double) * (size_t)n3 * 8);
    double *xf = buf, *bf = buf + n3, *xd = buf + 2 * n3, *bd = buf + 3 * n3, *xd1 = buf + 4 * n3, *xd2 = buf + 5 * n3, *phi = buf + 6 * n3, *vec = buf + 7 * n3;
    double *vec2 = malloc(sizeof(double) * (size_t)n3 * 2);
    sd_flatinst *fi = sd_flatinst_create(env->md, SD_FLAT_TANGENT_HELD, 2, p->newton_tol);
    for (int c = 0; c < C_NCOL; c++) if (!(col[c] = malloc(sizeof(double) * (size_t)N))) rc = SD_ERROR;
    if (rc || !buf || !vec2 || !fi) { snprintf(err, errlen, "out of memory"); rc = SD_ERROR; goto done; }
    static const char *const pname[2] = {"frame.epsilon", "material.gamma_FvK"};
    const char *pn = pname[p->curve_param];
    char stage[160];
    snprintf(stage, sizeof stage, "curve n_B=%d: alpha_c,f and alpha_c3,f in %s from %g to %g, %d points", p->n_B, pn, p->curve_start, p->curve_end, N);
    sd_progress_stage(env->pr, stage, N);
    double wall_curve = 0, wall_direction = 0, wall_kl = 0, wall_cmp = 0, wall_start = 0, wall_kl1 = 0, wall_cmp1 = 0;
    int kl_failed = 0;
    /* the start: the one-parameter band at p_0 */
    double acf = NAN, a3 = NAN, acf_k, a3_k;
    {
        const double t0 = omp_get_wtime();
        set_param(p, env->md, point_p(p, 0));
        if (one_param(env, &acf_k, &a3_k, xd, xf, bf, e, sizeof e)) { snprintf(err, errlen, "curve: the band at %s = %g: %s", pn, point_p(p, 0), e); rc = SD_ERROR; goto done; }
        acf = acf_k;
        a3 = a3_k;
        double lam[1];
        if (sd_branch_modes(fi->fb.full, a3, xd, 1, lam, bd, e, sizeof e)) { snprintf(err, errlen, "curve: the mode at the fold: %s", e); rc = SD_ERROR; goto done; }
        wall_start = omp_get_wtime() - t0;
        wall_curve += wall_start;
    }
    for (int i = 0; i < N; i++) {
        const double pi = point_p(p, i), t0 = omp_get_wtime();
        set_param(p, env->md, pi);
        /* the secant predictors (alpha_c,f: alpha only; the flat state follows by the flat branch) */
        if (i >= 2) {
            const double r = (pi - col[C_P][i - 1]) / (col[C_P][i - 1] - col[C_P][i - 2]);
            acf = col[C_ACF][i - 1] + r * (col[C_ACF][i - 1] - col[C_ACF][i - 2]);
            a3 = col[C_A3][i - 1] + r * (col[C_A3][i - 1] - col[C_A3][i - 2]);
            for (int k = 0; k < n3; k++) xd[k] = xd1[k] + r * (xd1[k] - xd2[k]);
            if (sd_flat_branch_at(&fi->fb, col[C_ACF][i - 1], acf, xf, NULL)) { snprintf(err, errlen, "curve: the flat state at %s = %g: %s", pn, pi, fi->fb.err); rc = SD_ERROR; goto done; }
        }
        sd_tp_info icf, ifo;
        if ((rc = sd_tp_flat_locate(fi, &acf, xf, bf, atol, &icf, e, sizeof e))) { snprintf(err, errlen, "curve: alpha_c,f at %s = %g: %s", pn, pi, e); goto done; }
        if ((rc = sd_tp_fold_locate(fi->fb.full, &a3, xd, bd, p->newton_tol, atol, &ifo, e, sizeof e))) { snprintf(err, errlen, "curve: alpha_c3,f at %s = %g: %s", pn, pi, e); goto done; }
        col[C_WPT][i] = omp_get_wtime() - t0 + (i == 0 ? wall_start : 0.0);
        wall_curve += omp_get_wtime() - t0;
        if (i >= 1) memcpy(xd2, xd1, sizeof(double) * (size_t)n3);
        memcpy(xd1, xd, sizeof(double) * (size_t)n3);
        if (i == 0) memcpy(xd2, xd, sizeof(double) * (size_t)n3);
        col[C_P][i] = pi; col[C_ACF][i] = acf; col[C_A3][i] = a3; col[C_BAND][i] = acf - a3;
        col[C_ITCF][i] = icf.iter; col[C_ITF][i] = ifo.iter; col[C_GCF][i] = icf.g; col[C_GF][i] = ifo.g;
        col[C_DACF][i] = icf.dalpha; col[C_DAF][i] = ifo.dalpha; col[C_GRADF][i] = ifo.gnorm;
        /* the checks of the roots and the branch's direction */
        const double t1 = omp_get_wtime();
        double lam[2];
        if (sd_branch_modes(fi->fb.full, acf, xf, 2, lam, vec2, e, sizeof e)) { snprintf(err, errlen, "curve: the modes at alpha_c,f: %s", e); rc = SD_ERROR; goto done; }
        col[C_L1CF][i] = lam[0]; col[C_L2CF][i] = lam[1];
        col[C_LOTH][i] = fabs(lam[0]) <= fabs(lam[1]) ? lam[1] : lam[0];
        memcpy(phi, bf, sizeof(double) * (size_t)n3);
        for (int k = 0; k < n3; k++) vec[k] = xd[k] - xf[k];
        if (dotn(phi, vec, n3) < 0) for (int k = 0; k < n3; k++) phi[k] = -phi[k];
        double g0, dl;
        if (sd_tp_flat_g(fi, acf, xf, phi, +1.0, &g0, &dl, vec, e, sizeof e)) { snprintf(err, errlen, "curve: dlambda/dalpha at alpha_c,f: %s", e); rc = SD_ERROR; goto done; }
        /* (+1: v' H' v with v = phi / (phi' phi) = phi at the root, the eigenvalue's derivative) */
        const double cub = sd_tp_cubic(fi->fb.full, acf, xf, phi);
        col[C_CUB][i] = cub; col[C_DLAM][i] = dl; col[C_DIR][i] = -cub / (2 * dl);
        if (sd_branch_modes(fi->fb.full, a3, xd, 2, lam, NULL, e, sizeof e)) { snprintf(err, errlen, "curve: the modes at the fold: %s", e); rc = SD_ERROR; goto done; }
        col[C_L1F][i] = lam[0]; col[C_L2F][i] = lam[1];
        col[C_DZF][i] = sd_shape_height(env->m, xd);
        wall_direction += omp_get_wtime() - t1;
        col[C_KACF][i] = col[C_KA3][i] = col[C_WKL][i] = 0;
        if (p->curve_compare) {
            const double t2 = omp_get_wtime();
            if (one_param(env, &col[C_KACF][i], &col[C_KA3][i], NULL, NULL, NULL, e, sizeof e)) {
                fprintf(stderr, "%swarning: curve.compare: no one-parameter band at %s = %g: %s\n", sd_msg_prefix(), pn, pi, e);
                col[C_KACF][i] = col[C_KA3][i] = col[C_WKL][i] = 0;
                kl_failed++;
            } else {
                col[C_WKL][i] = omp_get_wtime() - t2;
                wall_kl += col[C_WKL][i];
                wall_cmp += col[C_WPT][i];
                if (i > 0) { wall_kl1 += col[C_WKL][i]; wall_cmp1 += col[C_WPT][i]; }
            }
        }
        fprintf(stderr, "%scurve: %s = %.6g: alpha_c,f = %.10f (%d it), alpha_c3,f = %.10f (%d it), band %.4g, direction %.4g\n", sd_msg_prefix(), pn, pi, acf,
                icf.iter, a3, ifo.iter, acf - a3, col[C_DIR][i]);
        if (col[C_LOTH][i] < 0)
            fprintf(stderr, "%swarning: curve: at %s = %.6g another mode's eigenvalue is %.3g at alpha_c,f: it lost stability first (the followed root is not the first instability)\n",
                    sd_msg_prefix(), pn, pi, col[C_LOTH][i]);
        char what[96];
        snprintf(what, sizeof what, "%s = %.6g", pn, pi);
        sd_progress_step(env->pr, what);
    }
    /* the results */
    {
        int nr = 0, sign_changes = 0, not_first = 0;
        double crossing = NAN;
        double cusp = NAN, dmax_cf = 0, dmax_f = 0, lam1max = 0, lam2min = INFINITY, dzmin = INFINITY;
        for (int i = 0; i < N; i++) {
            if (col[C_LOTH][i] > 0) lam1max = fmax(lam1max, fmin(fabs(col[C_L1CF][i]), fabs(col[C_L2CF][i])));
            lam1max = fmax(lam1max, fmin(fabs(col[C_L1F][i]), fabs(col[C_L2F][i])));
            lam2min = fmin(lam2min, fmin(col[C_LOTH][i], fabs(col[C_L1F][i]) <= fabs(col[C_L2F][i]) ? col[C_L2F][i] : col[C_L1F][i]));
            dzmin = fmin(dzmin, col[C_DZF][i]);
            not_first += col[C_LOTH][i] < 0;
            if (i > 0 && !isfinite(crossing) && col[C_LOTH][i - 1] > 0 && col[C_LOTH][i] < 0) {
                const double f = col[C_LOTH][i - 1] / (col[C_LOTH][i - 1] - col[C_LOTH][i]);
                crossing = p->curve_log ? col[C_P][i - 1] * pow(col[C_P][i] / col[C_P][i - 1], f) : col[C_P][i - 1] + f * (col[C_P][i] - col[C_P][i - 1]);
            }
            if (p->curve_compare && col[C_KACF][i] > 0) { dmax_cf = fmax(dmax_cf, fabs(col[C_ACF][i] - col[C_KACF][i])); dmax_f = fmax(dmax_f, fabs(col[C_A3][i] - col[C_KA3][i])); }
            if (i > 0 && col[C_DIR][i] * col[C_DIR][i - 1] < 0) {
                sign_changes++;
                if (!isfinite(cusp)) cusp = col[C_P][i - 1] + (col[C_P][i] - col[C_P][i - 1]) * col[C_DIR][i - 1] / (col[C_DIR][i - 1] - col[C_DIR][i]);
            }
        }
        const double expo = log_slope(col[C_P], col[C_BAND], N, 0), dexpo = log_slope(col[C_P], col[C_DIR], N, 1);
        int all_sub = 1;
        for (int i = 0; i < N; i++) if (!(col[C_DIR][i] < 0)) all_sub = 0;
        struct { const char *n; double v; const char *u, *d; } R[40];
#define RES(N_, V, U, D) do { R[nr].n = (N_); R[nr].v = (V); R[nr].u = (U); R[nr].d = (D); nr++; } while (0)
        RES("curve_points", N, "1", "points of the curve (curve.steps + 1)");
        RES("curve_parameter", p->curve_param, "1", "curve.parameter: 0 frame.epsilon, 1 material.gamma_FvK");
        RES("alpha_c_f_start", col[C_ACF][0], "1", "alpha_c,f at curve.start");
        RES("alpha_c3_f_start", col[C_A3][0], "1", "alpha_c3,f at curve.start");
        RES("alpha_c_f_end", col[C_ACF][N - 1], "1", "alpha_c,f at curve.end");
        RES("alpha_c3_f_end", col[C_A3][N - 1], "1", "alpha_c3,f at curve.end");
        RES("band_width_start", col[C_BAND][0], "1", "alpha_c,f - alpha_c3,f at curve.start");
        RES("band_width_end", col[C_BAND][N - 1], "1", "alpha_c,f - alpha_c3,f at curve.end");
        RES("lambda_root_abs_max", lam1max, "k_out", "the largest |eigenvalue nearest 0| of the full Hessian at the located points (alpha_c,f where it is the first instability, and the fold): the roots' own eigenvalue");
        RES("lambda_other_min", lam2min, "k_out", "the smallest other eigenvalue of the two lowest at the located points (> 0: each root is the lowest mode's)");
        RES("dz_fold_min", dzmin, "R", "the smallest shape height of the fold's state over the points");
        RES("points_not_first", not_first, "1", "points where another mode lost stability first (lambda_other_c_f < 0): there alpha_c,f is the followed mode's root, not the flat state's first instability");
        if (isfinite(crossing)) RES("mode_crossing_p", crossing, "(curve.parameter's)", "where another mode's eigenvalue at alpha_c,f first crosses 0 (interpolated in curve.spacing): beyond it another mode goes unstable first");
        RES("direction_sign_changes", sign_changes, "1", "changes of sign of the branch's initial direction in alpha between neighbouring points");
        if (isfinite(cusp)) RES("cusp_p", cusp, "(curve.parameter's)", "where the direction changes sign first (linear between the two points): the band closes");
        RES("band_exponent", expo, "1", "k in band_width ~ p^k, least squares in ln-ln over the points");
        RES("direction_exponent", dexpo, "1", "k in |direction| ~ p^k, least squares in ln-ln over the points");
        if (isfinite(expo) && p->curve_param == SD_CURVE_EPSILON) {
            RES("band_exponent_epsilon", expo, "1", "band_exponent for curve.parameter = epsilon");
            if (sign_changes == 0 && all_sub && expo > 0)
                RES("cusp_epsilon", 0.0, "k_out R^-2", "where the band closes in epsilon: the direction is subcritical at every point and the band's power law vanishes only at epsilon = 0");
        }
        if (isfinite(cusp) && p->curve_param == SD_CURVE_EPSILON) RES("cusp_epsilon", cusp, "k_out R^-2", "cusp_p for curve.parameter = epsilon");
        if (isfinite(cusp) && p->curve_param == SD_CURVE_GAMMA_FVK) RES("cusp_gamma_FvK", cusp, "1", "cusp_p for curve.parameter = gamma_FvK");
        if (p->curve_compare) {
            RES("max_diff_alpha_c_f", dmax_cf, "1", "curve.compare: the largest |alpha_c,f - the one-parameter band's| over the points");
            RES("max_diff_alpha_c3_f", dmax_f, "1", "curve.compare: the largest |alpha_c3,f - the one-parameter band's| over the points");
            RES("one_param_failed", kl_failed, "1", "curve.compare: points where the one-parameter protocol finds no band (left out of the differences and the cost)");
            RES("wall_one_param", wall_kl, "s", "curve.compare: wall time of the one-parameter bands at the points where they exist");
            if (wall_kl > 0) RES("cost_two_param_over_one_param", wall_cmp / wall_kl, "1", "curve.compare: the curve's wall time over the one-parameter bands' at the same points in the same run (the start's band counted to the curve)");
        }
        if (wall_kl1 > 0) RES("cost_continued_point_over_one_param", wall_cmp1 / wall_kl1, "1", "curve.compare: the same without the first point (whose start is a one-parameter band): what one more point of the curve costs against one more one-parameter band");
        RES("wall_curve", wall_curve, "s", "wall time of the curve's locations (the start's one-parameter band included; not the checks)");
        RES("wall_checks", wall_direction, "s", "wall time of the eigenvalue checks and the directions");
        RES("wall_total", omp_get_wtime() - w0, "s", "wall time of the protocol");
        for (int c = 0; c < C_NCOL && !rc; c++) {
            if (c >= C_KACF && !p->curve_compare) continue;
            char path[80];
            snprintf(path, sizeof path, "curve/%s", c_name[c]);
            if (sd_h5_series(h, path, col[c], (size_t)N, c_unit[c], c_desc[c])) rc = SD_ERROR;
        }
        for (int q = 0; q < nr && !rc; q++)
            if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) rc = SD_ERROR;
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
#undef RES
    }
done:
    for (int c = 0; c < C_NCOL; c++) free(col[c]);
    free(buf); free(vec2);
    sd_flatinst_free(fi);
    return rc;
}
