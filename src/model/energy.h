/* energy: the elastic model of the disk, as a list of energy terms with analytic gradients.
 *
 * Positions x are 3*nv doubles (x0,y0,z0,x1,...) in units of R_out; energies in k_out R_out^2.
 *
 *  stretch  E_s = sum_e 1/2 k_e (|r_b - r_a| - l_e)^2                       (paper eq. stretch_energy_spring)
 *  bend_H   E_H = sum_i (A_i/3) kappa_B 2 H_i^2,  H_i = (3/2) |grad_i A_i| / A_i
 *              = sum_i (3/2) kappa_B |grad_i A_i|^2 / A_i
 *  bend_K   E_K = -sum_i (A_i/3) kappa_B (2/3) K_i,  K_i = (2 pi - sum_j theta_j) / (A_i/3)
 *              = -(2/3) kappa_B sum_i (2 pi - sum_j theta_j)
 * so that E_B = E_H + E_K is the paper's eq. EB_HK_discrete with nu = 1/3. A_i is the area of
 * the star of triangles around vertex i, theta_j the angles at i.
 *
 *  attract  E_pot = sum_{i in A_c} w_i v_pot(z_i),  v_pot(z) = 4 eps [s^-12 - s^-6],  s = (z + 2^(1/6) sigma)/sigma
 *              (paper eq. LJ-pot: minimum -eps at z = 0, zero force there, a wall for z < 0 that diverges at
 *              z = -2^(1/6) sigma). A_c = vertices whose reference radius is < R_c. w_i is a fixed area
 *              of the frame, from the flat reference mesh: A_i/3 ("vertex_area", so that E_pot
 *              approximates the integral of v_pot over A_c) or A_i ("star_area", the paper's formula as
 *              printed); model choice 2 (docs/model-choices.md). eps is an energy per unit area (choice 1). Below
 *              s = 0.5 (z = -0.62 sigma, where v_pot ~ 4000 eps) the term returns +inf, so the singular
 *              point is never evaluated and a minimiser's line search backs off.
 *
 * Boundary treatment (model choice 4, docs/model-choices.md): the bending sums run over interior vertices
 * only. A rim vertex has a nonzero in-plane area gradient and an angle deficit pi - sum(theta)
 * = 2 pi / n_B even when the disk is flat; leaving it out makes a flat disk's E_B vanish (to
 * rounding) while the rim still resists bending through the stars of its interior neighbours,
 * which contain every rim triangle.
 *
 * Ownership: sd_model_create allocates the per-edge arrays; sd_model_free frees them (not the mesh).
 */
#ifndef SD_ENERGY_H
#define SD_ENERGY_H

#include "mesh.h"

enum { SD_TERM_STRETCH = 0, SD_TERM_BEND_H, SD_TERM_BEND_K, SD_TERM_ATTRACT, SD_NTERMS };
extern const char *const sd_term_name[SD_NTERMS];

typedef enum { SD_SWELL_INNER_OUTER = 0, SD_SWELL_HOMOGENEOUS = 1 } sd_swell_mode;

typedef struct {
    const sd_mesh *mesh;
    int active[SD_NTERMS]; /* which terms the scene declares */
    double *len0;          /* ne: edge lengths of the flat reference mesh */
    double *rest;          /* ne: current rest lengths l_e */
    double *k;             /* ne: spring constants [k_out] */
    int *inner;            /* ne: 1 for inner-disk springs (midpoint radius <= R_in) */
    double kappa;          /* bending modulus kappa_B [k_out R_out^2] */
    double alpha;          /* current swelling factor */
    sd_swell_mode swell;   /* swelling pattern used by sd_model_swell */
    int *fixed;            /* 3*nv flags of coordinates held by the frame, or NULL (free disk) */
    double *w_att;         /* nv weights of the attraction (0 outside A_c), or NULL */
    double lj_eps, lj_sigma;
    const double *bias;    /* 3*nv, or NULL: a static force field on the disk (an imperfection; zero on held
                            * coordinates), the energy term E_b = -sum_k bias_k x_k. It acts between disk and
                            * frame, so a framed swimmer stays force-free. Not owned. */
} sd_model;

/* A disk of two materials: k_in for inner springs, k_out = 1 outside; kappa_B from gamma_FvK
 * with Y_2D = 2k/sqrt(3) of k_out (kappa_from_in = 0) or of k_in (1). Rest lengths at alpha = 1. */
sd_model *sd_model_create(const sd_mesh *m, double k_ratio, double gamma_FvK, int kappa_from_in);
void sd_model_free(sd_model *md);

/* The frame: hold the rim vertices (all three coordinates; with hold_slope also their interior
 * neighbours, which keeps the slope at the rim flat) and, if attract, add the attraction term on
 * the vertices with reference radius < R_c. Returns 0, non-zero on allocation failure. */
int sd_model_frame(sd_model *md, int hold_slope, int attract, double eps, double sigma, double R_c, int weight_star);

/* v_pot and its first two derivatives (for tests and the linear theory): v''(0) = 36 2^(2/3) eps/sigma^2. */
double sd_lj(double z, double eps, double sigma, double *dv, double *d2v);

/* kappa_B = Y_2D R^2 / gamma_FvK with Y_2D = 2 k / sqrt(3). */
double sd_kappa_from_gamma(double k, double gamma_FvK);

/* Set the rest lengths for swelling factor alpha: l_e = len0_e * A(r_mid), with A = alpha on
 * the inner disk and 1/alpha on the annulus (INNER_OUTER), or alpha everywhere (HOMOGENEOUS). */
void sd_model_swell(sd_model *md, double alpha, sd_swell_mode mode);
/* The same with the model's own pattern md->swell. */
void sd_model_set_alpha(sd_model *md, double alpha);

/* Total energy of the active terms (and the bias, if any) at x. If grad is not NULL it receives dE/dx (3*nv, overwritten).
 * If parts is not NULL it receives each term's energy (inactive terms 0; the bias is not among them).
 * Returns +inf if a triangle degenerates (zero area), so minimisers back off. */
double sd_model_energy(const sd_model *md, const double *x, double *grad, double parts[SD_NTERMS]);

/* One term alone (energy, and gradient added into grad if not NULL). */
double sd_term_energy(const sd_model *md, int term, const double *x, double *grad);

/* Pieces of the Hessian (stability.c assembles them in its band):
 * sd_star_vertices lists the star of vertex i (i itself, then its neighbours in mesh order; at most
 * max, else -1) and returns how many. sd_bend_star_hessian: the (3 ns)^2 Hessian of the bending energy
 * of that one star (E_H,i + E_K,i of the active terms) by central differences of its analytic gradient,
 * blk[col * 3 ns + row] in the star's local numbering (3 * local vertex + c), unsymmetrised; zero for a
 * rim vertex. xw is a scratch copy of the positions and g a scratch array of 3 nv zeros: both are
 * returned as they came. Returns 0, or 1 if the energy is not finite at a displaced point.
 * sd_stretch_edge_hessian: the 3x3 block K of spring e (d2E/dr_b dr_b = K = d2E/dr_a dr_a = -d2E/dr_a dr_b),
 * analytic. sd_attract_hessian_zz: w_i v_pot''(z_i) (0 outside A_c), analytic. */
#define SD_STAR_MAX 32
int sd_star_vertices(const sd_mesh *m, int i, int *vid, int max);
int sd_bend_star_hessian(const sd_model *md, double *xw, int i, double step, double *g, double *blk);
void sd_stretch_edge_hessian(const sd_model *md, const double *x, int e, double K[9]);
double sd_attract_hessian_zz(const sd_model *md, const double *x, int i);

/* Discrete curvatures at every vertex (rim vertices get NAN): H_i = (3/2)|grad_i A_i|/A_i and
 * K_i = (2 pi - sum theta_j)/(A_i/3). For tests against analytic surfaces. */
void sd_vertex_curvatures(const sd_mesh *m, const double *x, double *H, double *K);

/* Height of the shape: max z - min z over all vertices (model choice 7, docs/model-choices.md). */
double sd_shape_height(const sd_mesh *m, const double *x);

#endif
