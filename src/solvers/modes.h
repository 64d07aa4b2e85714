/* modes: one well-defined seed vector from the lowest Hessian modes.
 *
 * A disk mesh has the discrete rotational symmetry of its lattice, so most of its non-axisymmetric
 * modes come in exactly degenerate pairs (eigenvalues equal to rounding). An eigensolver returns
 * some orthonormal basis of such a pair, and which one depends on the rounding of the BLAS kernels it
 * runs on; the sign of every eigenvector is arbitrary too. A snap seeded along "the lowest mode" or
 * "the most axisymmetric mode" is therefore only defined once degenerate modes are grouped and each
 * group is given one representative by a fixed rule. This room does that:
 *
 *  1. clusters: consecutive eigenvalues within SD_MODE_CLUSTER_REL (relative) or
 *     SD_MODE_CLUSTER_ABS of each other form one cluster (one eigenspace, to the solver's accuracy);
 *  2. each cluster's seed: the mode itself for a simple eigenvalue; for a cluster of several modes
 *     the projection on its span of a fixed reference field with no symmetry of the lattice. A
 *     symmetric combination (the most axisymmetric one, say) would start the snap inside a
 *     subspace that the dynamics keeps, where it can run into a saddle of that symmetry and leave
 *     it as rounding decides; a generic one breaks every symmetry the cluster does not share (one
 *     that every vector of the cluster keeps stays: swim.seed_break adds a part outside it);
 *  3. the choice among the clusters' seeds by the axisymmetric fraction of their z part
 *     (sd_mode_axisymmetry): the largest (axisymmetric rule), the smallest (non-axisymmetric
 *     rule) or the lowest cluster (lowest rule); ties (to 1e-9) keep the lower cluster;
 *  4. the sign: the mean z positive (a dome towards +z) where the mean is significant (above 1e-8 of
 *     the mean |z|), else a positive overlap with the reference field.
 *
 * The result depends on the eigenspaces only, not on the basis the solver returned, so it is the same
 * under every kernel to the eigensolver's accuracy.
 */
#ifndef SD_MODES_H
#define SD_MODES_H

#include <stddef.h>
#include "mesh.h"

#define SD_MODE_CLUSTER_REL 1e-6
#define SD_MODE_CLUSTER_ABS 1e-10

/* the seed rules, in the order of the scene key swim.seed_mode */
typedef enum { SD_SEED_AXISYMMETRIC = 0, SD_SEED_LOWEST = 1, SD_SEED_NONAXISYMMETRIC = 2 } sd_seed_rule;

/* Rings of the reference radius r = |x0| (nrings of equal width on [0, 1]) for the axisymmetric part,
 * and the reference field of the tie-break (3 nv: a smooth function of x0 with no symmetry). */
typedef struct {
    int nv, nrings;
    int *ring;        /* ring of each vertex */
    double *count;    /* vertices per ring */
    double *ref;      /* the reference field */
} sd_rings;

/* Returns 0, or non-zero on allocation failure. */
int sd_rings_init(sd_rings *r, const sd_mesh *m, int nrings);
void sd_rings_free(sd_rings *r);

/* The fraction of the z norm of v (3 nv) in its ring averages: 1 for an axisymmetric z, about 0 for
 * a mode with angular dependence; 0 for a mode without z. */
double sd_mode_axisymmetry(const sd_rings *r, const double *v);

typedef struct {
    int first, size;      /* the chosen cluster: its first mode and its number of modes */
    int clusters;         /* clusters among the candidates */
    int unstable;         /* candidate modes with lambda < 0 (below -1e-8 of the largest |lambda| given: a zero to rounding is marginal) */
    double lambda;        /* the cluster's mean eigenvalue */
    double axisymmetry;   /* of the seed (sd_mode_axisymmetry) */
    double span_axisymmetry; /* the extreme over the cluster's span (largest; non-axisymmetric rule: smallest), relative to the full norm */
    double gap;           /* relative gap of the chosen cluster to its nearest other eigenvalue (inf: none) */
} sd_seed_info;

/* Pick the seed among the nev lowest modes lam (ascending) with unit eigenvectors vec (nev x n3,
 * mutually orthogonal) by rule. Candidates are the clusters of the first ncand modes that lie wholly
 * within them (the modes ncand..nev-1 only tell whether a cluster continues); with unstable_only, of
 * those the lowest cluster and the further ones with lambda < 0. v (n3) gets the unit representative
 * with its sign fixed as above (v may be vec itself). Returns 0, or non-zero with a message (no complete candidate cluster:
 * ask for more modes; out of memory). */
int sd_seed_select(const sd_rings *r, int n3, int nev, int ncand, const double *lam, const double *vec, sd_seed_rule rule,
                   int unstable_only, double *v, sd_seed_info *info, char *err, size_t errlen);

/* Several modes at once (an imperfection spread over the lowest modes): the sum over the clusters of
 * the nev lowest modes that begin below ncand and end below nev, of one unit representative each
 * (a simple mode itself, several the projection of the reference field, as above; signed as above),
 * weighted by the square root of the cluster's size so that every mode has an equal share. v (n3)
 * gets the unit sum, *nmodes the number of modes in it (ncand or a little more: a cluster is never
 * cut). Returns 0, or non-zero with a message. */
int sd_modes_spread(const sd_rings *r, int n3, int nev, int ncand, const double *lam, const double *vec, double *v, int *nmodes, char *err, size_t errlen);

#endif
