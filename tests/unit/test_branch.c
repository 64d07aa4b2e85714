/* branch: the continuation sweep (sweep.method = "continuation", task_sweep_cont.c) against the
 * kick sweep and against task critical's root finder, its fold, and the branch core's tangent
 * against a finite difference of two converged points. Small meshes (n_B = 24, 28): seconds.
 *
 *   - every stable equilibrium the kick sweep finds at a grid alpha (flat or curved, both legs) on a
 *     branch connected to the flat one is on a stable continued branch at the same alpha (the same
 *     height within 5 %): energies agree to 1e-8 relative (the kick sweep minimised to
 *     |grad E| < 1e-10, its energy error ~ |grad E|^2 / lambda); at least 80 % of its points are
 *     such (a snap can land on a branch not connected to the flat one);
 *   - the fold of the framed disk's dome branch: lambda_min ~ 0 and dalpha/ds ~ 0 there, and it
 *     lies between the kick sweep's last curved and first flat point on the way down;
 *   - the bifurcation points of the continued flat branch (framed alpha_c,f; free alpha_c,e and
 *     alpha_c,h) equal sd_critical_alpha's thresholds to 1e-7 (its tolerance);
 *   - dx/dalpha from sd_branch_tangent against (x(alpha + d) - x(alpha - d)) / 2d of two
 *     Newton-converged flat states. */
#include "tests.h"
#include "branch.h"
#include "mesh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* rows of `snapdisk export FILE GROUP` (numbers only), ncol columns each; returns the row count */
static int read_group(const char *file, const char *group, int ncol, double **rows)
{
    char cmd[1200], line[8192];
    snprintf(cmd, sizeof cmd, "%s export '%s' %s 2>/dev/null", sd_test_bin(), file, group); /* (the framed sweep has no h legs) */
    FILE *f = popen(cmd, "r");
    int n = 0, cap = 0;
    *rows = NULL;
    while (f && fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        if (n == cap) { cap = cap ? 2 * cap : 256; *rows = realloc(*rows, sizeof(double) * (size_t)cap * ncol); }
        char *s = line;
        for (int k = 0; k < ncol; k++) (*rows)[(size_t)n * ncol + k] = strtod(s, &s);
        n++;
    }
    if (f) pclose(f);
    return n;
}

/* The kick sweep's points against the continuation's stable grid points (columns as written:
 * kick: alpha E ... dz at kdz; continuation: alpha E ... dz at cdz, branch, on_grid, stable at
 * cbr, cbr+1, cbr+2). Prints and returns the largest relative energy difference; *matched and
 * *total count the kick points with a counterpart (same alpha, class and height) and all stable kick points. */
static double compare(const char *kick, const char *cont, int kcol, int kdz, int klam, int ccol, int cdz, int cbr, double dz_flat,
                      double lambda_tol, int *matched, int *total)
{
    double *C = NULL;
    int nc = read_group(cont, "continuation", ccol, &C);
    ck_assert_int_gt(nc, 10);
    const char *legs[4] = {"sweep_e_up", "sweep_e_down", "sweep_h_down", "sweep_h_up"};
    double worst = 0, worst_a = NAN, escale = 0;
    *matched = *total = 0;
    /* relative to |E|, or to 1e-4 of the sweep's largest energy where |E| is below that (the
     * unswollen free disk has E = 0; a kicked and minimised one ~1e-17) */
    for (int j = 0; j < nc; j++) escale = fmax(escale, 1e-4 * fabs(C[(size_t)j * ccol + 1]));
    for (int l = 0; l < 4; l++) {
        double *K = NULL;
        int nk = read_group(kick, legs[l], kcol, &K);
        for (int i = 0; i < nk; i++) {
            const double *k = K + (size_t)i * kcol;
            if (k[klam] < -lambda_tol) continue; /* the kick sweep's unstable points (pseudo-hysteresis) */
            (*total)++;
            int curved = k[kdz] > dz_flat;
            double best = INFINITY;
            for (int j = 0; j < nc; j++) {
                const double *c = C + (size_t)j * ccol;
                if (fabs(c[0] - k[0]) > 1e-12 || c[cbr + 1] != 1 || c[cbr + 2] != 1) continue;
                if (curved != (c[cbr] >= 1 && c[cdz] > dz_flat)) continue;
                /* the same state: the same height within 5 % (a kick may tilt a free disk a little;
                 * a state of another branch, not connected to the flat one, differs by far more) */
                if (curved && fabs(c[cdz] - k[kdz]) > 0.05 * k[kdz]) continue;
                best = fmin(best, fabs(c[1] - k[1]) / fmax(fabs(k[1]), escale));
            }
            if (!isfinite(best)) continue;
            (*matched)++;
            if (best > worst) { worst = best; worst_a = k[0]; }
        }
        free(K);
    }
    free(C);
    printf("MEASURED: continuation vs kick sweep (%s): %d of %d stable kick points on a stable continued branch, "
           "largest relative energy difference %.3g (alpha = %.6f); the rest lie on branches not connected to the flat one\n",
           kick, *matched, *total, worst, worst_a);
    return worst;
}

START_TEST(test_cont_framed)
{
    char dir[256], kick[400], cont[400], cmd[2000], log[16384];
    sd_test_mkdtemp(dir, sizeof dir, "sd_cont_framed");
    snprintf(kick, sizeof kick, "%s/kick.h5", dir);
    snprintf(cont, sizeof cont, "%s/cont.h5", dir);
    const char *set = "--quality draft --threads 1 --set mesh.n_B=28 --set sweep.alpha_max=1.014 --set relax.grad_tol=1e-10";
    snprintf(cmd, sizeof cmd, "run figures/fig-8/scene.cfg -o %s %s", kick, set);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    snprintf(cmd, sizeof cmd, "run figures/fig-8/scene.cfg -o %s %s --set sweep.method=continuation", cont, set);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    int matched, total;
    /* kick: alpha E E_s E_H E_K E_B E_pot dz lambda_min ...; continuation: ... dz(7) ... branch(11) on_grid stable */
    double worst = compare(kick, cont, 13, 7, 8, 15, 7, 11, 2e-3, 1e-7, &matched, &total);
    ck_assert_int_ge(matched, 25);
    ck_assert_int_ge(5 * matched, 4 * total);
    ck_assert_msg(worst < 1e-8, "energies differ by %.3g relative", worst);
    double acf = sd_test_result(cont, "alpha_c_f"), acrit = sd_test_result(cont, "alpha_c_f_critical");
    double fold = sd_test_result(cont, "alpha_c3_f_fold"), lf = sd_test_result(cont, "lambda_fold"), ta = sd_test_result(cont, "dalpha_ds_fold");
    double c3 = sd_test_result(kick, "alpha_c3_f"), c3l = sd_test_result(kick, "alpha_c3_f_last_curved");
    double bf = sd_test_result(cont, "barrier_flat_max"), bd = sd_test_result(cont, "barrier_dome_max");
    printf("MEASURED: framed n_B = 28: alpha_c_f %.10f (continuation) vs %.10f (sd_critical_alpha), difference %.2g; fold alpha_c3_f %.10f "
           "with lambda_min %.3g, dalpha/ds %.3g; kick sweep flat again at %.4f, last curved %.4f; barriers flat->dome %.3g, dome->flat %.3g k_out R^2\n",
           acf, acrit, acf - acrit, fold, lf, ta, c3, c3l, bf, bd);
    ck_assert_double_eq_tol(acf, acrit, 1e-7);
    ck_assert(fabs(lf) < 1e-8);   /* the dome's lambda_min is ~1e-3 a few d_alpha above the fold */
    ck_assert(fabs(ta) < 1e-6);
    ck_assert(fold > c3 - 1e-12 && fold < c3l + 1e-12); /* the kick sweep flattens between its last curved point and the next */
    ck_assert(fold < acf);
    ck_assert(bf > 0 && bd > bf); /* leaving the shallow flat minimum is the easier way */
    sd_test_rmtree(dir);
}
END_TEST

START_TEST(test_cont_free)
{
    char dir[256], kick[400], cont[400], cmd[2000], log[16384];
    sd_test_mkdtemp(dir, sizeof dir, "sd_cont_free");
    snprintf(kick, sizeof kick, "%s/kick.h5", dir);
    snprintf(cont, sizeof cont, "%s/cont.h5", dir);
    const char *set = "--quality draft --threads 1 --set mesh.n_B=24 --set sweep.alpha_max=1.048 --set sweep.alpha_min=0.972 --set relax.grad_tol=1e-10";
    snprintf(cmd, sizeof cmd, "run figures/fig-5/scene.cfg -o %s %s", kick, set);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    snprintf(cmd, sizeof cmd, "run figures/fig-5/scene.cfg -o %s %s --set sweep.method=continuation", cont, set);
    ck_assert_msg(sd_test_run(cmd, log, sizeof log) == 0, "%s", log);
    int matched, total;
    /* kick (no E_pot): alpha E E_s E_H E_K E_B dz lambda_min lambda_nonrigid ...; continuation: dz(6) ... branch(10) */
    double worst = compare(kick, cont, 12, 6, 8, 14, 6, 10, 2e-3, 1e-7, &matched, &total);
    ck_assert_int_ge(matched, 25);
    ck_assert_int_ge(5 * matched, 4 * total);
    ck_assert_msg(worst < 1e-8, "energies differ by %.3g relative", worst);
    double ace = sd_test_result(cont, "alpha_c_e"), acec = sd_test_result(cont, "alpha_c_e_critical");
    double ach = sd_test_result(cont, "alpha_c_h"), achc = sd_test_result(cont, "alpha_c_h_critical");
    double g1 = sd_test_result(cont, "gauge_check_lambda_1"), n1 = sd_test_result(cont, "gauge_check_lambda_nonrigid_1");
    double g2 = sd_test_result(cont, "gauge_check_lambda_2"), n2 = sd_test_result(cont, "gauge_check_lambda_nonrigid_2");
    printf("MEASURED: free n_B = 24: alpha_c_e %.10f vs %.10f (sd_critical_alpha), alpha_c_h %.10f vs %.10f; gauged lambda_min %.4g vs "
           "lambda_nonrigid %.4g (alpha_max), %.4g vs %.4g (alpha_min)\n", ace, acec, ach, achc, g1, n1, g2, n2);
    ck_assert_double_eq_tol(ace, acec, 1e-7);
    ck_assert_double_eq_tol(ach, achc, 1e-7);
    /* the flat states beyond both thresholds are unstable in both descriptions (the gauge keeps the inertia) */
    ck_assert(g1 < 0 && n1 < 0 && g2 < 0 && n2 < 0);
    sd_test_rmtree(dir);
}
END_TEST

START_TEST(test_tangent_fd)
{
    /* the framed disk's flat branch (z held): dx/dalpha by the tangent and by central differences */
    char err[256] = "";
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 24, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
    md->swell = SD_SWELL_HOMOGENEOUS;
    ck_assert_int_eq(sd_model_frame(md, 0, 1, 7.3e-7, 0.01, 0.2, 0), 0);
    const int n3 = 3 * m->nv;
    int *held = malloc(sizeof(int) * n3);
    for (int k = 0; k < n3; k++) held[k] = md->fixed[k] || k % 3 == 2;
    sd_branch *b = sd_branch_create(md, held);
    double *x = malloc(sizeof(double) * n3), *xp = malloc(sizeof(double) * n3), *xm = malloc(sizeof(double) * n3), *t = malloc(sizeof(double) * n3);
    const double a = 1.00437, d = 1e-5;
    memcpy(x, m->x0, sizeof(double) * n3);
    ck_assert_int_eq(sd_branch_newton(b, a, x, 1e-12, 40, NULL, err, sizeof err), 0);
    ck_assert_int_eq(sd_branch_tangent(b, a, x, t, err, sizeof err), 0);
    memcpy(xp, x, sizeof(double) * n3);
    memcpy(xm, x, sizeof(double) * n3);
    ck_assert_int_eq(sd_branch_newton(b, a + d, xp, 1e-12, 40, NULL, err, sizeof err), 0);
    ck_assert_int_eq(sd_branch_newton(b, a - d, xm, 1e-12, 40, NULL, err, sizeof err), 0);
    double e = 0, tn = 0;
    for (int k = 0; k < n3; k++) { double fd = (xp[k] - xm[k]) / (2 * d); e = fmax(e, fabs(fd - t[k])); tn = fmax(tn, fabs(t[k])); }
    printf("MEASURED: flat-branch tangent at alpha = %.5f: max |dx/dalpha| %.4g, largest difference from the central difference (d = %g) %.3g\n", a, tn, d, e);
    ck_assert(tn > 0.1);
    ck_assert(e < 1e-4 * tn);
    free(x); free(xp); free(xm); free(t); free(held);
    sd_branch_free(b);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* A flat branch that cannot reach the end of its range says where it ends and why: fig 11's thickest
 * disk (h = 0.14 R, gamma_FvK = 544.2, alpha_max = 1.196) on an n_B = 32 mesh has no flat state beyond
 * a fold of its in-plane problem at alpha = 1.16119 (a triangle of the compressed mesh collapsing);
 * Newton at the next alpha step diverges there. The run fails, names the fold, the mesh's most
 * compressed triangle and what to change, and writes no output. */
START_TEST(test_flat_fold_reported)
{
    char log[8192];
    const char *out = sd_test_tmp("/tmp/flat_fold.h5");
    char args[1024];
    snprintf(args, sizeof args, "run figures/fig-11/scene.cfg -o '%s' --quality draft --quiet --threads 1 --set mesh.n_B=32 "
             "--set material.gamma_FvK=544.21769 --set swim.alpha_max=1.196 --set swim.release=max", out);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 1);
    const char *at = strstr(log, "the flat (in-plane) state has a fold at alpha = ");
    ck_assert_msg(at != NULL, "no fold named: %s", log);
    double af = atof(at + strlen("the flat (in-plane) state has a fold at alpha = "));
    printf("MEASURED: flat branch fold at alpha = %.8f (n_B = 32, h = 0.14 R)\n", af);
    ck_assert_msg(fabs(af - 1.16119) < 1e-4, "fold at %.8f", af);
    ck_assert_msg(strstr(log, "most compressed triangle") && strstr(log, "end the alpha range before it"), "%s", log);
    ck_assert(!sd_test_exists(out));
}
END_TEST

Suite *suite_branch(void)
{
    Suite *s = suite_create("branch");
    TCase *tc = tcase_create("branch");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_tangent_fd);
    tcase_add_test(tc, test_cont_framed);
    tcase_add_test(tc, test_cont_free);
    tcase_add_test(tc, test_flat_fold_reported);
    suite_add_tcase(s, tc);
    return s;
}
