/* frame: the attraction potential, its guard against the singularity, and the framed disk's
 * linear-stability thresholds against plate theory (pinned and clamped rim, whole-area
 * attraction), plus a small fig-8 sweep through the command. */
#include "tests.h"
#include "relax.h"
#include "flat.h"
#include "tasks.h"

#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <gsl/gsl_rng.h>

START_TEST(test_lj_potential)
{
    const double eps = 2.385e-6, sig = 0.0137;
    double dv, d2v;
    double v = sd_lj(0.0, eps, sig, &dv, &d2v);
    ck_assert_double_eq_tol(v, -eps, 1e-15 * eps);
    ck_assert_double_eq_tol(dv, 0.0, 1e-12 * eps / sig);
    double vpp = 36.0 * pow(2.0, 2.0 / 3.0) * eps / (sig * sig); /* the paper's v''(0) */
    double h = 1e-5 * sig, fd = (sd_lj(h, eps, sig, NULL, NULL) - 2 * v + sd_lj(-h, eps, sig, NULL, NULL)) / (h * h);
    printf("MEASURED: v_pot''(0): analytic %.6e, paper 36 2^(2/3) eps/sigma^2 = %.6e, central difference %.6e\n", d2v, vpp, fd);
    ck_assert_double_eq_tol(d2v, vpp, 1e-12 * vpp);
    ck_assert_double_eq_tol(fd, vpp, 1e-5 * vpp);
    /* attractive above the plane, a wall below, and never NaN: the singular point and beyond give +inf */
    ck_assert(sd_lj(0.5 * sig, eps, sig, &dv, NULL) > -eps && dv > 0);
    ck_assert(sd_lj(-0.3 * sig, eps, sig, &dv, NULL) > 0 && dv < 0);
    const double zs[4] = {-pow(2.0, 1.0 / 6.0) * sig, -0.7 * sig, -5.0 * sig, -INFINITY};
    for (int k = 0; k < 4; k++) {
        double e = sd_lj(zs[k], eps, sig, &dv, &d2v);
        ck_assert_msg(isinf(e) && e > 0 && !isnan(dv) && !isnan(d2v), "z=%g: v=%g", zs[k], e);
    }
}
END_TEST

START_TEST(test_attract_gradient)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 14, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 1.0, 600.0, 0);
    ck_assert_int_eq(sd_model_frame(md, 0, 1, 3.1e-3, 0.3, 0.62, 0), 0);
    const int n = 3 * m->nv;
    double *x = malloc(sizeof(double) * n), *g = calloc(n, sizeof(double));
    for (int i = 0; i < m->nv; i++) {
        x[3 * i] = m->x0[3 * i]; x[3 * i + 1] = m->x0[3 * i + 1];
        x[3 * i + 2] = 0.04 * sin(2.3 * i) + 0.02;
    }
    sd_term_energy(md, SD_TERM_ATTRACT, x, g);
    double emax = 0, gmax = 0, h = 1e-6;
    for (int i = 0; i < n; i++) {
        double s = x[i];
        x[i] = s + h; double ep = sd_term_energy(md, SD_TERM_ATTRACT, x, NULL);
        x[i] = s - h; double em = sd_term_energy(md, SD_TERM_ATTRACT, x, NULL);
        x[i] = s;
        emax = fmax(emax, fabs((ep - em) / (2 * h) - g[i]));
        gmax = fmax(gmax, fabs(g[i]));
    }
    printf("MEASURED: gradient of attract vs central differences: max rel error %.2e\n", emax / gmax);
    ck_assert(gmax > 0 && emax / gmax < 1e-7);
    free(x); free(g);
    sd_model_free(md);
    sd_mesh_free(m);
    /* the attracted area sum_i w_i (vertices with r < R_c) approaches pi R_c^2 as the mesh is refined */
    const int nbs[3] = {40, 120, 240};
    double ratio[3];
    for (int k = 0; k < 3; k++) {
        ck_assert_int_eq(sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err), 0);
        md = sd_model_create(m, 1.0, 600.0, 0);
        ck_assert_int_eq(sd_model_frame(md, 0, 1, 7.3e-7, 0.01, 0.2, 0), 0);
        double A = 0;
        for (int i = 0; i < m->nv; i++) A += md->w_att[i];
        ratio[k] = A / (M_PI * 0.04);
        sd_model_free(md);
        sd_mesh_free(m);
    }
    printf("MEASURED: attracted area / (pi R_c^2), R_c = 0.2: n_B=40 %.3f, 120 %.3f, 240 %.3f\n", ratio[0], ratio[1], ratio[2]);
    ck_assert_double_eq_tol(ratio[2], 1.0, 0.15);
}
END_TEST

static double framed_alpha_c(int nB, int hold_slope, double gamma, double eps, double R_c)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, nB, 0.5, err, sizeof err), 0);
    sd_params p;
    sd_params_defaults(&p);
    p.swell_mode = 1;
    p.framed = 1;
    p.frame_slope = hold_slope;
    p.attraction = eps > 0;
    p.lj_epsilon = eps;
    p.lj_sigma = 0.01;
    p.R_c = R_c;
    p.grad_tol = 1e-10;
    p.crit_tol = 1e-8;
    double ac;
    int nfe;
    ck_assert_msg(sd_critical_alpha(m, &p, 1.0, gamma, 0, 1.2, &ac, &nfe, err, sizeof err) == 0, "%s", err);
    sd_mesh_free(m);
    return ac - 1.0;
}

/* root of x J0(x) = (1 - nu) J1(x): the simply supported circular plate under uniform compression */
static double pinned_root(double nu)
{
    double a = 1.5, b = 3.0;
    for (int i = 0; i < 80; i++) {
        double c = 0.5 * (a + b);
        double fa = a * gsl_sf_bessel_J0(a) - (1 - nu) * gsl_sf_bessel_J1(a), fc = c * gsl_sf_bessel_J0(c) - (1 - nu) * gsl_sf_bessel_J1(c);
        if ((fa > 0) == (fc > 0)) a = c; else b = c;
    }
    return 0.5 * (a + b);
}

START_TEST(test_plate_thresholds)
{
    /* no attraction: uniform swelling of a framed plate. Plane stress with no lateral expansion
     * gives the pre-stress sigma_0 = Y_2D (alpha - 1)/(1 - nu); the paper writes Y_2D (alpha - 1).
     * Pinned rim: sigma_0 R^2/kappa = x^2, x J0(x) = (1-nu) J1(x); clamped: x = j_1,1 = 3.8317.
     * The clamped mesh holds the first ring too, so its plate radius is 1 - (ring spacing). */
    const double nu = 1.0 / 3.0, gamma = 1066.0;
    const double xp = pinned_root(nu), xc = gsl_sf_bessel_zero_J1(1);
    double ap = framed_alpha_c(80, 0, gamma, 0, 0.2), ac = framed_alpha_c(80, 1, gamma, 0, 0.2);
    double Reff = 1.0 - (2 * M_PI / 80) * sqrt(3.0) / 2.0;
    double tp = xp * xp * (1 - nu) / gamma, tc = xc * xc * (1 - nu) / gamma / (Reff * Reff);
    printf("MEASURED: framed plate, gamma=1066, n_B=80: pinned alpha_c-1 = %.6f (theory %.6f, ratio %.3f; as printed without"
           " 1/(1-nu): ratio %.3f); clamped %.6f (theory %.6f with R_eff=%.3f, ratio %.3f)\n",
           ap, tp, ap / tp, ap / (xp * xp / gamma), ac, tc, Reff, ac / tc);
    /* tolerance: the ring mesh's bulk modulus is 6 % below the hexagonal lattice's at n_B = 80
     * (test_mesh_moduli), and the discretisation error is first order (~3 % here) */
    ck_assert_double_eq_tol(ap / tp, 1.0, 0.12);
    ck_assert_double_eq_tol(ac / tc, 1.0, 0.12);
    ck_assert(fabs(ap / (xp * xp / gamma) - 1.0) > 0.2); /* the printed pre-stress does not reproduce the model */
}
END_TEST

START_TEST(test_whole_area_attraction)
{
    /* attraction over the whole disk (A_c = A): short-wavelength instability at
     * sigma_0 = 2 sqrt(kappa v''(0)), q0 = (v''/kappa)^(1/4). Parameters with q0 R ~ 10 so the
     * infinite-plate result applies. */
    const double gamma = 1e4, eps = 2.0e-6, sig = 0.01, nu = 1.0 / 3.0;
    const double kappa = sd_kappa_from_gamma(1.0, gamma), Y = 2.0 / sqrt(3.0);
    const double vpp = 36.0 * pow(2.0, 2.0 / 3.0) * eps / (sig * sig);
    const double printed = 2.0 * sqrt(kappa * vpp) / Y, corrected = printed * (1 - nu);
    double a = framed_alpha_c(80, 0, gamma, eps, 1.0);
    printf("MEASURED: whole-area attraction, q0 R = %.2f, n_B=80: alpha_c,f - 1 = %.6f; formula as printed %.6f (ratio %.3f),"
           " with sigma_0 = Y(alpha-1)/(1-nu) %.6f (ratio %.3f)\n", pow(vpp / kappa, 0.25), a, printed, a / printed, corrected,
           a / corrected);
    ck_assert_double_eq_tol(a / corrected, 1.0, 0.1);
    ck_assert(a / printed < 0.8);
}
END_TEST

START_TEST(test_mesh_moduli)
{
    /* the spring network's 2D bulk modulus against the hexagonal lattice's sqrt(3)/2 k, from the
     * stretching energy of the flat framed disk at homogeneous swelling (E_s = 2 B eps^2 pi R^2) */
    const int nbs[3] = {40, 80, 120};
    double ratio[3];
    for (int k = 0; k < 3; k++) {
        char err[256];
        sd_mesh *m;
        ck_assert_int_eq(sd_mesh_disk(&m, nbs[k], 0.5, err, sizeof err), 0);
        sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
        ck_assert_int_eq(sd_model_frame(md, 0, 0, 0, 0.01, 0.2, 0), 0);
        md->swell = SD_SWELL_HOMOGENEOUS;
        double *x = malloc(sizeof(double) * 3 * m->nv), lam;
        memcpy(x, m->x0, sizeof(double) * 3 * m->nv);
        const double alpha = 1.0007;
        ck_assert_int_eq(sd_flat_lambda(md, alpha, x, 1e-11, 100000, &lam, err, sizeof err), 0);
        double parts[SD_NTERMS];
        sd_model_energy(md, x, NULL, parts);
        double e = (alpha - 1) / alpha;
        ratio[k] = parts[SD_TERM_STRETCH] / (2 * M_PI * e * e) / (sqrt(3.0) / 2.0);
        free(x);
        sd_model_free(md);
        sd_mesh_free(m);
    }
    printf("MEASURED: bulk modulus of the spring mesh / hexagonal-lattice value: n_B=40 %.4f, 80 %.4f, 120 %.4f\n", ratio[0], ratio[1],
           ratio[2]);
    for (int k = 0; k < 3; k++) ck_assert_double_eq_tol(ratio[k], 1.0, 0.1);
}
END_TEST


START_TEST(test_framed_sweep)
{
    char dir[] = "/tmp/sd_test_frame_XXXXXX", cmd[1200], out[200];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(out, sizeof out, "%s/f.h5", dir);
    snprintf(cmd, sizeof cmd, "%s run tests/scenes/framed_small.cfg -o '%s' --quiet", sd_test_bin(), out);
    ck_assert_int_eq(system(cmd), 0);
    double c = sd_test_result(out, "alpha_c_f"), c2 = sd_test_result(out, "alpha_c2_f"), c3 = sd_test_result(out, "alpha_c3_f");
    double gen = sd_test_result(out, "genuine_band_stable_fraction");
    printf("MEASURED: framed n_B=30: alpha_c3_f %.4f < alpha_c_f %.5f < alpha_c2_f %.4f; genuine band stable fraction %.2f\n", c3, c, c2, gen);
    /* genuine hysteresis: the disk flattens on the way down below the flat state's instability */
    ck_assert(c3 < c && c <= c2);
    ck_assert(gen >= 0.8);
    /* E_pot: -eps * area(A_c) while flat (w_i = A_i/3 sums to the polygon area of A_c), ~0 once lifted off */
    snprintf(cmd, sizeof cmd, "%s export '%s' sweep_e_up | awk '!/^#/ {if (!n++) f=$7; l=$7} END {print f, l}' > %s/e", sd_test_bin(), out, dir);
    ck_assert_int_eq(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s/e", dir);
    FILE *f = fopen(cmd, "r");
    double e0, e1;
    ck_assert_int_eq(fscanf(f, "%lf %lf", &e0, &e1), 2);
    fclose(f);
    double area = sd_test_result(out, "attraction_area"), expect = -7.3e-7 * area;
    printf("MEASURED: E_pot flat %.4e (-eps x attracted area %.4e = %.4e; pi R_c^2 = %.4f), dome %.2e\n", e0, area, expect,
           M_PI * 0.04, e1);
    ck_assert_double_eq_tol(e0 / expect, 1.0, 1e-3);
    ck_assert(fabs(e1) < 1e-3 * fabs(e0));
    /* genuine hysteresis at one alpha: the up-leg state is flat, the down-leg state domed, both stable */
    snprintf(cmd, sizeof cmd, "%s export '%s' sweep_e_up | awk '!/^#/ {print $1, $8, $9}' > %s/up; %s export '%s' sweep_e_down | awk '!/^#/ {print $1, $8, $9}' > %s/down",
             sd_test_bin(), out, dir, sd_test_bin(), out, dir);
    ck_assert_int_eq(system(cmd), 0);
    char pu[300], pd[300];
    snprintf(pu, sizeof pu, "%s/up", dir);
    snprintf(pd, sizeof pd, "%s/down", dir);
    FILE *fu = fopen(pu, "r"), *fd = fopen(pd, "r");
    double au[200], zu[200], lu[200], ad, zd, ld;
    int nu = 0, found = 0;
    while (nu < 200 && fscanf(fu, "%lf %lf %lf", &au[nu], &zu[nu], &lu[nu]) == 3) nu++;
    while (fscanf(fd, "%lf %lf %lf", &ad, &zd, &ld) == 3)
        for (int k = 0; k < nu; k++)
            if (fabs(au[k] - ad) < 1e-9 && zu[k] < 2e-3 && zd > 2e-3 && lu[k] > 0 && ld > 0) {
                if (!found) printf("MEASURED: at alpha = %.4f: flat (dz %.1e, lambda_min %.2e) and dome (dz %.3f, lambda_min %.2e), both stable\n",
                                   ad, zu[k], lu[k], zd, ld);
                found++;
            }
    fclose(fu); fclose(fd);
    ck_assert_msg(found > 0, "no alpha with a stable flat and a stable domed state");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd)) {}
}
END_TEST


START_TEST(test_frame_holds_and_guard)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 24, 0.5, err, sizeof err), 0);
    for (int hold = 0; hold < 2; hold++) {
        sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
        ck_assert_int_eq(sd_model_frame(md, hold, 1, 7.3e-7, 0.01, 0.2, 0), 0);
        md->swell = SD_SWELL_HOMOGENEOUS;
        sd_model_set_alpha(md, 1.0237);
        const int n = 3 * m->nv;
        double *x = malloc(sizeof(double) * n);
        memcpy(x, m->x0, sizeof(double) * n);
        gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(rng, 11);
        sd_kick(x, m->nv, 1e-3, rng, md->fixed);
        for (int i = 0; i < m->nv; i++)
            if (!md->fixed[3 * i] && hypot(m->x0[3 * i], m->x0[3 * i + 1]) > 0.25) x[3 * i + 2] += 0.02 * (1 - hypot(m->x0[3 * i], m->x0[3 * i + 1]));
        sd_relax_info info;
        sd_relax(md, x, md->fixed, 1e-9, 100000, &info);
        int moved = 0, held = 0;
        for (int k = 0; k < n; k++) if (md->fixed[k]) { held++; moved += x[k] != m->x0[k]; }
        ck_assert_msg(moved == 0, "%d held coordinates moved", moved);
        ck_assert(hold ? held > 3 * m->n_B : held == 3 * m->n_B);
        /* a vertex of A_c below the wall: the energy is +inf, never NaN, and relaxation reports an error */
        memcpy(x, m->x0, sizeof(double) * n);
        x[2] = -0.8 * 0.01; /* the centre vertex, r = 0 < R_c */
        double E = sd_model_energy(md, x, NULL, NULL);
        ck_assert_msg(isinf(E) && E > 0, "energy below the wall: %g", E);
        ck_assert_int_eq(sd_relax(md, x, md->fixed, 1e-9, 1000, &info), SD_ERROR);
        for (int k = 0; k < n; k++) ck_assert(!isnan(x[k]));
        gsl_rng_free(rng);
        free(x);
        sd_model_free(md);
    }
    sd_mesh_free(m);
}
END_TEST

START_TEST(test_attraction_sqrt_eps)
{
    /* alpha_c,f - 1 ~ sqrt(eps) for the whole-disk attraction: the exponent from eps = 1e-6 and 4e-6,
     * at n_B = 40 and 80; tolerance three times the change between the two meshes, at least 0.03 */
    const double gamma = 1e4, e1 = 1e-6, e2 = 4e-6;
    double ex[2], pre[2];
    const int nbs[2] = {40, 80};
    for (int k = 0; k < 2; k++) {
        double a1 = framed_alpha_c(nbs[k], 0, gamma, e1, 1.0), a2 = framed_alpha_c(nbs[k], 0, gamma, e2, 1.0);
        ex[k] = log(a2 / a1) / log(e2 / e1);
        const double kappa = sd_kappa_from_gamma(1.0, gamma), Y = 2.0 / sqrt(3.0);
        pre[k] = a2 / (2.0 * sqrt(kappa * 36.0 * pow(2.0, 2.0 / 3.0) * e2 / 1e-4) / Y);
    }
    double tol = fmax(0.03, 3 * fabs(ex[1] - ex[0]));
    printf("MEASURED: whole-disk attraction, pinned: exponent of alpha_c,f - 1 in eps: n_B=40 %.3f, 80 %.3f (theory 0.5, tolerance %.3f);"
           " prefactor / printed formula at eps=4e-6: %.3f, %.3f (plane stress predicts %.3f)\n", ex[0], ex[1], tol, pre[0], pre[1], 2.0 / 3.0);
    ck_assert_double_eq_tol(ex[1], 0.5, tol);
}
END_TEST

Suite *suite_frame(void)
{
    Suite *s = suite_create("frame");
    TCase *tc = tcase_create("frame");
    tcase_set_timeout(tc, 900);
    tcase_add_test(tc, test_lj_potential);
    tcase_add_test(tc, test_attract_gradient);
    tcase_add_test(tc, test_mesh_moduli);
    tcase_add_test(tc, test_plate_thresholds);
    tcase_add_test(tc, test_whole_area_attraction);
    tcase_add_test(tc, test_framed_sweep);
    tcase_add_test(tc, test_frame_holds_and_guard);
    tcase_add_test(tc, test_attraction_sqrt_eps);
    suite_add_tcase(s, tc);
    return s;
}
