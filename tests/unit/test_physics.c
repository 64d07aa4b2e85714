/* physics: the threshold alpha_c,e of fig 6 against the 1/gamma_FvK scaling and mesh refinement,
 * and its ratio to the plate-theory line 3.83^2/gamma_FvK. */
#include "tests.h"
#include "flat.h"
#include "tasks.h"

#include <math.h>
#include <stdio.h>

static double alpha_c(int nB, double kr, double gamma, int kin)
{
    char err[256];
    sd_mesh *m;
    ck_assert_int_eq(sd_mesh_disk(&m, nB, 0.5, err, sizeof err), 0);
    sd_params p;
    sd_params_defaults(&p);
    p.grad_tol = 1e-10;
    p.crit_tol = 1e-8;
    double ac;
    int nfe;
    ck_assert_msg(sd_critical_alpha(m, &p, kr, gamma, kin, 1.5, &ac, &nfe, err, sizeof err) == 0, "%s", err);
    sd_mesh_free(m);
    return ac;
}

START_TEST(test_alpha_c_refinement)
{
    /* k_in = k_out, where kappa_B is unambiguous */
    const int nbs[3] = {20, 40, 80};
    double a[3], C[3];
    for (int k = 0; k < 3; k++) { a[k] = alpha_c(nbs[k], 1.0, 600.0, 0); C[k] = (a[k] - 1.0) * 600.0; }
    double d1 = C[1] - C[0], d2 = C[2] - C[1], order = log(fabs(d1 / d2)) / log(2.0);
    double Cinf = C[2] + d2 / (pow(2.0, order) - 1.0);
    printf("MEASURED: (alpha_c,e-1) gamma at gamma=600, k_in=k_out: n_B=20 %.4f, 40 %.4f, 80 %.4f; order %.2f; extrapolated %.4f;"
           " ratio to 3.83^2 = %.4f\n", C[0], C[1], C[2], order, Cinf, Cinf / (3.8317 * 3.8317));
    /* measured: first-order convergence (the rim strip of width ~l0 carries no bending terms,
     * model choice 4, docs/model-choices.md); require convergence and a consistent order */
    ck_assert_msg(fabs(d2) < fabs(d1), "no convergence with n_B");
    ck_assert_msg(order > 0.5 && order < 3.0, "order of convergence %.2f", order);
    ck_assert_msg(fabs(Cinf - C[2]) < 0.1 * Cinf, "n_B=80 is %.1f %% from the extrapolated value", 100 * fabs(Cinf - C[2]) / Cinf);
}
END_TEST

START_TEST(test_alpha_c_scaling)
{
    /* (alpha_c,e - 1) gamma_FvK must be constant in gamma, up to the nonlinear correction of
     * relative size O(alpha_c - 1) (< 1.2 % over gamma = 2000..8000). The discretisation error
     * at n_B = 40 is large (~10 %, test_alpha_c_refinement) but the same factor for every gamma,
     * since the unstable mode has wavelength ~R at any gamma: a spread in gamma beyond the
     * nonlinear correction would be a bug, so the tolerance is 2.5 %. */
    const double g[3] = {2000.0, 4000.0, 8000.0};
    const double kr[2] = {0.24, 1.0};
    for (int j = 0; j < 2; j++) {
        double C[3], lo = INFINITY, hi = -INFINITY;
        for (int k = 0; k < 3; k++) {
            C[k] = (alpha_c(40, kr[j], g[k], 0) - 1.0) * g[k];
            lo = fmin(lo, C[k]); hi = fmax(hi, C[k]);
        }
        double spread = (hi - lo) / lo;
        printf("MEASURED: k_in/k_out=%g, n_B=40, kappa from k_out: (alpha_c,e-1) gamma at gamma=2000,4000,8000: %.4f %.4f %.4f"
               " (spread %.2f %%; ratio to 3.83^2: %.3f)\n", kr[j], C[0], C[1], C[2], 100 * spread, C[2] / (3.8317 * 3.8317));
        ck_assert_msg(spread < 0.025, "k=%g: (alpha_c-1) gamma varies by %.2f %%", kr[j], 100 * spread);
        /* monotone approach to the linear limit: the nonlinear correction shrinks with alpha_c - 1 */
        ck_assert(C[0] >= C[1] && C[1] >= C[2]);
    }
}
END_TEST

START_TEST(test_alpha_c_kappa_convention)
{
    /* With k_in != k_out the modulus that defines kappa_B matters: kappa from k_in is smaller by
     * k_in/k_out, and alpha_c,e - 1 (~ kappa) follows it. The two conventions bracket the plate line. */
    double a_out = alpha_c(40, 0.24, 2000.0, 0), a_in = alpha_c(40, 0.24, 2000.0, 1);
    double Co = (a_out - 1) * 2000.0, Ci = (a_in - 1) * 2000.0;
    printf("MEASURED: k_in/k_out=0.24, gamma=2000, n_B=40: (alpha_c,e-1) gamma = %.3f (kappa from k_out), %.3f (from k_in);"
           " ratio %.3f; plate theory 14.68\n", Co, Ci, Ci / Co);
    ck_assert(Ci < 14.68 && Co > 14.68);
    ck_assert_double_eq_tol(Ci / Co, 0.24, 0.03);
}
END_TEST

Suite *suite_physics(void)
{
    Suite *s = suite_create("physics");
    TCase *tc = tcase_create("physics");
    tcase_set_timeout(tc, 900);
    tcase_add_test(tc, test_alpha_c_refinement);
    tcase_add_test(tc, test_alpha_c_scaling);
    tcase_add_test(tc, test_alpha_c_kappa_convention);
    suite_add_tcase(s, tc);
    return s;
}
