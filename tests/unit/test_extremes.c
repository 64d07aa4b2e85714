/* extremes: numerical stability at the ends of every parameter range. Each case either
 * gives a physically sane result, checked against a limit or an invariant, or a clear error:
 *   gamma_FvK 50 and 1e5, k_in/k_out 0.01 and 100, alpha 0.7 and 1.3, n_B from the smallest mesh
 *   to 240, bead radius from 0.01 l0 to overlap, Euler time steps from tiny to beyond the explicit
 *   stability limit, no attraction (eps = 0), sigma far below the mesh spacing, a minimiser stopped
 *   before convergence; and the LAUNCH prefix of the Makefile with OMP_NUM_THREADS. */
#include "tests.h"
#include "relax.h"
#include "scene.h"
#include "stability.h"
#include "stokes.h"
#include "swim.h"
#include "flat.h"
#include "swim_shared.h"
#include "tasks.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);

static sd_mesh *mesh_or_fail(int n_B)
{
    char err[256];
    sd_mesh *m = NULL;
    ck_assert_msg(sd_mesh_disk(&m, n_B, 0.5, err, sizeof err) == 0, "n_B = %d: %s", n_B, err);
    return m;
}

/* largest |analytic - central difference| of the gradient over a few coordinates, relative to |grad|_inf */
static double grad_check(const sd_model *md, double *x, int stride)
{
    const int n = 3 * md->mesh->nv;
    double *g = malloc(sizeof(double) * n), gmax = 0, emax = 0, h = 1e-6;
    sd_model_energy(md, x, g, NULL);
    for (int i = 0; i < n; i++) gmax = fmax(gmax, fabs(g[i]));
    for (int i = 0; i < n; i += stride) {
        double s = x[i];
        x[i] = s + h; double ep = sd_model_energy(md, x, NULL, NULL);
        x[i] = s - h; double em = sd_model_energy(md, x, NULL, NULL);
        x[i] = s;
        emax = fmax(emax, fabs((ep - em) / (2 * h) - g[i]));
    }
    free(g);
    return emax / gmax;
}

/* The flat state's energy (in-plane relaxed, z = 0 held) and the relaxed kicked shape at alpha:
 * beyond the threshold the curved minimum must lie below the flat state, be a real minimum (no
 * negative non-rigid Hessian eigenvalue) and not be folded. */
static void buckled_below_flat(sd_model *md, double alpha, const char *what, int require_buckled)
{
    const sd_mesh *m = md->mesh;
    const int n = 3 * m->nv;
    double *x = malloc(sizeof(double) * n);
    int *zfix = calloc(n, sizeof(int));
    for (int i = 0; i < m->nv; i++) zfix[3 * i + 2] = 1;
    memcpy(x, m->x0, sizeof(double) * n);
    sd_model_set_alpha(md, alpha);
    sd_relax_info fi, bi;
    sd_relax(md, x, zfix, 1e-9, 200000, &fi);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    sd_kick(x, m->nv, 1e-3, rng, NULL);
    sd_relax(md, x, NULL, 1e-9, 200000, &bi);
    double dz = sd_shape_height(m, x), lmin = NAN, lnr = NAN;
    char err[256] = "";
    sd_hess *hs = sd_hess_create(m);
    int hr = sd_hess_compute(hs, md, x, 0.0) || sd_hess_lowest(hs, x, &lmin, &lnr, err, sizeof err);
    /* folds: neighbouring triangles whose normals point against each other */
    double cmin = 1;
    for (int e = 0; e < m->ne; e++) {
        int t0 = m->edge_tri[2 * e], t1 = m->edge_tri[2 * e + 1];
        if (t0 < 0 || t1 < 0) continue;
        double nr[2][3];
        for (int q = 0; q < 2; q++) {
            const int *v = m->tri + 3 * (q ? t1 : t0);
            double a[3], b[3];
            for (int c = 0; c < 3; c++) { a[c] = x[3 * v[1] + c] - x[3 * v[0] + c]; b[c] = x[3 * v[2] + c] - x[3 * v[0] + c]; }
            nr[q][0] = a[1] * b[2] - a[2] * b[1]; nr[q][1] = a[2] * b[0] - a[0] * b[2]; nr[q][2] = a[0] * b[1] - a[1] * b[0];
            double l = sqrt(nr[q][0] * nr[q][0] + nr[q][1] * nr[q][1] + nr[q][2] * nr[q][2]);
            for (int c = 0; c < 3; c++) nr[q][c] /= l;
        }
        cmin = fmin(cmin, nr[0][0] * nr[1][0] + nr[0][1] * nr[1][1] + nr[0][2] * nr[1][2]);
    }
    printf("MEASURED: %s, alpha = %g: flat E = %.6e (|grad| %.1e), relaxed E = %.6e (%s, |grad| %.1e, %d iterations), dz = %.4f R, "
           "lambda_nonrigid = %.3e, smallest cos between neighbouring normals %.3f\n",
           what, alpha, fi.E, fi.gnorm, bi.E, sd_relax_stop_name(&bi), bi.gnorm, bi.iter, dz, lnr, cmin);
    ck_assert_msg(isfinite(bi.E) && isfinite(dz), "%s: non-finite result", what);
    ck_assert_msg(bi.gnorm < 1e-6, "%s: not relaxed (|grad E| = %g)", what, bi.gnorm);
    if (!require_buckled) /* the flat state itself may be the minimum: then the kick must relax back to it */
        ck_assert_msg(bi.E <= fi.E * (1 + 1e-9) && (dz > 0.01 || dz < 1e-3), "%s: neither flat nor buckled (dz %g)", what, dz);
    else ck_assert_msg(bi.E < fi.E && dz > 0.01, "%s: the buckled state (E %g, dz %g) is not below the flat one (E %g)", what, bi.E, dz, fi.E);
    ck_assert_msg(hr == 0 && lnr > -1e-7 * fmax(1.0, fabs(lmin)), "%s: not a minimum (lambda_nonrigid %g, %s)", what, lnr, err);
    ck_assert_msg(cmin > 0.0, "%s: the relaxed surface folds over (cos %g)", what, cmin);
    sd_hess_free(hs);
    gsl_rng_free(rng);
    free(x); free(zfix);
}

/* gamma_FvK 50 and 1e5: the threshold against plate theory's 1/gamma scaling, and buckled shapes
 * that are real minima below the flat state */
START_TEST(test_gamma_extremes)
{
    sd_mesh *m = mesh_or_fail(40);
    sd_params p;
    sd_params_defaults(&p);
    p.n_B = 40;
    const double g[3] = {50, 600, 1e5};
    double ac[3];
    int rc50 = 0;
    for (int k = 0; k < 3; k++) {
        char err[512] = "";
        int nf;
        int rc = sd_critical_alpha(m, &p, 1.0, g[k], 0, 1.5, &ac[k], &nf, err, sizeof err);
        printf("MEASURED: alpha_c,e at gamma_FvK = %g (n_B = 40, k_in/k_out = 1): %s %.7f, (alpha_c,e - 1) gamma = %.3f (plate theory 3.83^2 = 14.67) %s\n",
               g[k], rc ? "refused" : "", rc ? NAN : ac[k], rc ? NAN : (ac[k] - 1) * g[k], err);
        if (k == 0 && rc) {
            /* gamma = 50: the threshold lies beyond the compression at which the flat spring lattice
             * collapses in its plane; that must be said, not turned into a number */
            ck_assert_msg(strstr(err, "unstable in its plane") != NULL, "gamma 50: unclear refusal '%s'", err);
            rc50 = 1;
            ac[0] = 1.3;
            continue;
        }
        ck_assert_msg(rc == 0, "gamma %g: %s", g[k], err);
    }
    ck_assert(ac[0] > ac[1] && ac[1] > ac[2] && ac[2] > 1.0);
    /* the linear regime: (alpha_c - 1) gamma constant between 600 and 1e5, and near plate theory */
    double s1 = (ac[1] - 1) * g[1], s2 = (ac[2] - 1) * g[2];
    ck_assert_msg(fabs(s2 / s1 - 1) < 0.05, "1/gamma scaling broken: %g vs %g", s1, s2);
    ck_assert_msg(fabs(s2 / 14.67 - 1) < 0.15, "gamma = 1e5 threshold %g off plate theory 14.67", s2);
    /* gamma = 50: geometric nonlinearity raises the threshold above the linear estimate, never below */
    if (!rc50) ck_assert_msg((ac[0] - 1) * g[0] > s1, "gamma = 50: (alpha_c - 1) gamma = %g below the linear value %g", (ac[0] - 1) * g[0], s1);
    sd_mesh_free(m);
    m = mesh_or_fail(24);
    for (int k = 0; k < 3; k += 2) {
        sd_model *md = sd_model_create(m, 1.0, g[k], 0);
        char what[64];
        snprintf(what, sizeof what, "gamma_FvK = %g, n_B = 24", g[k]);
        /* gamma = 50 refused above: on the coarser mesh at alpha = 1.3, past the linear estimate
         * 1 + 14.67/50, the lattice holds and the kicked disk must relax to a stable minimum */
        buckled_below_flat(md, k == 0 && rc50 ? 1.3 : 1.0 + 2.0 * (ac[k] - 1.0), what, !(k == 0 && rc50));
        sd_model_free(md);
    }
    sd_mesh_free(m);
}
END_TEST

/* alpha 0.7 and 1.3, far past both thresholds: a dome and a saddle, real minima, no folds */
START_TEST(test_alpha_extremes)
{
    sd_mesh *m = mesh_or_fail(24);
    sd_model *md = sd_model_create(m, 1.0, 600.0, 0);
    buckled_below_flat(md, 1.3, "alpha = 1.3 (dome), gamma 600, n_B 24", 1);
    buckled_below_flat(md, 0.7, "alpha = 0.7 (saddle), gamma 600, n_B 24", 1);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* k_in/k_out 0.01 and 100: homogeneous swelling is stress-free whatever the stiffness contrast (the
 * minimiser must find E = 0 and the disk scaled by alpha); the threshold is a genuine sign change of
 * the flat state's eigenvalue from a fresh start, or the flat state is refused with a message */
START_TEST(test_kratio_extremes)
{
    sd_mesh *m = mesh_or_fail(40);
    sd_params p;
    sd_params_defaults(&p);
    p.n_B = 40;
    const double kr[2] = {0.01, 100};
    const int n = 3 * m->nv;
    double *x = malloc(sizeof(double) * n);
    for (int k = 0; k < 2; k++) {
        sd_model *md = sd_model_create(m, kr[k], 600.0, 0);
        sd_model_swell(md, 1.05, SD_SWELL_HOMOGENEOUS);
        memcpy(x, m->x0, sizeof(double) * n);
        gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(rng, 5);
        sd_kick(x, m->nv, 1e-3, rng, NULL);
        gsl_rng_free(rng);
        sd_relax_info ri;
        sd_relax(md, x, NULL, 1e-10, 200000, &ri);
        double rr = 0;
        int nr = 0;
        for (int i = 0; i < m->nv; i++)
            if (m->boundary[i]) {
                double c[3] = {0, 0, 0};
                for (int j = 0; j < m->nv; j++) for (int q = 0; q < 3; q++) c[q] += x[3 * j + q] / m->nv;
                rr += sqrt(pow(x[3 * i] - c[0], 2) + pow(x[3 * i + 1] - c[1], 2) + pow(x[3 * i + 2] - c[2], 2));
                nr++;
            }
        rr /= nr;
        printf("MEASURED: k_in/k_out = %g, homogeneous alpha = 1.05: relaxed E = %.3e (%s, %d iterations), rim radius %.8f (exact 1.05)\n",
               kr[k], ri.E, sd_relax_stop_name(&ri), ri.iter, rr);
        ck_assert_msg(ri.E < 1e-12 && fabs(rr - 1.05) < 1e-6, "k ratio %g: stress-free state not found (E %g, r %g)", kr[k], ri.E, rr);
        sd_model_free(md);

        double ac = NAN;
        int nf;
        char err[512] = "";
        int rc = sd_critical_alpha(m, &p, kr[k], 600.0, 0, 1.5, &ac, &nf, err, sizeof err);
        printf("MEASURED: k_in/k_out = %g, gamma 600, n_B 40: %s%.7f %s\n", kr[k], rc ? "refused: " : "alpha_c,e = ", rc ? NAN : ac, err);
        if (rc) {
            ck_assert_msg(strstr(err, "alpha") != NULL && strlen(err) > 20, "unclear error: '%s'", err);
        } else {
            /* the root is a genuine sign change, from a fresh flat start on either side */
            sd_model *mc = sd_model_create(m, kr[k], 600.0, 0);
            double lam[2];
            for (int s = 0; s < 2; s++) {
                memcpy(x, m->x0, sizeof(double) * n);
                ck_assert_msg(sd_flat_lambda(mc, ac + (s ? 2e-3 : -2e-3), x, 1e-8, 200000, &lam[s], err, sizeof err) == 0, "%s", err);
            }
            printf("MEASURED: lambda_nonrigid at alpha_c,e -/+ 0.002: %.3e, %.3e\n", lam[0], lam[1]);
            ck_assert_msg(lam[0] > 0 && lam[1] < 0, "k ratio %g: alpha_c %g is not a sign change (%g, %g)", kr[k], ac, lam[0], lam[1]);
            sd_model_free(mc);
        }
    }
    /* k_in/k_out = 100 must give a threshold: the stiff inner disk is compressed by the annulus */
    double ac;
    int nf;
    char err[512] = "";
    ck_assert_msg(sd_critical_alpha(m, &p, 100.0, 600.0, 0, 1.5, &ac, &nf, err, sizeof err) == 0, "%s", err);
    free(x);
    sd_mesh_free(m);
}
END_TEST

/* n_B: the smallest mesh (6; 5 refused with a message) and 240 (mesh and one energy + gradient) */
START_TEST(test_nB_extremes)
{
    char err[256] = "";
    sd_mesh *m = NULL;
    ck_assert_int_ne(sd_mesh_disk(&m, 5, 0.5, err, sizeof err), 0);
    printf("MEASURED: n_B = 5 refused: %s\n", err);
    ck_assert(strstr(err, "n_B") != NULL);
    const int nbs[2] = {6, 240};
    for (int k = 0; k < 2; k++) {
        m = mesh_or_fail(nbs[k]);
        sd_model *md = sd_model_create(m, 0.24, 600.0, 0);
        const int n = 3 * m->nv;
        double *x = malloc(sizeof(double) * n), *g = malloc(sizeof(double) * n);
        memcpy(x, m->x0, sizeof(double) * n);
        double E0 = sd_model_energy(md, x, g, NULL), g0 = 0;
        for (int i = 0; i < n; i++) g0 = fmax(g0, fabs(g[i]));
        sd_model_set_alpha(md, 1.02);
        for (int i = 0; i < m->nv; i++) x[3 * i + 2] = 0.02 * (1 - x[3 * i] * x[3 * i] - x[3 * i + 1] * x[3 * i + 1]) + 1e-3 * sin(7.0 * i);
        double E1 = sd_model_energy(md, x, NULL, NULL), rel = grad_check(md, x, k ? 97 : 1);
        printf("MEASURED: n_B = %d: %d vertices, %d triangles, Euler characteristic %d, smallest angle %.1f deg, flat E = %.1e, "
               "|grad| = %.1e, curved E = %.4e, gradient vs central differences %.1e (relative)\n",
               nbs[k], m->nv, m->nt, sd_mesh_euler(m), sd_mesh_min_angle(m) * 180 / M_PI, E0, g0, E1, rel);
        ck_assert_int_eq(sd_mesh_euler(m), 1);
        ck_assert(sd_mesh_min_angle(m) > 25.0 * M_PI / 180);
        ck_assert(fabs(E0) < 1e-12 && g0 < 1e-10 && isfinite(E1) && E1 > 0 && rel < 1e-5);
        free(x); free(g);
        sd_model_free(md);
        sd_mesh_free(m);
    }
    /* the smallest mesh still has a threshold (or says why not) */
    m = mesh_or_fail(6);
    sd_params p;
    sd_params_defaults(&p);
    double ac;
    int nf;
    int rc = sd_critical_alpha(m, &p, 1.0, 600.0, 0, 1.5, &ac, &nf, err, sizeof err);
    printf("MEASURED: n_B = 6, gamma 600: %s %.6f %s\n", rc ? "refused:" : "alpha_c,e =", rc ? NAN : ac, rc ? err : "");
    ck_assert(rc ? strlen(err) > 10 : (ac > 1 && ac < 1.5));
    sd_mesh_free(m);
}
END_TEST

static int cholesky_ok(const sd_stokes *st, int nv, const double *x)
{
    int N = 3 * nv, info;
    double *M = malloc(sizeof(double) * N * N);
    sd_stokes_matrix(st, nv, x, M);
    dpotrf_("L", &N, M, &N, &info);
    free(M);
    return info == 0;
}

/* bead radius from 0.01 l0 to overlap: the mobility stays positive definite (RPY, regularised for
 * overlaps), a tiny bead disk is transparent to the fluid and the permeability falls with a; under
 * the printed mobility an overlap is refused with a message, by the API and by the command */
START_TEST(test_bead_radius_extremes)
{
    sd_mesh *m = mesh_or_fail(16);
    const double dmin = sd_stokes_min_distance(m->nv, m->x0) / m->l0;
    const double f[5] = {0.01, 0.03, 0.1, 0.3, 0.45};
    double perm[5];
    for (int k = 0; k < 5; k++) {
        sd_stokes st = {f[k] * m->l0, 1.0, SD_MOB_RPY, 1};
        perm[k] = sd_permeability(m, &st);
        int pd = cholesky_ok(&st, m->nv, m->x0);
        printf("MEASURED: a = %.2f l0 (closest beads %.3f l0 apart, overlap above a = %.3f l0): |j_S/j_P| = %.4f, RPY mobility %s\n",
               f[k], dmin, 0.5 * dmin, perm[k], pd ? "positive definite" : "NOT positive definite");
        ck_assert(pd && isfinite(perm[k]));
        if (k) ck_assert_msg(perm[k] < perm[k - 1], "permeability does not fall with the bead radius");
    }
    /* a -> 0: the beads' flow vanishes linearly in a, so the permeability extrapolates to 1 */
    double p0 = perm[0] + (perm[0] - perm[1]) * f[0] / (f[1] - f[0]);
    printf("MEASURED: |j_S/j_P| extrapolated linearly to a = 0: %.4f (transparent: 1)\n", p0);
    ck_assert_msg(fabs(p0 - 1) < 0.05, "a -> 0: |j_S/j_P| extrapolates to %g, not 1", p0);
    /* overlap */
    sd_model *md = sd_model_create(m, 1.0, 1066.0, 0);
    sd_model_frame(md, 0, 0, 0, 0.01, 0.2, 0);
    char err[256] = "";
    sd_stokes pap = {0.6 * m->l0, 1.0, SD_MOB_PAPER, 1}, rpy = {0.6 * m->l0, 1.0, SD_MOB_RPY, 1};
    sd_swimmer *sw = sd_swimmer_create(md, &pap, err, sizeof err);
    printf("MEASURED: a = 0.6 l0, printed mobility: %s; RPY: %s\n", sw ? "accepted" : err,
           cholesky_ok(&rpy, m->nv, m->x0) ? "regularised, positive definite" : "NOT positive definite");
    ck_assert(sw == NULL && strstr(err, "overlap"));
    ck_assert(cholesky_ok(&rpy, m->nv, m->x0));
    sd_model_free(md);
    sd_mesh_free(m);
    char out[400], args[512], log[4096];
    snprintf(out, sizeof out, "%s", sd_test_tmp("/tmp/sd_ext_overlap.h5"));
    remove(out);
    snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o %s --quiet --set stokes.mobility=paper --set stokes.a_over_l0=0.6", out);
    int rc = sd_test_run(args, log, sizeof log);
    printf("MEASURED: snapdisk run with overlapping beads (printed mobility): exit %d: %s", rc, log);
    ck_assert(rc != 0 && strstr(log, "overlap") && access(out, F_OK) != 0);
}
END_TEST

/* Euler: beyond the explicit stability limit the run is refused with a message and no output; far
 * below it the dynamics converge at first order in dt */
START_TEST(test_dt_extremes)
{
    char out[400], args[512], log[4096];
    snprintf(out, sizeof out, "%s", sd_test_tmp("/tmp/sd_ext_dt.h5"));
    const double dts[2] = {0.1, 10.0};
    for (int k = 0; k < 2; k++) {
        remove(out);
        snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o %s --quiet --threads 1 --set swim.integrator=euler --set swim.dt=%g", out, dts[k]);
        int rc = sd_test_run(args, log, sizeof log);
        printf("MEASURED: Euler dt = %g: exit %d: %s", dts[k], rc, log);
        ck_assert(rc != 0 && strstr(log, "stability limit") && strstr(log, "swim.dt") && access(out, F_OK) != 0);
        ck_assert(strstr(log, "nan") == NULL);
    }
    /* tiny steps: the state after t = 0.2 from one kicked start, dt = 4e-3, 2e-3, 1e-3 */
    sd_scene *s;
    char err[256];
    ck_assert_msg(sd_scene_load(&s, "tests/scenes/swim_small.cfg", "paper", err, sizeof err) == 0, "%s", err);
    double *st[3];
    int nv = 0;
    for (int k = 0; k < 3; k++) {
        sd_mesh *m = NULL; sd_model *md = NULL; sd_swimmer *sw = NULL;
        sd_stokes sk;
        ck_assert_msg(sd_swim_setup(&s->p, 1, &m, &md, &sw, &sk, err, sizeof err) == 0, "%s", err);
        nv = m->nv;
        sd_model_set_alpha(md, 1.02);
        gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(rng, 11);
        sd_swimmer_kick(sw, 1e-3, rng);
        gsl_rng_free(rng);
        double dt = 4e-3 / (1 << k);
        sd_relax_dyn_info inf;
        sd_swimmer_relax(sw, SD_INT_EULER, dt, 1e-7, 0.0, (long)llround(0.2 / dt), &inf, err, sizeof err);
        st[k] = malloc(sizeof(double) * 3 * nv);
        sd_swimmer_positions(sw, st[k]);
        ck_assert_msg(inf.steps == llround(0.2 / dt), "Euler dt = %g stopped after %ld steps: %s", dt, inf.steps, err);
        sd_swimmer_free(sw); sd_model_free(md); sd_mesh_free(m);
    }
    double d01 = 0, d12 = 0;
    for (int i = 0; i < 3 * nv; i++) {
        ck_assert(isfinite(st[2][i]));
        d01 = fmax(d01, fabs(st[0][i] - st[1][i]));
        d12 = fmax(d12, fabs(st[1][i] - st[2][i]));
    }
    printf("MEASURED: Euler at t = 0.2: |x(4e-3) - x(2e-3)| = %.3e, |x(2e-3) - x(1e-3)| = %.3e R, ratio %.3f (first order: 2)\n", d01, d12, d01 / d12);
    ck_assert(d12 > 0 && d01 / d12 > 1.7 && d01 / d12 < 2.3);
    for (int k = 0; k < 3; k++) free(st[k]);
    sd_scene_free(s);
}
END_TEST

static double run_dz(const char *sets, const char *tag)
{
    char out[128], args[1024], log[8192];
    snprintf(out, sizeof out, sd_test_tmp("/tmp/sd_ext_eps_%s_%d.h5"), tag, (int)getpid());
    snprintf(args, sizeof args, "run tests/scenes/swim_small.cfg -o %s --quiet --threads 1 %s", out, sets);
    int rc = sd_test_run(args, log, sizeof log);
    ck_assert_msg(rc == 0, "%s: %s", sets, log);
    double v = sd_test_result(out, "dz_com_per_cycle");
    remove(out);
    return v;
}

/* eps = 0: no attraction, so no genuine hysteresis; in the quasi-static limit (every step by
 * force-free kinematics along the equilibrium path) the small disk's net swimming per cycle must
 * vanish. The protocol's dynamically integrated "snaps" (steps that move a bead by more than
 * swim.snap_jump) leave a net motion that is a step-size artefact: it must shrink with more steps. */
START_TEST(test_eps_zero)
{
    double ref = run_dz("", "ref");
    double z0 = run_dz("--set frame.epsilon=0 --set swim.snap_jump=1", "qs");
    double a30 = run_dz("--set frame.epsilon=0", "d30");
    double a120 = run_dz("--set frame.epsilon=0 --set swim.steps=120", "d120");
    printf("MEASURED: net swimming per cycle of tests/scenes/swim_small.cfg: eps = 3.979e-7: %.4e R; eps = 0, quasi-static kinematics: "
           "%.3e R (%.1e of it); eps = 0, default snap handling, 30 steps: %.3e R, 120 steps: %.3e R\n",
           ref, z0, fabs(z0 / ref), a30, a120);
    ck_assert(isfinite(ref) && isfinite(z0) && isfinite(a30) && isfinite(a120));
    ck_assert_msg(fabs(z0) < 1e-3 * fabs(ref), "eps = 0 swims %g R per cycle (attracted disk %g)", z0, ref);
    ck_assert_msg(fabs(a120) < 0.5 * fabs(a30), "the step-size artefact does not shrink: %g (30 steps), %g (120)", a30, a120);
}
END_TEST

/* sigma far below the mesh spacing: the threshold alpha_c,f of the attracted framed disk tends to
 * that of a disk whose attracted vertices are pinned at z = 0 (the sigma -> 0 limit), and grows
 * monotonically on the way (the attraction stiffness v''(0) ~ eps/sigma^2) */
START_TEST(test_sigma_small)
{
    sd_mesh *m = mesh_or_fail(40);
    sd_params p;
    sd_params_defaults(&p);
    p.n_B = 40; p.framed = 1; p.attraction = 1; p.swell_mode = 1; p.lj_epsilon = 3.979e-7; p.R_c = 0.2;
    const double sg[3] = {1e-2, 1e-3, 1e-6};
    double ac[3];
    for (int k = 0; k < 3; k++) {
        char err[256] = "";
        int nf;
        p.lj_sigma = sg[k];
        ck_assert_msg(sd_critical_alpha(m, &p, 1.0, 1066.0, 0, 1.5, &ac[k], &nf, err, sizeof err) == 0, "sigma %g: %s", sg[k], err);
        printf("MEASURED: alpha_c,f at sigma = %g R (l0 = %.3f R, n_B = 40): %.7f\n", sg[k], m->l0, ac[k]);
        if (k) ck_assert(ac[k] > ac[k - 1]);
    }
    /* the limit: attracted vertices pinned, no attraction term */
    sd_model *ma = sd_model_create(m, 1.0, 1066.0, 0), *mp = sd_model_create(m, 1.0, 1066.0, 0);
    sd_model_frame(ma, 0, 1, p.lj_epsilon, 0.01, p.R_c, 0);
    sd_model_frame(mp, 0, 0, 0, 0.01, p.R_c, 0);
    ma->swell = mp->swell = SD_SWELL_HOMOGENEOUS;
    int npin = 0;
    for (int i = 0; i < m->nv; i++) if (ma->w_att[i] > 0) { mp->fixed[3 * i + 2] = 1; npin++; }
    const int n = 3 * m->nv;
    double *x = malloc(sizeof(double) * n), lam[2];
    char err[256] = "";
    for (int s = 0; s < 2; s++) {
        memcpy(x, m->x0, sizeof(double) * n);
        ck_assert_int_eq(sd_flat_lambda(mp, ac[2] + (s ? 3e-4 : -3e-4), x, 1e-10, 200000, &lam[s], err, sizeof err), 0);
    }
    printf("MEASURED: %d attracted vertices pinned: lowest eigenvalue at alpha_c,f(sigma = 1e-6) -/+ 3e-4: %.3e, %.3e (the limit lies between)\n",
           npin, lam[0], lam[1]);
    ck_assert(lam[0] > 0 && lam[1] < 0);
    free(x);
    sd_model_free(ma); sd_model_free(mp);
    sd_mesh_free(m);
}
END_TEST

/* a minimiser stopped before convergence says so, with the residual */
START_TEST(test_unconverged_minimiser)
{
    char out[400], log[8192];
    snprintf(out, sizeof out, "%s", sd_test_tmp("/tmp/sd_ext_maxiter.h5"));
    remove(out);
    int rc = sd_test_run(sd_test_tmp("run tests/scenes/sweep_small.cfg -o /tmp/sd_ext_maxiter.h5 --quiet --set relax.max_iter=3 --set sweep.hessian=false"),
                         log, sizeof log);
    printf("MEASURED: sweep with relax.max_iter = 3: exit %d: %.400s\n", rc, log);
    ck_assert(strstr(log, "not converged") && strstr(log, "residual") && strstr(log, "max_iter"));
    remove(out);
}
END_TEST

/* LAUNCH prefixes the simulation command of a Make rule; threads follow OMP_NUM_THREADS */
START_TEST(test_launch_prefix)
{
    char dir[] = "/tmp/sd_launch_XXXXXX";
    ck_assert(mkdtemp(dir) != NULL);
    char path[512], cmd[2048], line[1024];
    snprintf(path, sizeof path, "%s/launch.sh", dir);
    FILE *f = fopen(path, "w");
    fprintf(f, "#!/bin/sh\n# records how it was called, then runs it\nprintf '%%s\\n' \"OMP_NUM_THREADS=$OMP_NUM_THREADS $*\" >> %s/calls\nexec \"$@\"\n", dir);
    fclose(f);
    snprintf(cmd, sizeof cmd, "OMP_NUM_THREADS=1 make -s -o bin/snapdisk QUALITY=draft DATA=%s LAUNCH='sh %s' %s/fig-13.h5 > %s/make.log 2>&1",
             dir, path, dir, dir);
    int rc = system(cmd);
    snprintf(path, sizeof path, "%s/calls", dir);
    f = fopen(path, "r");
    int calls = 0, ok = 0;
    while (f && fgets(line, sizeof line, f)) {
        calls++;
        printf("MEASURED: launcher called as: %s", line);
        if (strstr(line, "OMP_NUM_THREADS=1 ./bin/snapdisk run figures/fig-13/scene.cfg -o ") && strstr(line, "--quality draft")) ok = 1;
    }
    if (f) fclose(f);
    ck_assert_msg(rc == 0 && calls == 1 && ok, "make with LAUNCH: exit %d, %d calls", rc, calls);
    /* the run took its thread count from OMP_NUM_THREADS (the root attribute `threads`) */
    for (int t = 1; t <= 2; t++) {
        snprintf(cmd, sizeof cmd, "%s/t%d.h5", dir, t);
        if (t == 2) {
            char c2[4096];
            snprintf(c2, sizeof c2, "OMP_NUM_THREADS=2 %s run figures/fig-13/scene.cfg -o %s --quality draft --quiet", sd_test_bin(), cmd);
            ck_assert_int_eq(system(c2), 0);
        } else {
            snprintf(cmd, sizeof cmd, "%s/fig-13.h5", dir);
        }
        char c3[4096];
        snprintf(c3, sizeof c3, "h5dump -a /threads '%s' | grep -o '(0): [0-9]*'", cmd);
        FILE *p = popen(c3, "r");
        int th = -1;
        if (p && fgets(line, sizeof line, p)) sscanf(line, "(0): %d", &th);
        if (p) pclose(p);
        printf("MEASURED: OMP_NUM_THREADS=%d: the run recorded threads = %d\n", t, th);
        ck_assert_int_eq(th, t);
    }
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}
END_TEST

/* The most violent snap of fig 11: the thickest disk (h/R = 0.14, gamma_FvK = 544) released at its
 * alpha_max = 1.196, far inside the unstable range (lambda_min = -2.2), at the paper's n_B = 60. During
 * the snap a triangle collapses (the mesh folds over), where the discrete bending energy is singular:
 * the run must say so rather than let the BDF step shrink forever, and record it as its outcome:
 * exit 3, an output with results/outcome = mesh_folded, the message in results/outcome_message,
 * and none of the task's series (the snap's state there is no result). */
START_TEST(test_snap_fold_over)
{
    char out[400], args[1400], log[8192];
    snprintf(out, sizeof out, "%s", sd_test_tmp("/tmp/sd_ext_foldover.h5"));
    snprintf(args, sizeof args, "run figures/fig-11/scene.cfg -o '%s' --quality paper --threads 2 --set material.gamma_FvK=544.21769 "
             "--set swim.alpha_max=1.196 --set swim.release=max --set swim.cycles=1", out);
    int rc = sd_test_run(args, log, sizeof log);
    const char *q = strstr(log, "the mesh folds over");
    printf("MEASURED: h/R = 0.14 released at alpha_max = 1.196 (n_B = 60): exit %d, output %s; %.160s\n", rc,
           sd_test_exists(out) ? "WRITTEN" : "none", q ? q : "(no fold-over message)");
    ck_assert_msg(rc == 3, "exit %d (want 3): %s", rc, log);
    ck_assert_msg(q != NULL, "no fold-over message: %s", log);
    ck_assert(sd_test_exists(out));
    char outcome[64], msg[1024], cmd[1200];
    sd_test_result_str(out, "outcome", outcome, sizeof outcome);
    sd_test_result_str(out, "outcome_message", msg, sizeof msg);
    ck_assert_str_eq(outcome, "mesh_folded");
    ck_assert_msg(strstr(msg, "the mesh folds over") != NULL, "outcome_message: '%s'", msg);
    /* only the scene and the outcome: no series, no derived number of the run */
    ck_assert(isnan(sd_test_result(out, "dz_com_per_cycle")) && isnan(sd_test_result(out, "alpha_c_f")));
    snprintf(cmd, sizeof cmd, "h5ls '%s' | grep -v '^results '", out);
    ck_assert_msg(sd_test_sh(cmd, log, sizeof log) != 0, "groups besides results: %s", log);
}
END_TEST

/* A seed too large for the snap it starts (fig 10's draft disk, swim.seed_amp = 1e-2 R: the snap down
 * from the fold comes to rest within two seeds of where it started) must stop with that message, not
 * integrate on at t = 1e12 for ever (it used to loop until swim.max_steps). */
START_TEST(test_snap_seed_too_large)
{
    char out[400], args[1400], log[8192];
    snprintf(out, sizeof out, "%s", sd_test_tmp("/tmp/sd_ext_bigseed.h5"));
    snprintf(args, sizeof args, "run figures/fig-10/scene.cfg -o '%s' --quality draft --threads 2 --set swim.seed_amp=1e-2 --set swim.cycles=1", out);
    int rc = sd_test_run(args, log, sizeof log);
    const char *q = strstr(log, "the snap came to rest");
    printf("MEASURED: fig 10 draft with swim.seed_amp = 1e-2: exit %d, output %s; %.200s\n", rc, sd_test_exists(out) ? "WRITTEN" : "none",
           q ? q : "(no message)");
    ck_assert_int_ne(rc, 0);
    ck_assert_msg(q != NULL && strstr(q, "lower swim.seed_amp"), "no clear message: %s", log);
    ck_assert(!sd_test_exists(out));
}
END_TEST

Suite *suite_extremes(void)
{
    Suite *s = suite_create("extremes");
    TCase *tc = tcase_create("extremes");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, test_gamma_extremes);
    tcase_add_test(tc, test_alpha_extremes);
    tcase_add_test(tc, test_kratio_extremes);
    tcase_add_test(tc, test_nB_extremes);
    tcase_add_test(tc, test_bead_radius_extremes);
    tcase_add_test(tc, test_dt_extremes);
    tcase_add_test(tc, test_eps_zero);
    tcase_add_test(tc, test_sigma_small);
    tcase_add_test(tc, test_unconverged_minimiser);
    tcase_add_test(tc, test_launch_prefix);
    tcase_add_test(tc, test_snap_fold_over);
    tcase_add_test(tc, test_snap_seed_too_large);
    suite_add_tcase(s, tc);
    return s;
}
