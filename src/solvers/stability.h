/* stability: the sparse Hessian of the total energy and its lowest eigenvalue.
 *
 * The Hessian is assembled term by term (the default, SD_HESS_LOCAL): the springs and the attraction
 * analytically, the bending energy star by star, each vertex star's analytic gradient differenced over
 * the star's own coordinates (about 6 (deg + 1) ~ 42 bending-gradient equivalents whatever the mesh
 * size). The alternative, SD_HESS_COLOURED, differences the whole gradient many columns at a time
 * (Curtis-Powell-Reid compression: every energy term couples only vertices within two edges of each
 * other, so vertices more than four edges apart can be displaced together and their columns read off
 * one pair of gradient evaluations; about 6 x (number of colours, ~70) gradient evaluations); it is the
 * reference the tests hold the default to. The result is symmetrised and stored as a band matrix in an
 * ordering of the vertices by x coordinate.
 *
 * The lowest eigenvalue: with sigma below the spectrum (found by trying banded Cholesky of
 * H - sigma I, LAPACK dpbtrf, and lowering sigma until it succeeds), the largest eigenvalues
 * mu of (H - sigma I)^-1 are found with ARPACK (dsaupd/dseupd, regular mode on the inverse),
 * lambda = sigma + 1/mu. A free disk has six exact zero modes (rigid translations and
 * rotations); lambda_min (the paper's quantity) includes them, so it is ~0 for any stable
 * shape; lambda_nonrigid is the lowest eigenvalue whose eigenvector lies mostly (>50%)
 * outside the rigid-motion subspace (found with the rigid modes deflated from the operator).
 * Coordinates the model's frame holds (md->fixed) are not degrees of freedom: the Hessian is
 * that of the free coordinates, and a clamped disk has no rigid modes (lambda_nonrigid =
 * lambda_min).
 */
#ifndef SD_STABILITY_H
#define SD_STABILITY_H

#include "energy.h"
#include "status.h"

typedef struct sd_hess sd_hess;

/* Workspace for the Hessian of models on mesh m (allocated once, reused per point). */
sd_hess *sd_hess_create(const sd_mesh *m);
void sd_hess_free(sd_hess *h);

/* How the Hessian is built. SD_HESS_LOCAL (the default): the springs and the attraction analytically,
 * the bending energy star by star, each star's analytic gradient differenced over its own coordinates
 * (about 6 (deg + 1) ~ 42 bending-gradient equivalents in all, whatever the mesh). SD_HESS_COLOURED:
 * the whole gradient differenced over the colour classes (~6 x 70 gradient evaluations), the
 * reference the tests hold the local one to. */
typedef enum { SD_HESS_LOCAL = 0, SD_HESS_COLOURED = 1 } sd_hess_method;
void sd_hess_set_method(sd_hess *h, sd_hess_method method);

/* Hessian at x (the method set by sd_hess_set_method) with difference step fd_step [R_out] (0 = default
 * 1e-4 l0; the coloured method, which differences the attraction too, at most 3e-3 sigma), over the
 * coordinates not fixed by md->fixed. Returns SD_OK, or SD_ERROR if the energy
 * is not finite near x. */
sd_status sd_hess_compute(sd_hess *h, const sd_model *md, const double *x, double fd_step);

/* The same with an explicit set of held coordinates (3 nv flags) instead of md->fixed; rigid modes
 * are still deflated by sd_hess_lowest when the model itself is free (md->fixed == NULL). */
sd_status sd_hess_compute_held(sd_hess *h, const sd_model *md, const double *x, double fd_step, const int *fixed);

/* Lowest eigenvalues of the last computed Hessian at positions x: lambda_min (all modes) and
 * lambda_nonrigid (rigid translations/rotations excluded). Either pointer may be NULL.
 * Returns SD_OK, or SD_ERROR if ARPACK or LAPACK failed (message in err). */
sd_status sd_hess_lowest(sd_hess *h, const double *x, double *lambda_min, double *lambda_nonrigid, char *err, size_t errlen);

/* The nev lowest eigenvalues (ascending) of the last computed Hessian, rigid modes deflated for a
 * free disk, and, if vec is not NULL, their unit eigenvectors (nev x 3 nv, original numbering,
 * held coordinates zero). Returns SD_OK, or SD_ERROR (message in err). */
sd_status sd_hess_lowest_modes(sd_hess *h, const double *x, int nev, double *lambda, double *vec, char *err, size_t errlen);
/* The same from the start vector start (3 nv, original numbering; NULL: the deterministic start of
 * sd_hess_lowest_modes), e.g. the last point's lowest mode along a branch: the Lanczos iteration
 * starts from it with a tenth of the deterministic start added (so that no symmetry of start keeps a
 * lower mode of another symmetry out) and keeps 2 max(nev + 1, 2) + 8 Lanczos vectors where
 * sd_hess_lowest_modes keeps that + 28 (12 against 32 for nev = 1). The eigenvalues agree with sd_hess_lowest_modes's to ARPACK's
 * tolerance (1e-9 relative on the shift-inverted eigenvalue). */
sd_status sd_hess_lowest_modes_from(sd_hess *h, const double *x, int nev, double *lambda, double *vec, const double *start, char *err, size_t errlen);

/* Linear solves with the last Hessian over its free coordinates (banded LU with partial pivoting,
 * LAPACK dgbtrf/dgbtrs, so indefinite Hessians of unstable branches are fine): b (3 nv, original
 * numbering) is overwritten by H^-1 b, held coordinates zero. The factor is made once per Hessian
 * (sd_hess_factor, or the first solve). Return SD_OK, or SD_ERROR if H is singular (or the solve
 * not finite). */
sd_status sd_hess_factor(sd_hess *h, char *err, size_t errlen);
sd_status sd_hess_solve(sd_hess *h, double *b, char *err, size_t errlen);
/* The determinant of the last Hessian over its free coordinates, det H = sign e^logabs, from the
 * banded LU (made if not yet): log |det| the sum of log |U_jj| less the held coordinates' diagonal,
 * sign from U's diagonal and the row exchanges (-1: an odd number of negative eigenvalues). The
 * ratio of two such determinants is the Kramers-Langer prefactor's. Returns SD_OK, or SD_ERROR
 * (singular: det = 0). */
sd_status sd_hess_logdet(sd_hess *h, double *logabs, int *sign, char *err, size_t errlen);
/* y = H x over the free coordinates (held coordinates of y zero). */
void sd_hess_apply(const sd_hess *h, const double *x, double *y);

/* Entry (i, j) of the last Hessian, in the original coordinate numbering (3*vertex + c). */
double sd_hess_get(const sd_hess *h, int i, int j);
int sd_hess_bandwidth(const sd_hess *h);
/* An upper bound of the largest eigenvalue of the last Hessian over its free coordinates: its
 * largest absolute row sum (Gershgorin). */
double sd_hess_gershgorin(const sd_hess *h);
int sd_hess_colours(const sd_hess *h);
/* Gradient evaluations of the last sd_hess_compute. */
long sd_hess_nfev(const sd_hess *h);

#endif
