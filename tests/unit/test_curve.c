/* The two-parameter continuation of the band's ends (swim.integrator = "curve", src/solvers/twopar.h):
 * the bordered test function's derivatives against finite differences of itself (and a wrong sign
 * that the same comparison rejects), the curve's points against one-parameter kramers runs at the
 * same parameter (in the run and in a separate run), the branch's initial direction in the limit
 * epsilon -> 0 against the normal form, and the scene's refusals. */
#include "tests.h"
#include "flatinst.h"
#include "mesh.h"
#include "twopar.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* fig 10's draft disk: n_B = 24, homogeneous swelling, pinned frame, the attraction epsilon = 3.979e-7 */
static sd_model *fig10_draft(sd_mesh **m)
{
    char err[256] = "";
    ck_assert_int_eq(sd_mesh_disk(m, 24, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(*m, 1.0, 1066.0, 0);
    md->swell = SD_SWELL_HOMOGENEOUS;
    ck_assert_int_eq(sd_model_frame(md, 0, 1, 3.979e-7, 0.01, 0.2, 0), 0);
    return md;
}

/* |dg/dalpha - the central difference of g| / |the difference| along the flat branch, 2e-4 above
 * alpha_c,f, dg/dalpha by the formula times sign (-1 the formula's own) */
static double flat_dg_error(double sign)
{
    sd_mesh *m;
    sd_model *md = fig10_draft(&m);
    const int n3 = 3 * m->nv;
    char err[512] = "";
    sd_flatinst *fi = sd_flatinst_create(md, SD_FLAT_TANGENT_HELD, 1, 1e-12);
    double *xc = malloc(sizeof(double) * n3), *b = malloc(sizeof(double) * n3), *x = malloc(sizeof(double) * n3), acf;
    ck_assert_int_eq(sd_flatinst_walk(fi, m->x0, 0.002, 1.1, NULL, xc, &acf, NULL), SD_OK);
    ck_assert_int_eq(sd_flatinst_lowest_mode(fi, xc, b), SD_OK);
    const double a = acf + 2e-4, h = 1e-6;
    double g, dg, gp, gm, dummy;
    memcpy(x, xc, sizeof(double) * n3);
    ck_assert_int_eq(sd_flat_branch_at(&fi->fb, acf, a, x, NULL), SD_OK);
    ck_assert_int_eq(sd_tp_flat_g(fi, a, x, b, sign, &g, &dg, NULL, err, sizeof err), SD_OK);
    ck_assert_int_eq(sd_flat_branch_at(&fi->fb, a, a + h, x, NULL), SD_OK);
    ck_assert_int_eq(sd_tp_flat_g(fi, a + h, x, b, sign, &gp, &dummy, NULL, err, sizeof err), SD_OK);
    ck_assert_int_eq(sd_flat_branch_at(&fi->fb, a + h, a - h, x, NULL), SD_OK);
    ck_assert_int_eq(sd_tp_flat_g(fi, a - h, x, b, sign, &gm, &dummy, NULL, err, sizeof err), SD_OK);
    const double fd = (gp - gm) / (2 * h), e = fabs(dg - fd) / fabs(fd);
    printf("MEASURED: curve: flat branch 2e-4 above alpha_c,f = %.8f: g = %.4g, dg/dalpha %.6g (sign %+g) against the central difference %.6g: relative error %.2g\n",
           acf, g, dg, sign, fd, e);
    free(xc); free(b); free(x);
    sd_flatinst_free(fi);
    sd_model_free(md);
    sd_mesh_free(m);
    return e;
}

/* the largest relative error of g_x . d and g_alpha (the formula times sign) against central
 * differences of g, at a state off the flat one (the flat state plus a bump along the critical mode
 * and a fixed in-plane and out-of-plane perturbation), d a fixed direction of the free coordinates */
static double fold_deriv_error(double sign)
{
    sd_mesh *m;
    sd_model *md = fig10_draft(&m);
    const int n3 = 3 * m->nv;
    char err[512] = "";
    sd_flatinst *fi = sd_flatinst_create(md, SD_FLAT_TANGENT_HELD, 1, 1e-12);
    sd_branch *bf = fi->fb.full;
    double *xc = malloc(sizeof(double) * n3), *b = malloc(sizeof(double) * n3), *x = malloc(sizeof(double) * n3), *d = malloc(sizeof(double) * n3);
    double *v = malloc(sizeof(double) * n3), *gx = malloc(sizeof(double) * n3), *xs = malloc(sizeof(double) * n3), acf;
    ck_assert_int_eq(sd_flatinst_walk(fi, m->x0, 0.002, 1.1, NULL, xc, &acf, NULL), SD_OK);
    ck_assert_int_eq(sd_flatinst_lowest_mode(fi, xc, b), SD_OK);
    const int *held = sd_branch_held(bf);
    double dn = 0;
    for (int k = 0; k < n3; k++) {
        x[k] = xc[k] + (held[k] ? 0.0 : 0.02 * b[k] + 1e-4 * sin(0.37 * k));
        d[k] = held[k] ? 0.0 : sin(1.7 * k + 0.3);
        dn += d[k] * d[k];
    }
    for (int k = 0; k < n3; k++) d[k] /= sqrt(dn);
    const double a = acf - 5e-4, h = 1e-5, ha = 1e-6;
    double g, ga, gp, gm;
    ck_assert_int_eq(sd_tp_fold_derivs(bf, a, x, b, sign, &g, v, gx, &ga, err, sizeof err), SD_OK);
    double gxd = 0;
    for (int k = 0; k < n3; k++) gxd += gx[k] * d[k];
    for (int s = 1; s >= -1; s -= 2) {
        for (int k = 0; k < n3; k++) xs[k] = x[k] + s * h * d[k];
        ck_assert_int_eq(sd_branch_hessian(bf, a, xs, err, sizeof err), SD_OK);
        ck_assert_int_eq(sd_tp_bordered(bf, b, s > 0 ? &gp : &gm, NULL, err, sizeof err), SD_OK);
    }
    const double fdx = (gp - gm) / (2 * h);
    for (int s = 1; s >= -1; s -= 2) {
        ck_assert_int_eq(sd_branch_hessian(bf, a + s * ha, x, err, sizeof err), SD_OK);
        ck_assert_int_eq(sd_tp_bordered(bf, b, s > 0 ? &gp : &gm, NULL, err, sizeof err), SD_OK);
    }
    const double fda = (gp - gm) / (2 * ha), ex = fabs(gxd - fdx) / fabs(fdx), ea = fabs(ga - fda) / fabs(fda);
    printf("MEASURED: curve: off the flat state at alpha = %.8f: g = %.4g; g_x.d %.6g (sign %+g) against %.6g (relative error %.2g), g_alpha %.6g against %.6g (%.2g)\n",
           a, g, gxd, sign, fdx, ex, ga, fda, ea);
    free(xc); free(b); free(x); free(d); free(v); free(gx); free(xs);
    sd_flatinst_free(fi);
    sd_model_free(md);
    sd_mesh_free(m);
    return fmax(ex, ea);
}

START_TEST(test_curve_flat_dg)
{
    ck_assert_msg(flat_dg_error(-1.0) < 1e-4, "dg/dalpha along the flat branch disagrees with the difference of g");
    /* the fixture: the wrong sign of -w'H'v is detected by the same comparison */
    ck_assert(flat_dg_error(+1.0) > 1.0);
}
END_TEST

START_TEST(test_curve_fold_derivs)
{
    ck_assert_msg(fold_deriv_error(-1.0) < 1e-4, "g_x or g_alpha disagrees with the difference of g");
    ck_assert(fold_deriv_error(+1.0) > 1.0);
}
END_TEST

/* A curve in epsilon from fig 10's draft disk downwards, each point against the one-parameter band
 * found in the same run (curve.compare) and its last point against a separate kramers run there: both
 * ends to 1e-8 in alpha; each root the lowest mode's (the other eigenvalue > 0), the fold a dome. */
START_TEST(test_curve_agrees_one_param)
{
    char dir[256], args[1024], log[16384], out[300], kl[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_curve");
    snprintf(out, sizeof out, "%s/curve.h5", dir);
    snprintf(kl, sizeof kl, "%s/kl.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=curve --set swim.permeability=false "
             "--set curve.start=3.979e-7 --set curve.end=1e-7 --set curve.steps=3 --set curve.compare=true", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=kramers --set swim.permeability=false "
             "--set frame.epsilon=1e-7", kl);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double dcf = sd_test_result(out, "max_diff_alpha_c_f"), df = sd_test_result(out, "max_diff_alpha_c3_f"), nf = sd_test_result(out, "one_param_failed");
    const double acf = sd_test_result(out, "alpha_c_f_end"), a3 = sd_test_result(out, "alpha_c3_f_end");
    const double kacf = sd_test_result(kl, "alpha_c_f"), ka3 = sd_test_result(kl, "alpha_c3_f");
    const double lo = sd_test_result(out, "lambda_other_min"), dz = sd_test_result(out, "dz_fold_min"), cost = sd_test_result(out, "cost_two_param_over_one_param");
    printf("MEASURED: curve in epsilon 3.979e-7 -> 1e-7 (draft): largest differences from the one-parameter bands %.2g (alpha_c,f), %.2g (alpha_c3,f); "
           "at 1e-7 (%.10f, %.10f) against a kramers run's (%.10f, %.10f); other eigenvalue >= %.3g, fold height >= %.3g; cost ratio %.3f\n",
           dcf, df, acf, a3, kacf, ka3, lo, dz, cost);
    ck_assert(nf == 0);
    ck_assert(dcf < 1e-8 && df < 1e-8);
    ck_assert(fabs(acf - kacf) < 1e-8 && fabs(a3 - ka3) < 1e-8);
    ck_assert(lo > 0 && dz > 1e-3);
    sd_test_rmtree(dir);
}
END_TEST

/* The bifurcating branch's initial direction in alpha at alpha_c,f as epsilon -> 0: subcritical at
 * every epsilon > 0 (no change of sign: the band closes only at epsilon = 0), and linear in epsilon
 * (the cubic coefficient E'''[phi,phi,phi] is the attraction's, v'''(0) ~ epsilon, while dlambda/dalpha
 * tends to its epsilon = 0 value): the direction's exponent within 0.01 of 1 over 4e-11 .. 4e-9. The
 * fixture: over 4e-8 .. 4e-7, where the attraction's own stiffness moves alpha_c,f, the same check fails. */
static double direction_exponent(const char *dir, double e0, double e1, double *changes)
{
    char args[1024], log[16384], out[300];
    snprintf(out, sizeof out, "%s/dir-%g.h5", dir, e0);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=curve --set swim.permeability=false "
             "--set curve.start=%g --set curve.end=%g --set curve.steps=4 --set curve.spacing=log", out, e0, e1);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    *changes = sd_test_result(out, "direction_sign_changes");
    const double k = sd_test_result(out, "direction_exponent"), kb = sd_test_result(out, "band_exponent"), c = sd_test_result(out, "cusp_epsilon");
    printf("MEASURED: curve in epsilon %g -> %g: direction ~ epsilon^%.4f, band ~ epsilon^%.4f, %g changes of sign, cusp_epsilon %g\n", e0, e1, k, kb, *changes, c);
    return k;
}

START_TEST(test_curve_direction_limit)
{
    char dir[256];
    sd_test_mkdtemp(dir, sizeof dir, "sd_curvedir");
    double ch;
    const double k = direction_exponent(dir, 3.979e-9, 3.979e-11, &ch);
    ck_assert(ch == 0);
    ck_assert_msg(fabs(k - 1.0) < 0.01, "direction exponent %g", k);
    const double kf = direction_exponent(dir, 3.979e-7, 3.979e-8, &ch);
    ck_assert_msg(fabs(kf - 1.0) > 0.01, "the fixture's exponent %g passes the check", kf);
    sd_test_rmtree(dir);
}
END_TEST

/* The scene's refusals: clear message naming the key, non-zero exit, no output. */
START_TEST(test_curve_bad_input)
{
    char dir[256], args[1024], log[8192], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_curvebad");
    snprintf(out, sizeof out, "%s/bad.h5", dir);
    static const char *const bad[][2] = {
        {"--set curve.spacing=log --set curve.start=0", "curve.start"},
        {"--set curve.start=1e-7 --set curve.end=1e-7", "curve.start"},
        {"--set curve.parameter=gamma_FvK --set curve.start=1066 --set curve.end=0.5", "curve.end"},
        {"--set curve.parameter=thickness", "curve.parameter"},
        {"--set frame.attraction=false", "frame.attraction"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=curve --set swim.permeability=false %s", out, bad[i][0]);
        ck_assert_msg(sd_test_run(args, log, sizeof log) != 0, "%s: accepted", bad[i][0]);
        ck_assert_msg(strstr(log, bad[i][1]) != NULL, "%s: the message does not name %s: %s", bad[i][0], bad[i][1], log);
        ck_assert(!sd_test_exists(out));
    }
    sd_test_rmtree(dir);
}
END_TEST

/* The far side, epsilon = 0: the attraction gone, the disk is mirror-symmetric, E'''[phi,phi,phi] = 0,
 * the direction vanishes (to rounding, against its value at 1e-9) and the band closes (its width
 * below 1e-8, the difference Hessian's floor, where at 1e-9 it is 1.6e-6): the fold's system
 * converges to the flat bifurcation itself. The fixture: at epsilon = 5e-10 the same check fails. */
static int no_band_at_end(const char *dir, double e0, double e1)
{
    char args[1024], log[16384], out[300];
    snprintf(out, sizeof out, "%s/end-%g.h5", dir, e1);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=curve --set swim.permeability=false "
             "--set curve.start=%g --set curve.end=%g --set curve.steps=2", out, e0, e1);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    snprintf(args, sizeof args, "export %s curve", out);
    ck_assert_int_eq(sd_test_run(args, log, sizeof log), 0);
    /* the rows: p alpha_c_f alpha_c3_f band_width ... direction (column 18) */
    double d0 = NAN, d1 = NAN, b1 = NAN;
    int row = 0;
    for (char *ln = strtok(log, "\n"); ln; ln = strtok(NULL, "\n")) {
        if (ln[0] == '#') continue;
        double v[18];
        char *q = ln;
        for (int c = 0; c < 18; c++) v[c] = strtod(q, &q);
        if (row == 0) d0 = v[17];
        d1 = v[17]; b1 = v[3];
        row++;
    }
    printf("MEASURED: curve in epsilon %g -> %g: direction %.3g at the start, %.3g at the end; band at the end %.3g\n", e0, e1, d0, d1, b1);
    ck_assert_int_eq(row, 3);
    return fabs(d1) < 1e-12 * fabs(d0) && fabs(b1) < 1e-8;
}

START_TEST(test_curve_epsilon_zero)
{
    char dir[256];
    sd_test_mkdtemp(dir, sizeof dir, "sd_curvezero");
    ck_assert(no_band_at_end(dir, 1e-9, 0.0));
    ck_assert(!no_band_at_end(dir, 1e-9, 5e-10));
    sd_test_rmtree(dir);
}
END_TEST

Suite *suite_curve(void)
{
    Suite *s = suite_create("curve");
    TCase *tc = tcase_create("curve");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, test_curve_flat_dg);
    tcase_add_test(tc, test_curve_fold_derivs);
    tcase_add_test(tc, test_curve_agrees_one_param);
    tcase_add_test(tc, test_curve_direction_limit);
    tcase_add_test(tc, test_curve_epsilon_zero);
    tcase_add_test(tc, test_curve_bad_input);
    suite_add_tcase(s, tc);
    return s;
}
