/* tasks: what a scene's `task` key runs. Each task reads its parameters from the scene,
 * writes its series and derived numbers (the /results group) into an open HDF5 file, and
 * reports progress. Returns 0, or non-zero with a message in err (nothing is committed then).
 *
 *  sweep    quasi-static alpha sweeps of the free two-material disk (fig 5): from the flat disk
 *           at alpha = 1 up to alpha_max and back down to 1 (legs e_up, e_down), and from 1 down
 *           to alpha_min and back up (legs h_down, h_up); a kick and a minimisation at each point,
 *           energies, height and lowest Hessian eigenvalues recorded. The two directions run in
 *           parallel (two OpenMP threads, one RNG stream each, so results do not depend on the
 *           thread count).
 *  critical alpha_c,e of the flat state (fig 6): the alpha at which the lowest non-rigid Hessian
 *           eigenvalue of the flat, in-plane relaxed disk crosses zero, by Brent's method.
 */
#ifndef SD_TASKS_H
#define SD_TASKS_H

#include <stddef.h>
#include "io.h"
#include "progress.h"
#include "scene.h"
#include "energy.h"
#include "swim.h"

int sd_task_sweep(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
/* The sweep with sweep.method = "continuation" (task_sweep_cont.c): every equilibrium branch,
 * stable and unstable (group continuation), the bifurcation points and folds, the energy barriers
 * (group barrier). Called by sd_task_sweep. */
int sd_task_sweep_cont(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
int sd_task_swim(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
int sd_task_beads9(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
/* The framed disk of the scene as a swimmer: mesh, model (frame, attraction, swelling mode) and
 * beads; on failure everything made so far is left in *m, *md, *sw for the caller to free. */
int sd_swim_setup(const sd_params *p, int nthreads, sd_mesh **m, sd_model **md, sd_swimmer **sw, sd_stokes *st, char *err, size_t errlen);
/* One quasi-static alpha step of the swimming disk (task_swim.c): the shape was xprev before the
 * kick; minimise; if some bead moves more than swim.snap_jump it is a snap, integrated by RKF45
 * (obs, if not NULL, sees every integrator step); otherwise force-free kinematics along the
 * straight path. xnew gets the new equilibrium. nsnap counts snaps. */
int sd_qs_step(sd_swimmer *sw, sd_model *md, const sd_params *p, const double *xprev, double *xnew, sd_relax_dyn_info *inf,
               int *nsnap, sd_relax_observer obs, void *ctx, char *err, size_t errlen);
int sd_task_flow(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);
int sd_task_critical(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen);

/* The flat-state stability function used by `critical`: lowest non-rigid Hessian eigenvalue of
 * the disk relaxed in-plane (z = 0 held) at swelling alpha. x (3 nv) is the warm start and
 * receives the relaxed flat state. Returns 0 or non-zero with err. */
int sd_flat_lambda(sd_model *md, double alpha, double *x, double grad_tol, int max_iter, double *lambda,
                   char *err, size_t errlen);

/* The flat state's threshold for one material: the root of sd_flat_lambda between alpha = 1 and
 * a_end (a_end > 1: swelling side alpha_c,e; a_end < 1: shrinking side alpha_c,h), to the
 * absolute tolerance p->crit_tol; relaxation settings from p. *nfeval counts stability
 * evaluations. Returns 0 and *ac, or non-zero with err. */
int sd_critical_alpha(const sd_mesh *m, const sd_params *p, double k_ratio, double gamma_FvK, int kappa_from_in,
                      double a_end, double *ac, int *nfeval, char *err, size_t errlen);

#endif
