/* branch: equilibrium branches x*(alpha) of a model, followed by continuation.
 *
 * An equilibrium solves g(x; alpha) = grad_x E(x; alpha) = 0 over the free coordinates (those the
 * workspace does not hold). Between bifurcations the solutions form smooth curves; this room
 * follows them:
 *   - Newton at fixed alpha:  H dx = -g  (H the banded Hessian of stability.h,
 *     solved by banded LU, so unstable branches are fine);
 *   - the natural tangent dx/dalpha = -H^-1 g_alpha (g_alpha = dg/dalpha at fixed x, by central
 *     differences in alpha);
 *   - pseudo-arclength steps in y = (x, alpha) with the metric <dy, dy'> = w dx.dx' + dalpha dalpha',
 *     which pass folds (dalpha/ds = 0): predictor y + ds t, corrector Newton on
 *         g(x, alpha) = 0,   w t_x.(x - x_p) + t_alpha (alpha - alpha_p) = ds,
 *     solved with the bordered system by block elimination (two solves with H);
 *   - stability from the lowest eigenvalues of H (ARPACK, stability.h) at every point.
 * Rigid modes: a clamped disk has none; for a free disk hold a gauge (three vertices' coordinates)
 * through the held flags.
 *
 * Units: as energy.h (x in R_out, g in k_out R_out).
 */
#ifndef SD_BRANCH_H
#define SD_BRANCH_H

#include "energy.h"
#include "stability.h"
#include "status.h"

typedef struct sd_branch sd_branch;

/* A workspace for model md (not owned; its alpha is changed by every call) with the coordinates
 * held flagged in held (3 nv; copied; NULL = md->fixed). NULL on allocation failure. */
sd_branch *sd_branch_create(sd_model *md, const int *held);
void sd_branch_free(sd_branch *b);
/* Change the held set (3 nv flags, copied; NULL = md->fixed). */
void sd_branch_hold(sd_branch *b, const int *held);
/* Whether Newton (sd_branch_newton) ends with the Hessian of its converged point (1, the default)
 * or leaves the chord Hessian it iterated with (0: cheaper when the caller needs no tangent or
 * eigenvalue from this workspace at that point). */
void sd_branch_set_final_hessian(sd_branch *b, int on);
/* The metric weight w of the x part in pseudo-arclength steps (default 1/nv). */
void sd_branch_set_weight(sd_branch *b, double w);
/* The metric weight in use. */
double sd_branch_weight(const sd_branch *b);
/* The model (not owned) and the held flags (3 nv) of the workspace. */
sd_model *sd_branch_model(const sd_branch *b);
const int *sd_branch_held(const sd_branch *b);
/* The gradient of E at (x, alpha) over the free coordinates into g (3 nv, held entries zero; md's
 * alpha is left at alpha): returns |g|_2, or INFINITY where the energy is not finite. */
double sd_branch_grad(sd_branch *b, double alpha, const double *x, double *g);
/* The Hessian workspace (the Hessian of the last point computed, over the free coordinates). */
sd_hess *sd_branch_hess(sd_branch *b);
/* The point whose Hessian the workspace holds (factored): returns 1 with its alpha and x (3 nv), or
 * 0 (none yet). The Hessian is a function of that point (and of the held set), so sd_branch_hessian
 * there gives a workspace the same Hessian again: what a resumed run restores. */
int sd_branch_hessian_point(const sd_branch *b, double *alpha, double *x);

typedef struct {
    int iter;          /* Newton iterations of the last call */
    int hessians;      /* Hessians computed by the last call */
    double gnorm;      /* final |g|_2 over the free coordinates */
} sd_newton_info;

/* Newton at fixed alpha from x (updated): converged when |g|_2 < tol within maxit iterations.
 * Each step goes as far along the Newton direction as |g| falls (a backtracking line search from
 * the full step); the Hessian of the last point serves while each step reduces |g| tenfold, and is
 * recomputed at the iterate when it does not, or when it gives no descent. Returns SD_OK
 * (converged), SD_NOT_CONVERGED (no descent even with the iterate's own Hessian, or maxit reached;
 * x is the best iterate) or SD_ERROR (energy not finite, singular Hessian; message in err). On
 * return the workspace's Hessian is that of x (unless sd_branch_set_final_hessian turned it off). */
sd_status sd_branch_newton(sd_branch *b, double alpha, double *x, double tol, int maxit, sd_newton_info *info, char *err, size_t errlen);

/* g_alpha = dg/dalpha at fixed x (central difference, step 1e-6), free coordinates only. */
void sd_branch_galpha(sd_branch *b, double alpha, const double *x, double *ga);

/* The natural tangent dx/dalpha at the equilibrium x, with the workspace's current Hessian (call
 * after sd_branch_newton at the same point). Returns SD_OK, or SD_ERROR (singular H). */
sd_status sd_branch_tangent(sd_branch *b, double alpha, const double *x, double *t, char *err, size_t errlen);

/* A point of a branch: alpha, x (3 nv), the unit tangent (tx 3 nv, ta) in the metric, oriented
 * along the direction of travel. The arrays are the caller's. */
typedef struct {
    double alpha, ta;
    double *x, *tx;
} sd_bpoint;

/* The unit tangent at the equilibrium p (the workspace's Hessian must be that of p->x), oriented
 * so that its alpha component has the sign of dir (dir = +1 or -1) when dir != 0, else so that it
 * agrees with prev's (prev must not be NULL then). Returns SD_OK, or SD_ERROR. */
sd_status sd_branch_orient(sd_branch *b, sd_bpoint *p, const sd_bpoint *prev, int dir, char *err, size_t errlen);

/* One pseudo-arclength step of length ds from p to q (q's arrays are filled; q may not alias p):
 * tangent predictor, chord-Newton corrector on the bordered system to |g|_2 < tol, each step
 * globalised by the line search on |(g, N)| as in sd_branch_newton (the Hessian is refreshed when
 * the residual does not fall tenfold per iteration or gives no descent), and q's unit tangent
 * oriented along p's. Returns SD_OK, SD_NOT_CONVERGED (try a smaller ds) or SD_ERROR. On return the
 * workspace's Hessian is that of q. */
sd_status sd_branch_arc_step(sd_branch *b, const sd_bpoint *p, double ds, sd_bpoint *q, double tol, sd_newton_info *info,
                             char *err, size_t errlen);

/* Compute (and factor) the workspace's Hessian at x. Returns SD_OK, or SD_ERROR. */
sd_status sd_branch_hessian(sd_branch *b, double alpha, const double *x, char *err, size_t errlen);

/* The cosine of the angle between the unit tangents of p and q, in the metric. */
double sd_branch_tangent_cos(const sd_branch *b, const sd_bpoint *p, const sd_bpoint *q);

/* The nev lowest eigenvalues (ascending) of the Hessian at x, and optionally their eigenvectors
 * (nev x 3 nv). Computes the Hessian at x. Returns SD_OK, or SD_ERROR. */
sd_status sd_branch_modes(sd_branch *b, double alpha, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen);

/* The same with the workspace's current Hessian (no recomputation). */
sd_status sd_branch_modes_current(sd_branch *b, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen);
/* The same from a start vector (stability.h: sd_hess_lowest_modes_from; NULL: as sd_branch_modes_current). */
sd_status sd_branch_modes_current_from(sd_branch *b, const double *x, int nev, double *lambda, double *vec, const double *start, char *err, size_t errlen);

/* Locate a fold between p (before, ta of the direction of travel) and the step ds_hi that passed it
 * (the tangent's alpha component changed sign): bisection on the step length from p until the
 * alpha of two bracketing points agree to alpha_tol. q receives the fold point. Returns SD_OK, or
 * the failed arc step's SD_NOT_CONVERGED or SD_ERROR. */
sd_status sd_branch_fold(sd_branch *b, const sd_bpoint *p, double ds_hi, sd_bpoint *q, double tol, double alpha_tol,
                         char *err, size_t errlen);

/* How sd_branch_follow_step treats a turn of the tangent at a fold (its alpha component changes sign
 * within one step): refuse it like any sharp turn, accept it once the step is below 1e-3 ds when the
 * component changes sign either way, or only when it turns positive (a branch followed towards
 * decreasing alpha, whose fold is then located by sd_branch_fold). */
typedef enum { SD_FOLD_TURN_REFUSE = 0, SD_FOLD_TURN_ANY = 1, SD_FOLD_TURN_TO_POSITIVE = 2 } sd_fold_turn;

/* The turn limit of a followed branch, as the cosine sd_branch_follow_step takes: a step is refused
 * when the tangent turns by more than theta_max = min(0.25, 10 / n) rad, n the alpha grid steps
 * over the branch's range (swim.steps; the sweep's range over sweep.d_alpha). The limit is
 * proportional to the grid step, so that a finer grid follows a curved branch as finely: every
 * chord of the swimming disk's polygon is short or nearly straight and its kinematic rule keeps its
 * order in the step, and a finer sweep samples its branches more densely. */
double sd_branch_turn_cos(double n);

/* One accepted pseudo-arclength step from p into q, refusing and halving: the step *h is tried, and
 * halved (the Hessian recomputed at p) while the corrector does not converge or the tangent turns by
 * more than acos(cmin) (unless fold_turn accepts a fold's turn), down to 1e-6 ds. *h is the length
 * taken, *info the last arc step's corrector; Newton iterations and Hessians are added to *newton_it
 * and *hessians. Returns SD_OK, or SD_NOT_CONVERGED (the step shrank below 1e-6 ds) or SD_ERROR
 * (message in err). */
sd_status sd_branch_follow_step(sd_branch *b, const sd_bpoint *p, double *h, double ds, double cmin, sd_fold_turn fold_turn, sd_bpoint *q,
                                double tol, sd_newton_info *info, long *newton_it, long *hessians, char *err, size_t errlen);

/* The flat branch: the in-plane equilibria x*(alpha) (z = 0, an exact solution by mirror symmetry)
 * of a disk, followed in alpha by the tangent predictor x + (alpha - alpha_prev) t and Newton with z
 * held, with the lowest eigenvalues of the full Hessian at each point; and the point where the
 * lowest of them crosses zero. The caller fills the fields; the counters add up the work. */
typedef struct {
    sd_branch *held;    /* z (and the frame) held: Newton */
    sd_branch *full;    /* only the frame held: the eigenvalues */
    sd_branch *tangent; /* held or full: whose Hessian gives the predictor's tangent (at a flat state both
                         * give the same in-plane tangent, to rounding) */
    int nev;            /* eigenvalues per point, at most 8 */
    double newton_tol;  /* |g|_2 below which Newton has converged (40 iterations at most) */
    double *t;          /* 3 nv scratch for the tangent */
    long newton_it, hessians;
    char err[512];      /* the message of the last failure */
} sd_flat_branch;

/* The flat state at alpha from the one at alpha_prev in x (x is updated; alpha = alpha_prev: Newton
 * alone); lam (nev, or NULL: not computed) its lowest eigenvalues. Where Newton does not converge
 * from the predictor, the step is halved (down to 1/64), and where that fails too the flat branch
 * is followed by pseudo-arclength steps with z held, which reach alpha or stop at a fold of the
 * in-plane problem (f->err then names the fold and the mesh's most compressed triangle there).
 * Returns SD_OK; SD_FOLD (that fold of the in-plane problem: no flat state at alpha); or
 * SD_NOT_CONVERGED or SD_ERROR (f->err). */
sd_status sd_flat_branch_at(sd_flat_branch *f, double alpha_prev, double alpha, double *x, double *lam);

/* The root of lambda_min(alpha) of the flat state in (a_lo, a_hi) (either order; x_lo the flat state
 * at a_lo) by Brent's method to 1e-11. With x_root, the flat state at the root itself is left there
 * (and the full workspace's Hessian is its). what names the point in a message. Returns SD_OK, or
 * the code of the flat state that failed (sd_flat_branch_at), SD_ERROR where lambda_min does not
 * change sign in the interval (f->err). */
sd_status sd_flat_branch_root(sd_flat_branch *f, double a_lo, double a_hi, const double *x_lo, const char *what, double *ac, double *x_root);

#endif
