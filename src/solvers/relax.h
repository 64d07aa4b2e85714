/* relax: static energy minimisation over all free coordinates, with seeded random kicks.
 *
 * The minimiser is limited-memory BFGS from liblbfgs (Okazaki's C port of Nocedal's L-BFGS,
 * Debian's liblbfgs-dev) with m = 10 corrections and a backtracking strong-Wolfe line search.
 * It stops when the Euclidean norm of the gradient over the free coordinates drops below
 * grad_tol (converged), after max_iter iterations, or when the line search can no longer
 * decrease the energy within floating-point rounding (reported apart from convergence, with
 * the gradient norm reached). We measured GSL's vector_bfgs2 on the same problems: it stalls
 * ("no progress") about ten times higher in |grad E| and needs twice the evaluations.
 */
#ifndef SD_RELAX_H
#define SD_RELAX_H

#include <gsl/gsl_rng.h>

#include "energy.h"
#include "status.h"

typedef struct {
    sd_status status;  /* SD_OK (converged), SD_NOT_CONVERGED (max_iter, or the rounding limit) or SD_ERROR */
    int rounding;      /* 1: SD_NOT_CONVERGED at the rounding limit (the line search no longer lowers the energy) */
    int iter;        /* iterations taken */
    long nfev;       /* energy + gradient evaluations */
    double gnorm;    /* final |grad E|_2 over free coordinates */
    double E;        /* final energy */
} sd_relax_info;

/* Minimise the model energy from x (3*nv, updated in place). fixed: NULL or 3*nv flags of
 * coordinates held fixed. Returns SD_OK (|grad E| < grad_tol), SD_NOT_CONVERGED (max_iter reached,
 * or the rounding limit: info->rounding) or SD_ERROR (energy not finite, out of memory); also in
 * info->status. */
sd_status sd_relax(const sd_model *md, double *x, const int *fixed, double grad_tol, int max_iter, sd_relax_info *info);

/* Random kick: every free vertex moves by a vector drawn uniformly from the ball |delta| <= delta_max. */
void sd_kick(double *x, int nv, double delta_max, gsl_rng *rng, const int *fixed);

/* How the minimisation stopped, for messages: "converged", "max_iter reached", "rounding limit" or "error". */
const char *sd_relax_stop_name(const sd_relax_info *info);

/* The rounding floor of a minimisation: the |grad E| below which a line search on the energy
 * cannot tell a decrease from rounding,
 *     g_floor = sqrt(2 lam_max eps sum_t |E_t|),
 * the gradient at which the best step along it, g^2 / (2 lam_max), lowers the energy by its
 * rounding eps sum_t |E_t| (eps the double precision, E_t the energy's terms at the state,
 * lam_max an upper bound of the Hessian's largest eigenvalue, sd_hess_gershgorin). L-BFGS at its
 * rounding limit ends within a few times of it on fig 5's disk (1.6 to 6 times from kicked flat
 * states at n_B = 24 to 120, below it from relaxed domes: test_rounding_floor). Where the energy
 * vanishes (the unswollen disk) L-BFGS stops far above this floor: its scale does not see the
 * rounding of terms evaluated as differences of O(1) quantities (the angle sums). */
double sd_relax_floor(const double parts[SD_NTERMS], double lam_max);
/* A minimisation that ends at the rounding limit with |grad E| below SD_RELAX_FLOOR_FACTOR times
 * its floor has gone as far as double precision takes it. */
#define SD_RELAX_FLOOR_FACTOR 10.0

#endif
