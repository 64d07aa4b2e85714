/* swim: Stokesian dynamics of the framed disk in a viscous fluid (paper section "Hydrodynamics").
 *
 * Beads of radius a sit on every vertex; bead velocities follow from the forces through the
 * Rotne-Prager mobility (stokes.h). The frame (the vertices the model holds, md->fixed) is one
 * rigid body that translates with velocity U (rotations ignored, as in the paper): the disk is
 * computed in the frame's co-moving coordinates x_rel = x - Z, and at every instant the
 * constraint forces lambda_b on the frame beads are the ones that make all frame beads move with
 * U while the frame as a whole feels the force F_Z = -sum_free f_i (the reaction to everything the
 * disk and the attraction do), so the swimmer is force-free (rigid-multiblob formulation,
 * model choice 6 of docs/model-choices.md):
 *     M_BB lambda + M_BF f_F = U 1,   1^T lambda = F_Z
 *   => U = S^-1 (F_Z + G^T w),  lambda = G U - M_BB^-1 w,  G = M_BB^-1 1, S = 1^T G, w = M_BF f_F.
 * M_BB is constant (the frame is rigid), so its Cholesky factor is computed once.
 *
 * Units: lengths R_out, forces k_out R_out, viscosity eta = 1, so time is in eta R_out / k_out.
 */
#ifndef SD_SWIM_H
#define SD_SWIM_H

#include "energy.h"
#include "stokes.h"
#include "progress.h"
#include "status.h"

typedef struct sd_swimmer sd_swimmer;

/* Where long snaps report how far they are (the run's progress line; NULL: silent). */
void sd_swimmer_set_progress(sd_swimmer *sw, sd_progress *pr);

typedef enum { SD_INT_EULER = 0, SD_INT_RKF45 = 1 } sd_integrator;

/* A swimmer for model md (must have a frame) with beads of the given mobility. Positions start
 * from the flat reference mesh, frame at the origin. NULL on failure (message in err). */
sd_swimmer *sd_swimmer_create(const sd_model *md, const sd_stokes *st, char *err, size_t errlen);
void sd_swimmer_free(sd_swimmer *sw);

/* Velocities at the current state: vrel (3 nv; zero on frame beads) and U (3). Also the bead
 * forces used (3 nv, frame beads get lambda) and the largest violation of the frame constraint
 * |v_b - U| (for tests). Returns SD_OK, or SD_ERROR if the energy is not finite or (the energy
 * finite) beads overlap under the printed mobility. */
sd_status sd_swimmer_velocity(sd_swimmer *sw, double *vrel, double *U, double *f_all, double *cons_err);

typedef struct {
    double t;          /* hydrodynamic time spent [eta R / k_out] */
    long steps;        /* integrator steps */
    long products;     /* mobility products */
    double force_sum;  /* final sum_i |f_i| over free beads */
    int unconverged;   /* quasi-static steps: minimisations that stopped above relax.grad_tol */
    double worst_g;    /* and their largest residual |grad E| */
} sd_relax_dyn_info;

/* Run the overdamped dynamics until sum_i |f_i| < force_tol (free beads), at most max_steps.
 * Euler uses the fixed step dt; RKF45 adapts its step to the error tolerance rk_tol (dt = first
 * step). Returns SD_OK (relaxed); SD_ERROR on a blow-up (non-finite state, displacement per step
 * above l0/4, energy rising under Euler), a state the energy or the mobility refuses, or no memory;
 * SD_NOT_CONVERGED after max_steps (the state is then wherever the dynamics got to); a message in
 * err. */
sd_status sd_swimmer_relax(sd_swimmer *sw, sd_integrator integ, double dt, double rk_tol, double force_tol, long max_steps,
                     sd_relax_dyn_info *info, char *err, size_t errlen);

/* The same, calling obs(ctx, sw, t, vrel, U) at every integrator step (t the hydrodynamic time
 * since the start, vrel and U the velocities of the current state, as sd_swimmer_velocity). */
typedef void (*sd_relax_observer)(void *ctx, const sd_swimmer *sw, double t, const double *vrel, const double *U);
sd_status sd_swimmer_relax_observed(sd_swimmer *sw, sd_integrator integ, double dt, double rk_tol, double force_tol, long max_steps,
                              sd_relax_dyn_info *info, sd_relax_observer obs, void *ctx, char *err, size_t errlen);

/* Quasi-static step: move the co-moving shape to xr_new (frame beads unchanged) along the straight
 * line from the current shape, and translate the swimmer as force-freeness demands:
 *     dZ = -S^-1 1^T M^-1 dx,  S = 1^T M^-1 1,
 * with M assembled at the midpoint of each of nsub equal sub-steps (midpoint rule, error
 * O(|dx|^3) per sub-step). Returns SD_OK, or SD_ERROR if M is not positive definite. The CoM moves
 * by the mean of dx plus dZ. */
sd_status sd_swimmer_shape_step(sd_swimmer *sw, const double *xr_new, int nsub, char *err, size_t errlen);
/* Whether shape steps solve for the rigid translation by sd_stokes_rigid_translation_warm (1:
 * conjugate gradients preconditioned by an earlier factor at every size, stokes.h) or by
 * sd_stokes_rigid_translation (0, the default: a direct solve below 2048 unknowns). */
void sd_swimmer_set_rigid_warm(sd_swimmer *sw, int warm);
/* The co-moving positions (3 nv, frame beads at their reference positions); writable. */
double *sd_swimmer_shape(sd_swimmer *sw);

/* Driven dynamics: integrate from time 0 to T with alpha changing linearly from alpha0 to alpha1
 * during the interval (RKF45 with absolute tolerance rk_tol, first step dt). The swelling
 * continues while the disk moves: the continuously driven mode, whose T_sw/tau_h -> infinity limit
 * is the quasi-static cycle. Returns SD_OK, SD_NOT_CONVERGED (the interval not finished within
 * max_steps) or SD_ERROR (a blow-up), with a message in err. */
sd_status sd_swimmer_drive(sd_swimmer *sw, double T, double alpha0, double alpha1, double dt, double rk_tol, long max_steps,
                     sd_relax_dyn_info *info, char *err, size_t errlen);

/* Zero-mean random kick of the free beads (|delta| <= dmax each, mean removed so the kick does not
 * move the centre of mass). */
struct gsl_rng;
void sd_swimmer_kick(sd_swimmer *sw, double dmax, void *rng);

/* Lab positions (3 nv) of the current state; centre of mass (mean bead position); height. */
void sd_swimmer_positions(const sd_swimmer *sw, double *x);
void sd_swimmer_com(const sd_swimmer *sw, double *com);
double sd_swimmer_height(const sd_swimmer *sw);
/* The model (to change alpha between relaxations). */
sd_model *sd_swimmer_model(sd_swimmer *sw);
/* The state: co-moving shape xr (3 nv) and frame displacement Z (3); set restores a saved one. */
void sd_swimmer_get_state(const sd_swimmer *sw, double *xr, double *Z);
void sd_swimmer_set_state(sd_swimmer *sw, const double *xr, const double *Z);
/* Rigid translation of the whole swimmer (for invariance tests). */
void sd_swimmer_translate(sd_swimmer *sw, const double *d);

/* The dense linear map from the free beads' forces f_F (3 nF) to the co-moving velocities of the
 * free beads and the frame's velocity at the current state: P = [Vrel; A_U], (3 nF + 3) x 3 nF,
 * column-major, as sd_swimmer_velocity computes them one force at a time (it is linear in f for
 * fixed positions). O(nv^2) to assemble M, O(nF^2 nB) for the frame solve. Returns SD_OK, or
 * SD_ERROR (no memory). */
sd_status sd_swimmer_mobility_map(sd_swimmer *sw, double *P, char *err, size_t errlen);
/* The number of free beads (the co-moving state has 3 nF + 3 unknowns: free bead positions and Z). */
int sd_swimmer_nfree(const sd_swimmer *sw);
long sd_swimmer_products(const sd_swimmer *sw);
/* The swimmer's mobility (its rigid translations: sd_stokes_rigid_translation). */
const sd_stokes *sd_swimmer_stokes(const sd_swimmer *sw);
/* Set the count of mobility products (a resumed run restores its checkpoint's). */
void sd_swimmer_set_products(sd_swimmer *sw, long n);

typedef struct {
    double t;          /* hydrodynamic time of the snap: when it came within arrive_tol of the new state (log-linear
                        * between the two BDF steps around it) [eta R / k_out] */
    long steps;        /* accepted integrator steps */
    long jacobians;    /* Jacobian evaluations (each a Hessian and a dense mobility map) */
    long products;     /* mobility products (right-hand sides) */
    double arrive;     /* max |x - x*| when the integration stopped (bridged to x* by kinematics) */
    double lambda_new; /* lowest Hessian eigenvalue of the state arrived at */
    int newton_tries;  /* Newton solves tried on the way (the first from a state that had not arrived may fail) */
    int stalls;        /* unstable equilibria the path came within Newton's reach of (Newton converged there, lambda <= 0) */
    double stall_force, stall_t, stall_lambda; /* the closest passage: |grad E| of the path there (free beads), when [eta R / k_out],
                                                  and the equilibrium's lowest eigenvalue */
} sd_snap_info;

/* The snap as a dynamical event: from the current co-moving shape (the caller has added the seed
 * along the unstable mode) integrate the overdamped Stokesian dynamics at fixed alpha with GSL's
 * variable-order BDF (odeiv2 msbdf) and the Jacobian -P H (P the mobility map above, H the banded
 * Hessian; the mobility's own dependence on the positions is left out of the Jacobian, which only
 * steers the Newton iterations of the implicit steps: the error control is on the true right-hand
 * side), absolute error tolerance tol [R] on every bead coordinate and on the frame's position.
 * xfrom (3 nv) is the state before the seed. Once the forces are small and the shape is farther
 * from xfrom than twice the seed (max norm), the state is polished by Newton (branch workspace br, held = the frame; to
 * |grad E| < newton_tol) into x* (3 nv, written to xstar); if x* is stable the integration goes on
 * until max |x - x*| < arrive_tol and the rest of the way is bridged by force-free kinematics. obs
 * (if not NULL) sees every accepted step; x* must be stable and farther from xfrom than twice the
 * seed. Returns SD_OK; SD_SNAP_DECAYED if the seed decays (the forces vanish within a tenth of the
 * seed of xfrom: the state is stable to this seed, nothing snaps; the shape is then wherever the
 * dynamics left it); SD_MESH_FOLDED if a triangle collapses (below 1e-3 of its reference area: the
 * spring mesh folds over, the discrete bending energy is singular; the shape is the last accepted
 * step's); SD_NOT_CONVERGED if the snap does not arrive within max_steps or comes to rest without
 * arriving; SD_ERROR on a blow-up or a failed step; a message in err for each but SD_OK.
 * A path that passes close to an unstable equilibrium (a saddle: Newton from the path converges to a
 * state with lambda <= 0) counts in info->stalls: where the path leaves such a state is decided by
 * whatever perturbation it carries, down to rounding, so its outcome is not a function of the seed
 * alone (a seed that keeps a symmetry of the lattice runs into the saddles of that symmetry). */
struct sd_branch;
sd_status sd_swimmer_snap(sd_swimmer *sw, struct sd_branch *br, double tol, const double *xfrom, double newton_tol, double arrive_tol,
                    long max_steps, double *xstar, sd_snap_info *info, sd_relax_observer obs, void *ctx, char *err, size_t errlen);

/* Driven dynamics by BDF: the overdamped Stokesian dynamics of the swimmer with alpha a prescribed
 * function of time, alpha = af(t, actx), integrated by the snap's variable-order BDF (the Jacobian
 * -P H at the current alpha), absolute error tolerance tol [R] on every free bead coordinate and the
 * frame's position. Create from the swimmer's current state at time t0 (alpha is set to af(t0)).
 * sd_bdf_step takes one accepted step towards t1, never beyond it (so t1 is reached exactly), and
 * leaves the state in the swimmer and alpha in its model; *t is the time reached, *hstep the step.
 * Returns SD_OK; SD_MESH_FOLDED (a triangle collapsing: the mesh folding over) or SD_ERROR (a failed
 * step, a non-finite state), with a message. */
/* The BDF's step-size control (the snap's and the driven dynamics'): a step grows only when the error
 * allows a step at least hold times longer, else it is kept, so the factored iteration matrix is
 * reused (swim.bdf_hold, whose default is 3; 1: GSL's standard control, the step grows whenever it
 * may). A swimmer starts with 1. */
void sd_swimmer_set_bdf_hold(sd_swimmer *sw, double hold);
typedef double (*sd_alpha_of_t)(double t, const void *ctx);
typedef struct sd_bdf sd_bdf;
sd_bdf *sd_bdf_create(sd_swimmer *sw, sd_alpha_of_t af, const void *actx, double t0, double tol, char *err, size_t errlen);
sd_status sd_bdf_step(sd_bdf *b, double t1, double *t, double *hstep, char *err, size_t errlen);
long sd_bdf_jacobians(const sd_bdf *b);
long sd_bdf_step_changes(const sd_bdf *b); /* steps the control lengthened or retried shorter */
long sd_bdf_steps(const sd_bdf *b);
void sd_bdf_free(sd_bdf *b);

/* Permeability of the bead disk (paper eq. jS): the flat disk of mesh m with beads of radius a
 * translates rigidly broadside (forces from M^-1); j_S = sum over triangles of the flux of
 * (u - v) through the triangle, u the Rotne-Prager flow field at the triangle's centroid and edge
 * midpoints, v the (uniform) bead velocity; j_P the same with u = 0. Returns |j_S / j_P| (NAN on
 * failure). */
double sd_permeability(const sd_mesh *m, const sd_stokes *st);

#endif
