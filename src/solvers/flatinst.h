/* flatinst: the flat branch of a disk and its instability alpha_c,f.
 *
 * The flat branch is the family of in-plane equilibria x*(alpha) (z = 0; branch.h's sd_flat_branch)
 * followed from alpha = 1; it loses stability at alpha_c,f, the root of the lowest eigenvalue
 * lambda_min of the full Hessian on it. This module holds the one workspace for both: the flat branch's
 * two sd_branch workspaces (Newton with z and the frame held; the eigenvalues with only the frame
 * held) and its tangent scratch, and on it
 *   - the test of a step for a loss of stability (lambda_min crossing below -tol) and its root by
 *     Brent's method (sd_flat_branch_root);
 *   - the walk from alpha = 1 in steps da to alpha_c,f (or to alpha_max, where the flat state stays
 *     stable), optionally keeping the states it passed;
 *   - the critical mode at alpha_c,f: the eigensolver's lowest mode, or one well-defined seed from
 *     the lowest modes (modes.h);
 *   - the end of the branch through a biased equilibrium at alpha = 1 (a bias force breaks the
 *     mirror symmetry: the flat branch's bifurcation becomes a fold, or a loss of stability),
 *     followed with only the frame held.
 * The growth of the critical mode under the swimmer's dynamics is the fluid's (growth.h).
 *
 * Units: as energy.h (x in R_out, eigenvalues in k_out).
 */
#ifndef SD_FLATINST_H
#define SD_FLATINST_H

#include "branch.h"
#include "modes.h"
#include "status.h"

/* whose Hessian gives the flat branch's predictor tangent: the held workspace's, or the full one's
 * (at a flat state the full Hessian is block-diagonal and g_alpha has no z part, so its tangent
 * stays in the plane; the held workspace's Newton then needs no Hessian of its converged point) */
typedef enum { SD_FLAT_TANGENT_HELD = 0, SD_FLAT_TANGENT_FULL = 1 } sd_flat_tangent;

/* The workspace. fb is the flat branch of branch.h: fb.held (z and the frame held), fb.full (only
 * the frame held), fb.tangent, fb.nev, fb.newton_tol, the counters fb.newton_it and fb.hessians,
 * and fb.err, the message of the last failure of any function below. The workspaces are owned. */
typedef struct {
    sd_flat_branch fb;
    sd_model *md;       /* not owned; its alpha is changed by every call */
    int n3;
} sd_flatinst;

/* The workspace for model md (the frame held as md->fixed, or nothing when it is NULL): the held
 * workspace holds md->fixed and every z, the full one md->fixed; the predictor tangent from the
 * workspace tangent names (SD_FLAT_TANGENT_FULL: the held workspace ends its Newton without the
 * converged point's Hessian, sd_branch_set_final_hessian); nev (at most 8) eigenvalues per point
 * where asked; Newton to |g|_2 < newton_tol. NULL on allocation failure. */
sd_flatinst *sd_flatinst_create(sd_model *md, sd_flat_tangent tangent, int nev, double newton_tol);
void sd_flatinst_free(sd_flatinst *fi);

/* Whether a step of the flat branch lost stability: lambda_min from lam_a (>= -tol) at its start to
 * lam_b (< -tol) at its end (tol = 0: a change of sign from >= 0 to < 0). */
static inline int sd_flat_lost_stability(double lam_a, double lam_b, double tol) { return lam_b < -tol && lam_a >= -tol; }

/* The step of the flat branch from a (flat state xa, lambda_min lam_a) to b (lambda_min lam_b): where
 * it lost stability (sd_flat_lost_stability with tol), the root of lambda_min in (a, b) by
 * sd_flat_branch_root into *ac, and the flat state there into x_root (3 nv; NULL: not kept), what
 * naming the point in a message: SD_OK. Where it did not lose stability, SD_RANGE_END (nothing
 * computed, *ac unchanged); SD_ERROR on failure (fb.err). */
sd_status sd_flatinst_crossing(sd_flatinst *fi, double a, double lam_a, double b, double lam_b, double tol, const double *xa,
                               const char *what, double *ac, double *x_root);

/* The states a walk passed: n of them at alphas alpha[0..n) (ascending from 1), x (n x 3 nv). */
typedef struct {
    int n, cap;
    double *alpha, *x;
} sd_flat_path;

/* Frees the arrays (the struct itself is the caller's) and zeroes it. */
void sd_flat_path_free(sd_flat_path *w);

/* The flat branch walked from alpha = 1 (Newton from x0, 3 nv) in steps a -> min(alpha_max, a + da),
 * lambda_min at each point, to the first step that loses stability (tol 0), whose root is alpha_c,f.
 * x1 (3 nv, or NULL) gets the flat state at alpha = 1; path (or NULL; zeroed by the caller) the state
 * at the start of every step taken, alpha = 1 first. Returns SD_OK with *acf = alpha_c,f and xc (3
 * nv) the flat state there (the full workspace's Hessian is its); SD_RANGE_END (*acf = NAN, xc
 * untouched) when the flat state stays stable up to alpha_max; SD_ERROR (fb.err). */
sd_status sd_flatinst_walk(sd_flatinst *fi, const double *x0, double da, double alpha_max, double *x1, double *xc, double *acf,
                           sd_flat_path *path);

/* The lowest mode at alpha_c,f (call right after sd_flatinst_walk: the full workspace's Hessian is
 * that of xc) into v (3 nv): the eigensolver's unit eigenvector, its sign and (in a degenerate
 * pair) its direction as the solver returned them, the frame's coordinates set to 0. Returns SD_OK,
 * or SD_ERROR (fb.err). */
sd_status sd_flatinst_lowest_mode(sd_flatinst *fi, const double *xc, double *v);

/* The critical mode at alpha_c,f as one well-defined direction (call right after sd_flatinst_walk),
 * from the 12 lowest modes of the full workspace's Hessian: with nmodes > 1 their spread over the
 * lowest nmodes (sd_modes_spread), else the lowest cluster's seed (sd_seed_select, SD_SEED_LOWEST,
 * candidates among the lowest 8). v (3 nv) has the frame's coordinates 0 and its largest coordinate
 * 1 in modulus; *used the modes it spans. Returns SD_OK, or SD_ERROR (fb.err). */
sd_status sd_flatinst_critical_mode(sd_flatinst *fi, const double *xc, const sd_rings *rings, int nmodes, double *v, int *used);

/* The stiffness v.H v / v.v of the direction v (3 nv) at the state x under md at its alpha: central
 * differences (step 1e-6) of the analytic gradient along v, over the coordinates md does not hold.
 * NAN on allocation failure. */
double sd_mode_stiffness(const sd_model *md, const double *x, const double *v);

/* The end above alpha = 1 of the branch through x1, an equilibrium at alpha = 1 of md with its bias
 * (energy.h), followed with only the frame held (the full workspace) by natural continuation in
 * steps da up to alpha_max: Newton from the tangent predictor; the first step that does not reach a
 * stable state near the predictor brackets the end, located by bisection to 1e-9 (each trial from
 * the last stable point's tangent predictor). The bisection resolves the fold of a small bias, a
 * tight turn between two nearly crossing branches that a step of the dome's arclength would step
 * across. Newton iterations are added to *newton_it. Returns SD_OK with *a_end; *fold = 1 if beyond
 * it Newton finds no equilibrium (a fold: the imperfect bifurcation's), 0 if it finds an unstable one
 * (the branch loses stability to another mode); *lam_end lambda_min at the last stable point (small at
 * a fold, ~sqrt of the distance to it; NAN if not computed). SD_RANGE_END when the branch stays stable
 * up to alpha_max, SD_ERROR when a tangent or Hessian fails (fb.err); *a_end = NAN then. */
sd_status sd_flatinst_biased_end(sd_flatinst *fi, const double *x1, double da, double alpha_max, double *a_end, double *lam_end, int *fold,
                                 long *newton_it);

#endif
