/* energy: analytic gradients against finite differences, rigid-motion invariance, the flat
 * disk, and convergence of the discrete curvatures on a sphere cap and a cylinder. */
#include "tests.h"
#include "energy.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a generic curved, strained configuration: a dome with in-plane stretch and a deterministic jitter */
static double *shaped(const sd_mesh *m)
{
    double *x = malloc(sizeof(double) * 3 * (size_t)m->nv);
    for (int i = 0; i < m->nv; i++) {
        const double *p = m->x0 + 3 * i;
        double r2 = p[0] * p[0] + p[1] * p[1];
        x[3 * i] = 1.013 * p[0] + 0.004 * sin(7.1 * i);
        x[3 * i + 1] = 0.991 * p[1] + 0.004 * cos(5.3 * i);
        x[3 * i + 2] = 0.237 * (1.0 - r2) + 0.11 * p[0] * p[1] + 0.003 * sin(3.7 * i + 1.0);
    }
    return x;
}

START_TEST(test_gradients_fd)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 14, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 0.24, 600.0, 0);
    sd_model_swell(md, 1.0385, SD_SWELL_INNER_OUTER);
    double *x = shaped(m);
    const int n = 3 * m->nv;
    double *g = malloc(sizeof(double) * n);
    for (int t = 0; t < SD_NTERMS; t++) {
        if (t == SD_TERM_ATTRACT) continue; /* tests/unit/test_frame.c */
        memset(g, 0, sizeof(double) * n);
        sd_term_energy(md, t, x, g);
        double emax = 0, gmax = 0;
        const double h = 1e-6;
        for (int i = 0; i < n; i++) {
            double s = x[i];
            x[i] = s + h; double ep = sd_term_energy(md, t, x, NULL);
            x[i] = s - h; double em = sd_term_energy(md, t, x, NULL);
            x[i] = s;
            emax = fmax(emax, fabs((ep - em) / (2 * h) - g[i]));
            gmax = fmax(gmax, fabs(g[i]));
        }
        printf("MEASURED: gradient of %s vs central differences (h=1e-6): max rel error %.2e\n", sd_term_name[t], emax / gmax);
        ck_assert_msg(gmax > 0, "%s: zero gradient", sd_term_name[t]);
        ck_assert_msg(emax / gmax < 1e-7, "%s: relative gradient error %.3e", sd_term_name[t], emax / gmax);
    }
    /* sd_model_energy takes both bending terms in one pass over each star: the same energies and
     * gradient as the terms one by one, to rounding */
    double *gs = calloc((size_t)n, sizeof(double)), ps[SD_NTERMS], pf[SD_NTERMS], Es = 0;
    for (int t = 0; t < SD_NTERMS; t++) { ps[t] = md->active[t] ? sd_term_energy(md, t, x, gs) : 0.0; Es += ps[t]; }
    double Ef = sd_model_energy(md, x, g, pf), dg = 0, gm = 0;
    for (int i = 0; i < n; i++) { dg = fmax(dg, fabs(g[i] - gs[i])); gm = fmax(gm, fabs(gs[i])); }
    printf("MEASURED: one-pass bending vs term by term: energy %.1e, gradient %.1e (relative)\n", fabs(Ef - Es) / fabs(Es), dg / gm);
    ck_assert(fabs(Ef - Es) < 1e-14 * fabs(Es) && dg < 1e-13 * gm);
    /* each term to rounding of its own size; E_K, a sum of small angle deficits, to rounding of 2 pi
     * per vertex */
    for (int t = 0; t < SD_NTERMS; t++) {
        const double scale = t == SD_TERM_BEND_K ? md->kappa * 2 * M_PI * m->nv : fabs(ps[t]);
        printf("MEASURED: one-pass bending, %s: difference %.1e of its scale\n", sd_term_name[t], scale > 0 ? fabs(pf[t] - ps[t]) / scale : 0.0);
        ck_assert(fabs(pf[t] - ps[t]) <= 1e-14 * scale);
    }
    free(gs);
    free(g); free(x);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

START_TEST(test_rigid_invariance)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 30, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 0.24, 600.0, 0);
    sd_model_swell(md, 0.9715, SD_SWELL_INNER_OUTER);
    double *x = shaped(m), *y = malloc(sizeof(double) * 3 * (size_t)m->nv);
    double p0[SD_NTERMS], p1[SD_NTERMS];
    sd_model_energy(md, x, NULL, p0);
    /* rotation about an oblique axis by 0.7 rad, then a translation */
    double ax[3] = {0.3, -0.5, 0.81}, nn = sqrt(0.09 + 0.25 + 0.81 * 0.81);
    for (int c = 0; c < 3; c++) ax[c] /= nn;
    double th = 0.7, co = cos(th), si = sin(th), R[3][3];
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) R[a][b] = (a == b ? co : 0) + (1 - co) * ax[a] * ax[b];
    R[0][1] -= si * ax[2]; R[0][2] += si * ax[1]; R[1][0] += si * ax[2];
    R[1][2] -= si * ax[0]; R[2][0] -= si * ax[1]; R[2][1] += si * ax[0];
    for (int i = 0; i < m->nv; i++)
        for (int a = 0; a < 3; a++) {
            double v = 0;
            for (int b = 0; b < 3; b++) v += R[a][b] * x[3 * i + b];
            y[3 * i + a] = v + (a == 0 ? 2.385 : a == 1 ? -1.17 : 0.53);
        }
    sd_model_energy(md, y, NULL, p1);
    for (int t = 0; t < SD_NTERMS; t++) {
        if (t == SD_TERM_ATTRACT) continue; /* the frame breaks rigid-motion invariance by design */
        double rel = fabs(p1[t] - p0[t]) / fabs(p0[t]);
        printf("MEASURED: %s after rotation+translation: relative change %.1e\n", sd_term_name[t], rel);
        ck_assert_msg(rel < 1e-11, "%s changed by %.3e", sd_term_name[t], rel);
    }
    /* the bending energies are invariant under dilation too (the discrete ones exactly: |w|^2 / A_i
     * and the angles do not change), down to a scale where the angle sums' products would
     * underflow and up to one where they would overflow without rescaling */
    const double scales[3] = {1e-30, 1e-3, 1e30};
    for (int k = 0; k < 3; k++) {
        for (int i = 0; i < 3 * m->nv; i++) y[i] = scales[k] * x[i];
        sd_model_energy(md, y, NULL, p1);
        for (int t = SD_TERM_BEND_H; t <= SD_TERM_BEND_K; t++) {
            double rel = fabs(p1[t] - p0[t]) / fabs(p0[t]);
            printf("MEASURED: %s after dilation by %.0e: relative change %.1e\n", sd_term_name[t], scales[k], rel);
            ck_assert_msg(rel < 1e-11, "%s changed by %.3e under dilation by %g", sd_term_name[t], rel, scales[k]);
        }
    }
    free(x); free(y);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

START_TEST(test_flat_disk)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, 60, 0.5, err, sizeof err), 0);
    sd_model *md = sd_model_create(m, 0.24, 600.0, 0);
    double parts[SD_NTERMS];
    double E = sd_model_energy(md, m->x0, NULL, parts);
    /* the unswollen flat disk: no energy at all; bending energy vanishes to rounding */
    ck_assert_double_eq_tol(E, 0.0, 1e-13);
    sd_model_swell(md, 1.0313, SD_SWELL_INNER_OUTER);
    double *g = malloc(sizeof(double) * 3 * (size_t)m->nv);
    sd_model_energy(md, m->x0, g, parts);
    printf("MEASURED: flat disk at alpha=1.0313: E_H = %.1e, E_K = %.1e, E_s = %.3e (k_out R^2)\n", parts[SD_TERM_BEND_H],
           parts[SD_TERM_BEND_K], parts[SD_TERM_STRETCH]);
    ck_assert(parts[SD_TERM_STRETCH] > 1e-5);
    ck_assert_double_eq_tol(parts[SD_TERM_BEND_H], 0.0, 1e-25);
    ck_assert_double_eq_tol(parts[SD_TERM_BEND_K], 0.0, 1e-14 * md->kappa * m->nv);
    /* the flat state is an equilibrium out of plane: all z forces vanish */
    double gz = 0;
    for (int i = 0; i < m->nv; i++) gz = fmax(gz, fabs(g[3 * i + 2]));
    ck_assert_double_eq_tol(gz, 0.0, 1e-15);
    free(g);
    sd_model_free(md);
    sd_mesh_free(m);
}
END_TEST

/* Errors of H and K at interior vertices with r < 0.6 of the mesh mapped onto a surface:
 * pointwise (mean |H_i - H|/H) and integrated (area-weighted mean of H_i against H). */
static void curvature_errors(int nB, int surface, double rho, double *eH, double *eK, double *iH, double *iK)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, nB, 0.5, err, sizeof err), 0);
    double *x = malloc(sizeof(double) * 3 * (size_t)m->nv), *H = malloc(sizeof(double) * m->nv), *K = malloc(sizeof(double) * m->nv);
    for (int i = 0; i < m->nv; i++) {
        double u = m->x0[3 * i], v = m->x0[3 * i + 1];
        if (surface == 0) { /* sphere cap: geodesic polar map of the plane onto the sphere of radius rho */
            double r = hypot(u, v), th = r / rho, ph = atan2(v, u);
            x[3 * i] = rho * sin(th) * cos(ph); x[3 * i + 1] = rho * sin(th) * sin(ph); x[3 * i + 2] = rho * (1 - cos(th));
        } else { /* cylinder of radius rho, axis along y: isometric wrap */
            x[3 * i] = rho * sin(u / rho); x[3 * i + 1] = v; x[3 * i + 2] = rho * (1 - cos(u / rho));
        }
    }
    sd_vertex_curvatures(m, x, H, K);
    /* vertex areas A_i/3 on the mapped surface */
    double *w = calloc(m->nv, sizeof(double));
    for (int t = 0; t < m->nt; t++) {
        const int *v = m->tri + 3 * t;
        double a[3], b[3], c[3];
        for (int k = 0; k < 3; k++) { a[k] = x[3 * v[1] + k] - x[3 * v[0] + k]; b[k] = x[3 * v[2] + k] - x[3 * v[0] + k]; }
        c[0] = a[1] * b[2] - a[2] * b[1]; c[1] = a[2] * b[0] - a[0] * b[2]; c[2] = a[0] * b[1] - a[1] * b[0];
        double A = 0.5 * sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        for (int k = 0; k < 3; k++) w[v[k]] += A / 3.0;
    }
    double Hex = surface == 0 ? 1.0 / rho : 0.5 / rho, Kex = surface == 0 ? 1.0 / (rho * rho) : 0.0;
    double sH = 0, sK = 0, wH = 0, wK = 0, W = 0;
    int cnt = 0;
    for (int i = 0; i < m->nv; i++) {
        if (m->boundary[i] || hypot(m->x0[3 * i], m->x0[3 * i + 1]) > 0.6) continue;
        sH += fabs(H[i] - Hex); sK += fabs(K[i] - Kex); cnt++;
        wH += w[i] * H[i]; wK += w[i] * K[i]; W += w[i];
    }
    double Kscale = 1.0 / (rho * rho); /* K relative to the sphere's value, or in units 1/rho^2 */
    *eH = sH / cnt / Hex;
    *eK = sK / cnt / Kscale;
    *iH = fabs(wH / W - Hex) / Hex;
    *iK = fabs(wK / W - Kex) / Kscale;
    free(x); free(H); free(K); free(w);
    sd_mesh_free(m);
}

START_TEST(test_curvature_convergence)
{
    /* Pointwise, area-gradient H and angle-deficit K are known not to converge on meshes whose
     * vertex valences are irregular (ours change valence where rings change their vertex count);
     * their area-weighted averages, which is what the bending energy integrates, do. We report
     * both and require convergence of the integrated ones. */
    const int nbs[3] = {20, 40, 80};
    const char *names[2] = {"sphere cap (R=1.7)", "cylinder (R=1.3)"};
    const double rhos[2] = {1.7, 1.3};
    for (int s = 0; s < 2; s++) {
        double eH[3], eK[3], iH[3], iK[3];
        for (int k = 0; k < 3; k++) curvature_errors(nbs[k], s, rhos[s], &eH[k], &eK[k], &iH[k], &iK[k]);
        double oH = log(iH[0] / iH[2]) / log(4.0), oK = log(iK[0] / iK[2]) / log(4.0);
        printf("MEASURED: %s, n_B=20,40,80: pointwise mean rel. error of H %.2e %.2e %.2e, of K %.2e %.2e %.2e;"
               " area-weighted H %.2e %.2e %.2e (order %.2f), K %.2e %.2e %.2e (order %.2f)\n",
               names[s], eH[0], eH[1], eH[2], eK[0], eK[1], eK[2], iH[0], iH[1], iH[2], oH, iK[0], iK[1], iK[2], oK);
        ck_assert_msg(iH[2] < iH[0] && iH[2] < 0.01, "%s: integrated H does not converge", names[s]);
        ck_assert_msg(oH > 0.9, "%s: integrated H converges with order %.2f < 0.9", names[s], oH);
        ck_assert_msg(iK[2] < 0.01 && (iK[2] < iK[0] || iK[2] < 1e-12), "%s: integrated K does not converge", names[s]);
        ck_assert_msg(eH[2] < 0.05 && eK[2] < 0.05, "%s: pointwise errors above 5 %%", names[s]);
    }
}
END_TEST

Suite *suite_energy(void)
{
    Suite *s = suite_create("energy");
    TCase *tc = tcase_create("energy");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_gradients_fd);
    tcase_add_test(tc, test_rigid_invariance);
    tcase_add_test(tc, test_flat_disk);
    tcase_add_test(tc, test_curvature_convergence);
    suite_add_tcase(s, tc);
    return s;
}
