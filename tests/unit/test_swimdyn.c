/* swimdyn: the dynamic protocol of the swimming disk (swim.integrator = "dynamic").
 *
 * The bias term's gradient against finite differences; the sparsity the BDF's Jacobian -P H relies on
 * (a Hessian entry vanishes between vertices more than two edges apart); and three laws of the whole cycle as dynamics on fig 10's disk
 * at its draft size (n_B = 24): the slow limit (a long period with a small bias snaps at the static
 * snap point and swims as the continuation released at alpha_c,f), the delay past alpha_c,f
 * growing with the rate as a power 0.4..0.6 (linear slow passage: 1/2 up to a logarithm), and the
 * net of the non-hysteretic disk (eps = 0) vanishing as the period grows. Every check prints what it
 * measured. */
#include "tests.h"
#include "energy.h"
#include "mesh.h"
#include "stability.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the energy's bias term: E_b = -bias . x, its gradient -bias, against central differences of E */
START_TEST(test_bias_gradient)
{
    sd_mesh *m;
    char err[256];
    ck_assert_int_eq(sd_mesh_disk(&m, 12, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
    ck_assert_ptr_nonnull(md);
    ck_assert_int_eq(sd_model_frame(md, 0, 1, 4e-7, 0.01, 0.2, 0), 0);
    const int n3 = 3 * m->nv;
    double *x = malloc(sizeof(double) * n3), *g = malloc(sizeof(double) * n3), *g0 = malloc(sizeof(double) * n3), *b = calloc(n3, sizeof(double));
    for (int k = 0; k < n3; k++) x[k] = m->x0[k] + (k % 3 == 2 ? 1e-3 * sin(3.0 * k) : 1e-3 * cos(5.0 * k));
    for (int k = 0; k < n3; k++) if (!md->fixed[k]) b[k] = 1e-6 * cos(0.7 * k);
    const double E0 = sd_model_energy(md, x, g0, NULL);
    md->bias = b;
    const double E1 = sd_model_energy(md, x, g, NULL);
    double dot = 0, worst = 0;
    for (int k = 0; k < n3; k++) dot += b[k] * x[k];
    for (int k = 0; k < n3; k++) {
        const double h = 1e-6, xk = x[k];
        x[k] = xk + h; const double ep = sd_model_energy(md, x, NULL, NULL);
        x[k] = xk - h; const double em = sd_model_energy(md, x, NULL, NULL);
        x[k] = xk;
        worst = fmax(worst, fabs((ep - em) / (2 * h) - g[k]) / (fabs(g[k]) + 1e-8));
        ck_assert(fabs(g[k] - (g0[k] - b[k])) < 1e-18);
    }
    printf("MEASURED: bias term: E - E(no bias) = %.6e (-bias.x = %.6e); worst gradient error against central differences %.1e (relative, floor 1e-8)\n",
           E1 - E0, -dot, worst);
    ck_assert(fabs((E1 - E0) + dot) < 1e-15);
    ck_assert(worst < 1e-5);
    md->bias = NULL;
    free(x); free(g); free(g0); free(b);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* the BDF Jacobian -P H sums, for each column, only the columns of P of the vertices within two edges
 * (swim.c, coupling_pattern): every nonzero Hessian entry of a generic (curved, swollen) framed disk
 * must lie within that pattern */
START_TEST(test_hessian_pattern)
{
    sd_mesh *m;
    char err[256];
    ck_assert_int_eq(sd_mesh_disk(&m, 32, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
    ck_assert_ptr_nonnull(md);
    ck_assert_int_eq(sd_model_frame(md, 0, 1, 4e-7, 0.01, 0.2, 0), 0);
    md->swell = SD_SWELL_HOMOGENEOUS;
    sd_model_set_alpha(md, 1.02);
    const int nv = m->nv, n3 = 3 * nv;
    double *x = malloc(sizeof(double) * n3);
    for (int i = 0; i < nv; i++) {
        const double *p0 = m->x0 + 3 * i, r2 = p0[0] * p0[0] + p0[1] * p0[1];
        x[3 * i] = p0[0] * (1 + 0.01 * sin(4.0 * i)); x[3 * i + 1] = p0[1] * (1 + 0.01 * cos(3.0 * i));
        x[3 * i + 2] = md->fixed[3 * i + 2] ? 0.0 : 0.2 * (1 - r2) + 0.01 * sin(7.0 * i);
    }
    sd_hess *h = sd_hess_create(m);
    ck_assert_ptr_nonnull(h);
    ck_assert_int_eq(sd_hess_compute(h, md, x, 0.0), 0);
    int *near = calloc((size_t)nv * nv, sizeof(int)), vid[SD_STAR_MAX], vs[SD_STAR_MAX];
    for (int a = 0; a < nv; a++) {
        int na = sd_star_vertices(m, a, vid, SD_STAR_MAX);
        ck_assert(na > 0);
        for (int q = 0; q < na; q++) {
            int ns = sd_star_vertices(m, vid[q], vs, SD_STAR_MAX);
            for (int r = 0; r < ns; r++) near[(size_t)a * nv + vs[r]] = 1;
        }
    }
    long nonzero = 0, outside = 0, inside = 0;
    for (int i = 0; i < n3; i++)
        for (int j = 0; j < n3; j++) {
            if (md->fixed[i] || md->fixed[j]) continue;
            const int in = near[(size_t)(i / 3) * nv + j / 3];
            inside += in;
            if (sd_hess_get(h, i, j) != 0.0) { nonzero++; if (!in) outside++; }
        }
    printf("MEASURED: Hessian of a curved swollen framed disk (n_B = 32, %d vertices): %ld nonzero free entries, %ld outside the two-edge pattern "
           "(%ld entries in it, %.1f %% of the dense matrix)\n", nv, nonzero, outside, inside, 100.0 * inside / ((double)n3 * n3));
    ck_assert(nonzero > 0);
    ck_assert_int_eq(outside, 0);
    free(near); free(x);
    sd_hess_free(h);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* one dynamic run of fig 10's draft disk (one thread); returns the named result */
static double dyn_run(const char *dir, const char *tag, const char *sets, const char *name)
{
    char args[1024], log[8192], out[512];
    snprintf(out, sizeof out, "%s/%s.h5", dir, tag);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.integrator=dynamic "
             "--set swim.permeability=false --set swim.snap_frame_dt=0 --set swim.snap_tol=1e-12 --set swim.cycles=4 %s", out, sets);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 0, "snapdisk %s failed: %s", args, log);
    return sd_test_result(out, name);
}

/* the slow limit: at T = 1e10 eta R/k_out with bias 1e-10 R the snap comes at the biased branch's end
 * (alpha - 1 to 1 %) and the net per cycle is the continuation's, released at alpha_c,f (to 3 %).
 * Integrated at snap_tol 1e-13: the net of so slow a cycle is a small difference of long paths, and
 * at 1e-12 its integration error is 1-2 % (docs/continuation.md), which is not what is tested here */
START_TEST(test_dynamic_slow_limit)
{
    char dir[256], args[1024], log[8192], out[512];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimdyn");
    snprintf(out, sizeof out, "%s/cont.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.permeability=false --set swim.cycles=1", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    const double ncont = sd_test_result(out, "dz_com_per_cycle"), acf = sd_test_result(out, "alpha_c_f");
    const double au = dyn_run(dir, "slow", "--set swim.T_sw=1e10 --set swim.bias=1e-10 --set swim.snap_tol=1e-13", "alpha_snap_up");
    char f[600];
    snprintf(f, sizeof f, "%s/slow.h5", dir);
    /* (the static snap point: the biased branch's end, or alpha_c,f where the bias force is below what
     * Newton resolves, as it is for 1e-10 R, and the end is not computed) */
    const double net = sd_test_result(f, "dz_com_per_cycle"), acf_d = sd_test_result(f, "alpha_c_f"), aend_r = sd_test_result(f, "alpha_end_bias");
    const double aend = isfinite(aend_r) ? aend_r : acf_d;
    const double cyc = sd_test_result(f, "cycles_to_periodic");
    printf("MEASURED: slow limit (T = 1e10, bias 1e-10 R, snap_tol 1e-13): alpha_snap_up %.8f, static snap point %.8f, alpha_c,f %.8f (continuation %.8f); "
           "(alpha_snap_up - 1)/(alpha_end - 1) - 1 = %.2e (tolerance 1e-2); net %.6e R against the continuation's %.6e R (%.2f %%, tolerance 3 %%); periodic after %g cycle(s)\n",
           au, aend, acf_d, acf, (au - 1) / (aend - 1) - 1, net, ncont, 100 * fabs(net / ncont - 1), cyc);
    ck_assert(fabs(acf_d - acf) < 1e-9);
    ck_assert(aend <= acf + 1e-12 && acf - aend < 1e-5);
    ck_assert(au >= aend && fabs((au - 1) / (aend - 1) - 1) < 1e-2);
    ck_assert(fabs(net / ncont - 1) < 0.03);
    sd_test_rmtree(dir);
}
END_TEST

/* the delay past alpha_c,f against the rate, bias 1e-10 R, periods 1e6, 1e7, 1e8: a power between 0.4 and 0.6 */
START_TEST(test_dynamic_delay_exponent)
{
    char dir[256];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimdyn_delay");
    const double T[3] = {1e6, 1e7, 1e8};
    double dl[3], sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 0; k < 3; k++) {
        char sets[128], tag[16];
        snprintf(sets, sizeof sets, "--set swim.T_sw=%g --set swim.bias=1e-10", T[k]);
        snprintf(tag, sizeof tag, "d%d", k);
        dl[k] = dyn_run(dir, tag, sets, "delay_up");
        ck_assert(dl[k] > 0);
        const double lx = log(1.0 / T[k]), ly = log(dl[k]);
        sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
    }
    const double e = (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
    printf("MEASURED: delay alpha_snap_up - alpha_c,f at T = 1e6, 1e7, 1e8 (bias 1e-10 R): %.4e %.4e %.4e; exponent in the rate %.3f "
           "(local %.3f, %.3f; expected 0.4..0.6: 1/2 with a logarithmic correction)\n", dl[0], dl[1], dl[2], e, log10(dl[0] / dl[1]), log10(dl[1] / dl[2]));
    ck_assert(e > 0.4 && e < 0.6);
    sd_test_rmtree(dir);
}
END_TEST

/* eps = 0 (no hysteresis): the net per cycle, from the lag alone, falls as the period grows */
START_TEST(test_dynamic_eps0_vanishes)
{
    char dir[256];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimdyn_eps0");
    const double T[3] = {1e5, 1e6, 1e7};
    double n[3];
    for (int k = 0; k < 3; k++) {
        char sets[128], tag[16];
        snprintf(sets, sizeof sets, "--set swim.T_sw=%g --set frame.epsilon=0", T[k]);
        snprintf(tag, sizeof tag, "e%d", k);
        n[k] = fabs(dyn_run(dir, tag, sets, "dz_com_per_cycle"));
    }
    const double order = log10(n[0] / n[2]) / 2;
    printf("MEASURED: eps = 0, |net per cycle| at T = 1e5, 1e6, 1e7: %.3e %.3e %.3e R; order in 1/T %.2f (must fall at every step, by 10x or more over the two decades)\n",
           n[0], n[1], n[2], order);
    ck_assert(n[1] < n[0] && n[2] < n[1]);
    ck_assert(n[2] < 0.1 * n[0]);
    sd_test_rmtree(dir);
}
END_TEST

/* The held step control (swim.bdf_hold): fig 10's draft disk under the dynamic protocol at T = 1e5,
 * tolerance 1e-12 R, with the step grown whenever it may (hold 1, GSL's standard control) and only by
 * 1.5 or 3 at a time: the step changes (each a new factorisation of the iteration matrix) fall, and
 * every run stays as close to the integration at a tolerance ten times tighter (hold 1) as the
 * tolerance allows: the snap up to 2e-6 in alpha, the snap down (located between rows, so to the
 * rows' spacing) to 1e-5, the net per cycle to 1e-4 relative. */
START_TEST(test_bdf_hold)
{
    char dir[256], f[600];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimdyn_hold");
    const double hold[4] = {1, 1.5, 3, 1}, tol[4] = {1e-12, 1e-12, 1e-12, 1e-13};
    double net[4], au[4], ad[4], ch[4], st[4];
    for (int k = 0; k < 4; k++) {
        char sets[200], tag[16];
        snprintf(sets, sizeof sets, "--set swim.T_sw=1e5 --set swim.steps=50 --set swim.bdf_hold=%g --set swim.snap_tol=%g", hold[k], tol[k]);
        snprintf(tag, sizeof tag, "h%d", k);
        net[k] = dyn_run(dir, tag, sets, "dz_com_per_cycle");
        snprintf(f, sizeof f, "%s/%s.h5", dir, tag);
        au[k] = sd_test_result(f, "alpha_snap_up");
        ad[k] = sd_test_result(f, "alpha_snap_down");
        ch[k] = sd_test_result(f, "bdf_step_changes");
        st[k] = sd_test_result(f, "bdf_steps");
    }
    for (int k = 0; k < 4; k++)
        printf("MEASURED: dynamic protocol T = 1e5, snap_tol %g, swim.bdf_hold = %g: %g steps, %g step changes, alpha_snap_up %.9f, alpha_snap_down %.9f, "
               "net %.9e R (against tolerance 1e-13: %.1e, %.1e, %.1e relative)\n",
               tol[k], hold[k], st[k], ch[k], au[k], ad[k], net[k], au[k] - au[3], ad[k] - ad[3], net[k] / net[3] - 1);
    for (int k = 0; k < 3; k++) {
        if (k) ck_assert(ch[k] < ch[k - 1]);
        ck_assert(fabs(au[k] - au[3]) < 2e-6 && fabs(ad[k] - ad[3]) < 1e-5);
        ck_assert(fabs(net[k] / net[3] - 1) < 1e-4);
    }
    ck_assert(ch[2] < 0.25 * ch[0]);
    sd_test_rmtree(dir);
}
END_TEST

/* The first cycle's per-vertex fields are stored row by row like every protocol's: the attraction
 * energy of each row is nonzero only at the vertices inside the attraction's radius R_c, and the
 * strain of the flat start is zero to the relaxation's precision. */
START_TEST(test_dynamic_shape_fields)
{
    char dir[256], args[1024], log[8192], out[300];
    sd_test_mkdtemp(dir, sizeof dir, "sd_dyn_fields");
    snprintf(out, sizeof out, "%s/d.h5", dir);
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o %s --quality draft --threads 1 --quiet --set swim.permeability=false "
             "--set swim.integrator=dynamic --set swim.T_sw=1e5 --set swim.cycles=1 --set swim.steps=20 --set swim.periodic=false", out);
    ck_assert_msg(sd_test_run(args, log, sizeof log) == 0, "%s", log);
    hid_t f = H5Fopen(out, H5F_ACC_RDONLY, H5P_DEFAULT);
    ck_assert(f >= 0);
    hid_t dx = H5Dopen2(f, "/mesh/x0", H5P_DEFAULT), de = H5Dopen2(f, "/shapes_cycle1/attraction_energy", H5P_DEFAULT);
    ck_assert(dx >= 0 && de >= 0);
    hsize_t d[2];
    hid_t sp = H5Dget_space(de);
    H5Sget_simple_extent_dims(sp, d, NULL);
    H5Sclose(sp);
    const int rows = (int)d[0], nv = (int)d[1];
    double *x0 = malloc(sizeof(double) * 3 * nv), *ea = malloc(sizeof(double) * rows * nv);
    ck_assert(H5Dread(dx, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x0) >= 0 && H5Dread(de, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ea) >= 0);
    double Rc = NAN;
    hid_t at = H5Aopen(f, "frame.R_c", H5P_DEFAULT);
    ck_assert(at >= 0 && H5Aread(at, H5T_NATIVE_DOUBLE, &Rc) >= 0);
    H5Aclose(at);
    int outside = 0, inside = 0;
    for (int r = 0; r < rows; r++)
        for (int i = 0; i < nv; i++) {
            const double rr = hypot(x0[3 * i], x0[3 * i + 1]);
            if (ea[(size_t)r * nv + i] != 0) { if (rr > Rc) outside++; else inside++; }
        }
    printf("MEASURED: dynamic protocol, shapes_cycle1/attraction_energy: %d rows x %d vertices; nonzero inside R_c = %g: %d, outside: %d\n", rows, nv, Rc, inside, outside);
    ck_assert_int_eq(outside, 0);
    ck_assert_int_gt(inside, 0);
    free(x0); free(ea);
    H5Dclose(dx); H5Dclose(de); H5Fclose(f);
    sd_test_rmtree(dir);
}
END_TEST

/* The stroke from rest at the fast end: one cycle (swim.rest = 2000, long enough to return to the rest
 * state) at period T with bias b; returns phase_snap_up_cycle1, alpha there in *au, the largest height in *dz */
static double rest_phase(const char *dir, int k, double T, double b, double *au, double *dz)
{
    char sets[256], tag[32], f[600];
    snprintf(sets, sizeof sets, "--set swim.T_sw=%.9g --set swim.bias=%g --set swim.rest=2000 --set swim.cycles=1 --set swim.steps=50", T, b);
    snprintf(tag, sizeof tag, "rest%d", k);
    const double ph = dyn_run(dir, tag, sets, "phase_snap_up_cycle1");
    snprintf(f, sizeof f, "%s/%s.h5", dir, tag);
    *au = sd_test_result(f, "alpha_snap_up_cycle1");
    *dz = sd_test_result(f, "dz_max");
    ck_assert(sd_test_result(f, "rest_return_error") < 1e-7);
    return ph;
}

/* T* from rest by bisection in log T on the snap's phase (1/2: alpha_max) between 40 and 160, to 2 % */
static double star_rest(const char *dir, double b, int *k)
{
    double ta = 40, tb = 160, au, dz;
    ck_assert(!(rest_phase(dir, (*k)++, ta, b, &au, &dz) < 0.5) || dz < 0.04);
    ck_assert(rest_phase(dir, (*k)++, tb, b, &au, &dz) < 0.5);
    while (tb / ta > 1.02) {
        const double tm = sqrt(ta * tb), ph = rest_phase(dir, (*k)++, tm, b, &au, &dz);
        if (isnan(ph) || ph >= 0.5) ta = tm; else tb = tm;
    }
    return sqrt(ta * tb);
}

/* the stated band of period_star_rest against a tenfold change of the bias (docs/continuation.md) */
#define STAR_BIAS_BAND 0.25

/* the fast end from rest: at period_star_rest the first cycle snaps up within 1e-2 of alpha_max, and a
 * tenfold bias moves period_star_rest by less than its stated band */
START_TEST(test_dynamic_star_rest)
{
    char dir[256];
    sd_test_mkdtemp(dir, sizeof dir, "sd_swimdyn_star");
    int k = 0;
    const double t6 = star_rest(dir, 1e-6, &k), t5 = star_rest(dir, 1e-5, &k);
    double au, dz;
    const double ph = rest_phase(dir, k++, t6, 1e-6, &au, &dz);
    printf("MEASURED: period_star_rest (draft, ramp, rest 2000) %.4g at bias 1e-6 R, %.4g at 1e-5 R (%.1f %%, band %.0f %%); "
           "at %.4g the first cycle snaps up at alpha %.5f (phase %.4f; alpha_max 1.1), largest height %.3g R (%d runs)\n",
           t6, t5, 100 * (t5 / t6 - 1), 100 * STAR_BIAS_BAND, t6, au, ph, dz, k);
    ck_assert(fabs(au - 1.1) < 1e-2);
    ck_assert(fabs(t5 / t6 - 1) < STAR_BIAS_BAND);
    sd_test_rmtree(dir);
}
END_TEST

Suite *suite_swimdyn(void)
{
    Suite *s = suite_create("swimdyn");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, test_bias_gradient);
    tcase_add_test(tc, test_hessian_pattern);
    tcase_add_test(tc, test_dynamic_shape_fields);
    suite_add_tcase(s, tc);
    TCase *tl = tcase_create("laws");
    tcase_set_timeout(tl, 900);
    tcase_add_test(tl, test_dynamic_slow_limit);
    tcase_add_test(tl, test_dynamic_delay_exponent);
    tcase_add_test(tl, test_dynamic_eps0_vanishes);
    tcase_add_test(tl, test_bdf_hold);
    tcase_add_test(tl, test_dynamic_star_rest);
    suite_add_tcase(s, tl);
    return s;
}
