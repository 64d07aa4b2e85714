/* twopar: the flat state's instability alpha_c,f and the dome's fold alpha_c3,f located as roots of
 * minimally augmented systems, for continuation of both in a second parameter of the model.
 *
 * The test function of a Hessian H (over the free coordinates) and a border vector b (3 nv, unit,
 * held coordinates zero) is g in the bordered system
 *     [H  b] [v]   [0]
 *     [b' 0] [g] = [1],      i.e. g = -1 / (b' H^-1 b),  v = -g H^-1 b  (b'v = 1);
 * g = 0 exactly where H is singular (for b not orthogonal to its null vector), g ~ -lambda_min / (b'phi)^2
 * near such a point, and since H is symmetric the adjoint vector w equals v. Its derivatives with b held
 * are g_y = -w' H_y v for any variable y of H:
 *   - along the flat branch x_f(alpha) (in plane, z = 0): dg/dalpha = -v' (dH/dalpha) v, the total
 *     derivative d/dt [H(x_f + t x_f', alpha + t) v] at t = 0 (x_f' the flat tangent), by central
 *     differences of Hessian-vector products;
 *   - at any state: g_x = -grad_x (w' H(x) v), which by the symmetry of the third derivative is
 *     -d/dt [H(x + t v) w] at t = 0; g_alpha = -v' (d/dalpha H(x, alpha)) v at fixed x.
 * A Hessian-vector product is a central difference of the analytic gradient (step 1e-5 R along the
 * unit direction), the outer difference a second central one (step 1e-4): no third derivatives.
 *
 * alpha_c,f: the root in alpha of g(alpha) = g(H(x_f(alpha), alpha)) by Newton with dg/dalpha, the
 * flat state at each iterate from the previous one (sd_flat_branch_at), b the unit critical mode of the
 * previous point (updated to v / |v| after convergence).
 * alpha_c3,f: the fold of an equilibrium branch solves the augmented system
 *     grad E(x, alpha) = 0,   g(x, alpha) = 0
 * in (x, alpha) by Newton: [H E_x,alpha; g_x' g_alpha] [dx; dalpha] = -[grad E; g], solved by block
 * elimination with H's banded LU (H^-1 grad E, H^-1 E_x,alpha and the border solve: three solves with
 * one factor), b held during the solve and set to v / |v| after it.
 * Both stop when |dalpha| < alpha_tol and (the fold) |grad E|_2 < newton_tol after the step.
 *
 * Units: as energy.h (x in R_out, H and g in k_out).
 */
#ifndef SD_TWOPAR_H
#define SD_TWOPAR_H

#include "branch.h"
#include "flatinst.h"
#include "status.h"

/* What one location did. */
typedef struct {
    int iter;          /* Newton iterations */
    double g;          /* the test function at the returned point */
    double dg;         /* dg/dalpha there (the total derivative along the flat branch; the fold: g_alpha at fixed x) */
    double dalpha;     /* the last Newton step in alpha */
    double gnorm;      /* |grad E|_2 over the free coordinates at the returned point */
    long hessians;     /* Hessians computed */
} sd_tp_info;

/* The bordered test function with the workspace's current Hessian (factored by the call): g and,
 * if v is not NULL, v (3 nv; b'v = 1). Returns SD_OK, or SD_ERROR (a singular H) with a message. */
sd_status sd_tp_bordered(sd_branch *b, const double *bvec, double *g, double *v, char *err, size_t errlen);

/* y = H(x, alpha) u by the central difference of the analytic gradient along u (step 1e-5 R / |u|),
 * over the coordinates the workspace does not hold (held entries of y zero); md's alpha is left at alpha. */
void sd_tp_hessvec(sd_branch *b, double alpha, const double *x, const double *u, double *y);

/* At the state (x, alpha): g (with the Hessian computed there), v, g_x (3 nv, held zero) and
 * g_alpha at fixed x, each derivative multiplied by sign (-1 the formula; +1 a wrong sign for the
 * checks' fixtures). Returns SD_OK, or SD_ERROR. */
sd_status sd_tp_fold_derivs(sd_branch *b, double alpha, const double *x, const double *bvec, double sign, double *g, double *v, double *gx,
                            double *galpha, char *err, size_t errlen);

/* At the flat state x (in plane) at alpha: g and dg/dalpha along the flat branch (times sign, as
 * above), with v (3 nv) if not NULL. The full workspace's Hessian is x's on return. */
sd_status sd_tp_flat_g(sd_flatinst *fi, double alpha, const double *x, const double *bvec, double sign, double *g, double *dg, double *v,
                       char *err, size_t errlen);

/* alpha_c,f from the flat state x at *alpha (both updated to the root's) and the unit border b
 * (3 nv, updated to the critical mode there, unit), Newton in alpha to |dalpha| < alpha_tol (at most
 * 40 iterations, each step at most 0.02 in alpha). Returns SD_OK, SD_NOT_CONVERGED or SD_ERROR with
 * a message. */
sd_status sd_tp_flat_locate(sd_flatinst *fi, double *alpha, double *x, double *bvec, double alpha_tol, sd_tp_info *info, char *err,
                            size_t errlen);

/* The fold from (x, *alpha) (both updated to the fold's) with the unit border b (3 nv, updated to
 * the null vector there, unit), the workspace b's held set: Newton on the augmented system to
 * |dalpha| < alpha_tol and |grad E|_2 < newton_tol (at most 40 iterations; a step in alpha above
 * 0.05 stops it). Returns SD_OK, SD_NOT_CONVERGED or SD_ERROR with a message. */
sd_status sd_tp_fold_locate(sd_branch *b, double *alpha, double *x, double *bvec, double newton_tol, double alpha_tol, sd_tp_info *info,
                            char *err, size_t errlen);

/* The cubic coefficient E'''[phi, phi, phi] of the energy along the unit direction phi at x:
 * d/dt [phi' H(x + t phi) phi] at t = 0 (central differences of Hessian-vector products). */
double sd_tp_cubic(sd_branch *b, double alpha, const double *x, const double *phi);

#endif
