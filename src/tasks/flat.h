/* flat: the flat state of a scene's disk and its stability threshold.
 *
 * The flat state at swelling alpha is the disk relaxed in its plane (z = 0 held; at the flat state
 * the out-of-plane block of the Hessian decouples exactly from the in-plane one); its stability is
 * the lowest eigenvalue of that block (rigid modes excluded for a free disk). The threshold is the
 * alpha where it crosses zero, by Brent's method: alpha_c,e (swelling) or alpha_c,h (shrinking) of the
 * free disk, alpha_c,f of the framed one. Used by the critical task (fig 6) and by both sweep methods
 * (the thresholds their results are compared with).
 */
#ifndef SD_FLAT_H
#define SD_FLAT_H

#include <stddef.h>
#include "energy.h"
#include "mesh.h"
#include "scene.h"

/* The scene's model on mesh m with these materials (k_in/k_out, gamma_FvK, kappa convention): the
 * swelling pattern and, for a framed disk, the frame and its attraction. NULL on allocation failure. */
sd_model *sd_scene_model(const sd_mesh *m, const sd_params *p, double k_ratio, double gamma, int kin);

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
