/* stokes: the Rotne-Prager mobility of equal beads (radius a, viscosity eta) and the flow field.
 *
 *   v_i = f_i/(6 pi eta a) + sum_{j != i} M(r_ij) f_j,
 *   M(r) = 1/(6 pi eta a) [ (3a/(4r)) (I + r^ r^) + c (a^3/r^3) (I - 3 r^ r^) ]
 *
 * c = 1/2 is the standard Rotne-Prager(-Yamakawa) mobility of two equal spheres ("rpy"); for
 * overlapping beads (r < 2a) it switches to Yamakawa's regularised form
 *   M(r) = 1/(6 pi eta a) [ (1 - 9r/(32a)) I + (3r/(32a)) r^ r^ ],
 * which keeps the mobility positive definite. c = 1/4 is the pair term as printed in the paper's
 * eq. v_rotne_prager ("paper"): it is the flow around one translating sphere, and loses positive
 * definiteness for overlapping beads, so overlaps are refused with that choice. The flow field
 * (eq. u_rotne_prager) uses c = 1/4 at field points outside the beads, for either choice
 * (model choice 13, docs/model-choices.md).
 *
 * The products are matrix-free symmetric pair sums over i < j in structure-of-arrays form, four rows
 * at a time so the inner loop vectorises, multithreaded with OpenMP (one accumulation buffer per
 * thread, the triangle split evenly).
 */
#ifndef SD_STOKES_H
#define SD_STOKES_H

#include <stddef.h>

typedef enum { SD_MOB_RPY = 0, SD_MOB_PAPER = 1 } sd_mobility;

typedef struct {
    double a, eta;      /* bead radius [R_out], viscosity (1 in our units) */
    sd_mobility kind;
    int nthreads;
} sd_stokes;

/* Workspace for n beads (SoA copies, per-thread buffers). */
typedef struct sd_stokes_ws sd_stokes_ws;
sd_stokes_ws *sd_stokes_ws_create(int n, int nthreads);
void sd_stokes_ws_free(sd_stokes_ws *w);

/* v = M f for beads at x (3n, interleaved). Returns 0, or 1 if two beads overlap (r < 2a) under
 * SD_MOB_PAPER (v is then not a valid result). */
int sd_stokes_apply(const sd_stokes *s, sd_stokes_ws *w, int n, const double *x, const double *f, double *v);
/* Rows `rows` (nr bead indices) of M f only: v gets 3 nr entries. O(nr n); w (created for >= n beads) holds copies. */
void sd_stokes_apply_rows(const sd_stokes *s, sd_stokes_ws *w, int n, const double *x, const double *f, int nr, const int *rows, double *v);
/* The 3x3 block M(r_i - r_j) (i != j) or the self block (i == j, pass r = NULL). */
void sd_stokes_pair(const sd_stokes *s, const double *r, double *B);
/* The assembled 3n x 3n matrix, row-major (for tests and small systems). */
void sd_stokes_matrix(const sd_stokes *s, int n, const double *x, double *M);
/* Fluid velocity at np points p (3np) from forces f on the beads (eq. u_rotne_prager, c = 1/4);
 * a point inside a bead (|p - x_j| < a) gets that bead's regularised self term. */
void sd_stokes_flow(const sd_stokes *s, int n, const double *x, const double *f, int np, const double *p, double *u);
/* Legendre projections of the radial flow on the sphere |p - c0| = r (axis z):
 *     c_l(r) = (2l+1)/(4 pi) \int u_r P_l(cos theta) dOmega,  l = 0, 1, 2,
 * by 24-point Gauss-Legendre in cos(theta) and 32 points in phi. A force F along z gives
 * c_1 = F/(4 pi eta r); forces +-F z at z = +-d (a force dipole) give c_2 = F d/(2 pi eta r^2),
 * positive when the forces point away from each other (a pusher). */
void sd_stokes_legendre(const sd_stokes *s, int n, const double *x, const double *f, const double *c0, double r, double c[3]);
/* Force-free kinematics of a prescribed deformation: beads at x (3n, the shape at the middle of
 * the step) change shape by dx (3n); the rigid translation that keeps the total force zero is
 *     dZ = -S^-1 1^T M^-1 dx,  S = 1^T M^-1 1.
 * Below 2048 unknowns (3n) M is assembled and factored (Cholesky, O(n^3)) at every call. From 2048
 * on, the three solutions M^-1 1 are found by preconditioned conjugate gradients to a residual of
 * 1e-13 (stokes.c: rt_iterative), with the factor of an earlier call of the same thread as the
 * preconditioner and that call's solutions as the start, the factor renewed when the iteration
 * slows; a result then depends on the calls before it at that tolerance, not bit for bit.
 * Adding any uniform vector to dx changes dZ by minus that vector: the lab motion does not depend
 * on the reference point of the relative coordinates. Returns 0, or non-zero (message in err) if
 * M is not positive definite. */
int sd_stokes_rigid_translation(const sd_stokes *s, int n, const double *x, const double *dx, double *dZ, char *err, size_t errlen);
/* The same rigid translation with the iteration at every size: below 2048 unknowns the three solutions
 * M^-1 1 are found by conjugate gradients with matrix-free products (sd_stokes_apply; M is assembled,
 * O(n^2), only to factor the preconditioner), to the residual of 1e-13, preconditioned by the Cholesky factor of an
 * earlier call of the same thread in single precision and started from its solutions, the factor
 * renewed when the iteration needs more than 4 iterations or does not converge in 16 (the first call,
 * and a call after sd_stokes_rigid_translation's direct solve, factor at once; where the iteration
 * fails with a fresh factor, the direct solve in double precision). Along a sequence of nearby
 * shapes (a branch's chords) most calls need no factorisation. The result agrees with
 * sd_stokes_rigid_translation's to that residual times the condition of M (test_stokes.c:
 * test_rigid_translation_warm), and depends on the calls before it at that level. From 2048
 * unknowns on it is sd_stokes_rigid_translation. Shares that function's per-thread state (stats,
 * sd_stokes_rt_get/set). */
int sd_stokes_rigid_translation_warm(const sd_stokes *s, int n, const double *x, const double *dx, double *dZ, char *err, size_t errlen);
/* The calling thread's iterative rigid translations so far: solves, CG iterations, factorisations. */
void sd_stokes_rt_stats(long *solves, long *iterations, long *factorisations);
/* The calling thread's iterative state for n beads, for a checkpoint: flags[0] whether it holds a
 * preconditioner for 3n unknowns (0: none; 1: a double precision factor; 2: a single precision one,
 * sd_stokes_rigid_translation_warm's; then xf, 3n, the shape it was factored at and w, 9n, the last
 * solutions are copied out), flags[1] whether it is to be renewed. sd_stokes_rt_set makes that state
 * again (the factor of that precision computed at xf, a double one on the run's threads), so that a
 * resumed run solves as the uninterrupted one did.
 * Returns 0, or non-zero (message in err). */
void sd_stokes_rt_get(int n, double *xf, double *w, int flags[2]);
int sd_stokes_rt_set(const sd_stokes *s, int n, const double *xf, const double *w, const int flags[2], char *err, size_t errlen);

/* Dense systems of this many unknowns or more (n_B of about 85 and up) run their OpenBLAS
 * factorisations and products on the run's threads (OpenBLAS has one thread otherwise, src/main.c:
 * below this size a second thread only waited), and the rigid translation above is iterative. */
enum { SD_DENSE_LARGE_N = 2048 };

/* Inverse of a 3x3 matrix (row-major). */
void sd_inv3(const double *A, double *Ai);

/* Smallest distance between two beads. */
double sd_stokes_min_distance(int n, const double *x);

#endif
