/* kramers: the states that thermal snapping of the framed disk passes, and the Kramers-Langer rates
 * over its hysteresis band.
 *
 * Inside the band (alpha_c3,f, alpha_c,f) three equilibria coexist at every alpha: the stable flat
 * state x_f, the stable dome x_d and between them the saddle x_u (one negative Hessian eigenvalue)
 * on the branch born at alpha_c,f that folds at alpha_c3,f into the dome. The overdamped dynamics of
 * brownian.h escapes from a well over the saddle at the harmonic (Kramers-Langer) rate
 *     k = (mu_u / 2 pi) sqrt(det H_well / |det H_u|) exp(-Delta E / k_BT),
 * with Delta E = E_u - E_well, det over the free coordinates (the frame held: the framed disk has no
 * other zero mode than the frame's translation, which the shape's dynamics does not feel), and mu_u
 * the growth rate of the saddle's unstable mode under the constrained mobility (sd_bd_growth_rates:
 * the only place the fluid enters). It holds for Delta E >> k_BT.
 *
 * The band is found once: the flat branch walked from alpha = 1 in steps (swim.alpha_max - 1) /
 * swim.steps to its instability alpha_c,f (Brent on lambda_min; flatinst.h), the branch born there
 * reached by one pseudo-arclength step along the critical mode on the side where alpha falls, and
 * followed by pseudo-arclength steps (from 1e-5 R up to a tenth of the walk's step) through its fold alpha_c3,f and back up the
 * dome past alpha_c,f; every point is kept. The states at any alpha of the band are then Newton
 * solutions from the nearest kept point of the right stability (tangent predictor), each checked
 * (flat and dome stable, the saddle with one negative eigenvalue).
 *
 * Units: as energy.h and swim.h (energies k_out R^2, rates 1 / (eta R / k_out)).
 */
#ifndef SD_KRAMERS_H
#define SD_KRAMERS_H

#include <stddef.h>
#include "mesh.h"
#include "stokes.h"
#include "swim.h"

typedef struct sd_kl sd_kl;

/* What the band is made from: the swimmer and its model, and the scene's numbers it needs. */
typedef struct {
    const sd_mesh *m;
    sd_model *md;           /* the swimmer's model (its alpha is changed by every call) */
    sd_swimmer *sw;
    const sd_stokes *st;    /* the beads, for the growth rates' mobilities */
    double alpha_max;       /* swim.alpha_max: the flat branch's walk ends there */
    int steps;              /* swim.steps: the walk's step is (alpha_max - 1) / steps */
    double newton_tol;      /* continuation.newton_tol */
} sd_kl_input;

/* The band of the swimmer in->sw (the input is copied). NULL with a message when the flat state
 * stays stable up to swim.alpha_max, or when the branch born at alpha_c,f does not turn back (a
 * supercritical bifurcation: no band, nothing to escape from). */
sd_kl *sd_kl_create(const sd_kl_input *in, char *err, size_t errlen);
void sd_kl_free(sd_kl *k);
double sd_kl_alpha_cf(const sd_kl *k);   /* alpha_c,f: the flat state's instability */
double sd_kl_alpha_fold(const sd_kl *k); /* alpha_c3,f: the fold, where the dome ends */
long sd_kl_hessians(const sd_kl *k);     /* Hessians computed so far */
/* The flat state at alpha_c,f into xc and its lowest mode (the eigensolver's unit vector, the frame's
 * coordinates 0) into phi (3 nv each). */
void sd_kl_critical_state(const sd_kl *k, double *xc, double *phi);
/* The located fold's state (the kept point at alpha_c3,f) into x (3 nv). */
void sd_kl_fold_state(const sd_kl *k, double *x);
/* The band's flat (z and frame held) and full workspaces: their Hessians carry from one sd_kl_at to
 * the next (Newton's chord), what a resumed run restores (sd_branch_hessian_point). */
void sd_kl_branches(sd_kl *k, struct sd_branch **bf, struct sd_branch **bd);

/* The three states at one alpha and what the rates need. */
typedef struct {
    double alpha;
    double E[3];        /* energies of the flat state, the saddle, the dome [k_out R^2] */
    double logdet[3];   /* log |det H| over the free coordinates */
    double lam[3];      /* the lowest Hessian eigenvalue of each (the saddle's is its negative one) [k_out] */
    double lam2_u;      /* the saddle's second eigenvalue (> 0: one unstable mode) [k_out] */
    double dz[3];       /* shape heights [R] */
    double mu_u[2];     /* the saddle's growth rate: hydrodynamic, free-draining [1 / (eta R / k_out)] */
} sd_kl_point;

/* The states at alpha (inside the band) into x (3 x 3 nv: flat, saddle, dome; NULL: not kept) and pt.
 * Returns SD_OK; SD_RANGE_END (alpha outside the band: no saddle there); SD_NOT_CONVERGED (a Newton
 * solve that did not converge) or the flat state's code (sd_flat_branch_at); SD_ERROR (a state of
 * the wrong stability or order, a failed Hessian or growth rate); a message in err. */
sd_status sd_kl_at(sd_kl *k, double alpha, sd_kl_point *pt, double *x, char *err, size_t errlen);

/* The Kramers-Langer prefactor k0 = mu_u / 2 pi sqrt(det H_well / |det H_u|) out of the flat state
 * (well 0) or the dome (well 2) with mobility mob (0 hydrodynamic, 1 free-draining). */
double sd_kl_prefactor(const sd_kl_point *pt, int well, int mob);

#endif
