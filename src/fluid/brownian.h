/* brownian: Brownian dynamics of the framed disk, the force-free swimmer of swim.h, in a fluid at
 * temperature k_BT.
 *
 * Generalised coordinates q = (x_rel of the free beads, Z): every free bead at x_rel + Z, every
 * frame bead at its reference position + Z (the frame one rigid body that translates). The lab
 * velocities are A qdot with A constant, so the exact mobility in q of the constrained bead system
 * (the rigid-multiblob one of swim.h) is
 *     M_q = R_q^-1,   R_q = A^T M^-1 A,
 * M the 3 nv x 3 nv Rotne-Prager mobility of all beads ("hydrodynamic") or 1/(6 pi eta a) per bead
 * ("free-draining": no hydrodynamic interaction). The energy depends on x_rel alone, so the
 * generalised force is F_q = (-grad E over the free beads, 0). The Ito equation is
 *     dq = M_q F_q dt + k_BT div_q M_q dt + sqrt(2 k_BT) M_q^1/2 dW,
 * whose stationary density is exp(-E / k_BT) (in x_rel; Z diffuses freely). The Rotne-Prager tensor
 * is divergence-free for free beads; the frame constraint makes M_q depend on q in a way whose
 * divergence need not vanish, so it is computed in closed form (sd_bd_divergence_exact: the pair
 * tensor's derivative, one factorisation of M and of R_q; the Z directions leave M_q unchanged:
 * translation invariance); central differences of M_q along every free coordinate
 * (sd_bd_divergence, 2 dim factorisations) check it.
 *
 * The step is drift-implicit (linearly implicit) Euler-Maruyama, stable for the stiff in-plane
 * modes of the spring mesh: with H_q the Hessian (free block),
 *     (R_q + theta dt H_q) dq = dt F_q(q) + dt k_BT R_q div M_q + sqrt(2 k_BT dt) L_R xi,   L_R L_R^T = R_q,
 * xi standard normal, weak order 1. theta = 1/2 (the default) is the trapezoidal rule of the
 * linearised dynamics: for a quadratic energy its stationary distribution is exactly
 * exp(-E / k_BT) at every dt, whatever M_q (the discrete Lyapunov equation is solved by
 * k_BT H^-1), and it stays bounded (A-stable) on the stiff modes; theta = 1 (implicit Euler) damps
 * them and lowers a mode's variance by 1/(1 + dt mu lambda / 2). R_q, L_R,
 * H_q, the divergence and the factor of the left-hand side are refreshed when some bead has moved
 * more than `refresh` relative to the frame since they were computed (and when dt changes); between refreshes the forces
 * are the exact ones at every step (a W-method: the stale matrix only steers the implicit step).
 * With drift_hold the divergence is computed once, at the first refresh or given, and held: for a trajectory that stays near its
 * start (the flat state before a snap) the drift hardly changes, and it is itself small.
 *
 * Units: as swim.h (lengths R, forces k_out R, eta = 1, time eta R / k_out), k_BT in k_out R^2.
 */
#ifndef SD_BROWNIAN_H
#define SD_BROWNIAN_H

#include <stddef.h>
#include "stokes.h"
#include "swim.h"

typedef struct {
    double kT;          /* k_BT [k_out R^2] */
    int free_draining;  /* 1: M = 1/(6 pi eta a) per bead (no hydrodynamic interaction) */
    double refresh;     /* refresh the matrices when a bead has moved this far [R] */
    int drift;          /* 1: include k_BT div M_q (computed); 0: leave it out */
    double theta;       /* the implicitness: 0.5 trapezoidal (exact equilibrium for a quadratic energy), 1 implicit Euler */
    unsigned long seed; /* the noise's seed (Mersenne Twister) */
    int drift_hold;     /* 1: div M_q computed once, at the first refresh (or given by div), and held */
    const double *div;  /* with drift_hold: div M_q given (sd_bd_dim entries, copied), NULL: computed at the first refresh */
} sd_bd_opts;

typedef struct sd_bd sd_bd;

/* Brownian dynamics of swimmer sw (its model's alpha as set) with beads st. NULL on failure. */
sd_bd *sd_bd_create(sd_swimmer *sw, const sd_stokes *st, const sd_bd_opts *o, char *err, size_t errlen);
void sd_bd_free(sd_bd *b);
/* One step of length dt from the swimmer's current state (updated). Returns SD_OK, or SD_ERROR with a
 * message (a non-finite state, a state the energy refuses, a singular matrix). */
sd_status sd_bd_step(sd_bd *b, double dt, char *err, size_t errlen);
/* The number of generalised coordinates (3 free beads + 3). */
int sd_bd_dim(const sd_bd *b);
/* M_q at the swimmer's current state (dim x dim, column-major). Returns SD_OK, or SD_ERROR. */
sd_status sd_bd_mobility(sd_bd *b, double *Mq, char *err, size_t errlen);
/* div_q M_q at the current state (dim), by central differences of step h [R]. Returns SD_OK, or SD_ERROR. */
sd_status sd_bd_divergence(sd_bd *b, double h, double *d, char *err, size_t errlen);
/* div_q M_q at the current state (dim) from the mobility's derivative: d_a M_q = M_q C^T D_a C M_q
 * with C = M^-1 A and D_a the derivative of the Rotne-Prager matrix along free coordinate a (the
 * pair tensor differentiated in closed form; only bead a's rows and columns change), so
 * div M_q = M_q C^T sum_a D_a (C M_q)_a: one factorisation of M and of R_q instead of the 2 dim of
 * sd_bd_divergence. Zero for the free-draining mobility. Returns SD_OK, or SD_ERROR. */
sd_status sd_bd_divergence_exact(sd_bd *b, double *d, char *err, size_t errlen);
/* The k largest growth rates mu of the linearised dynamics dq/dt = -M_q H_q q at the current state
 * (descending; the frame's free translation gives mu = 0): the generalised symmetric eigenproblem
 * H_q u = sigma R_q u, mu = -sigma (dense, LAPACK dsygv). A positive mu is an unstable mode's growth
 * rate, the hydrodynamic prefactor of a Kramers-Langer rate at a saddle. Returns SD_OK, or SD_ERROR. */
sd_status sd_bd_growth_rates(sd_bd *b, int k, double *mu, char *err, size_t errlen);
/* Matrix refreshes so far, and the largest drift velocity |k_BT div M_q| seen at a refresh [R per
 * eta R / k_out] (0 without drift). */
long sd_bd_refreshes(const sd_bd *b);
/* The frame's displacement since sd_bd_create less the part the thermal force on the frame gives:
 * the step's frame row R_Zs dx + R_ZZ dZ = dt k_BT (R_q div M_q)_Z + f_Z (f_Z the noise of the frame's
 * rows, zero mean and independent of the state) leaves dZ - R_ZZ^-1 f_Z, the displacement that the
 * shape's own path (the force-free swimmer's kinematics) and the drift give. Its mean equals the
 * frame's mean displacement; it lacks the frame's free diffusion (variance 2 k_BT t / (1^T M^-1 1)),
 * which swamps a net per cycle. d: 3 entries [R]. */
void sd_bd_swim_displacement(const sd_bd *b, double *d);
double sd_bd_drift_max(const sd_bd *b);

#endif
