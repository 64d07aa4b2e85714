/* The sweep task with sweep.method = "continuation": every equilibrium branch of the disk, stable
 * and unstable, with its bifurcation and fold points and the energy barriers.
 *
 * Equilibria solve g(x; alpha) = grad_x E(x; alpha) = 0 (branch.h). They are followed as follows:
 *   - the flat branch, z = 0 (an exact solution: E is even in z about the flat state up to the
 *     attraction, whose v_pot'(0) = 0), by Newton at every alpha of the sweep grid
 *     alpha_j = 1 + j d_alpha from the tangent predictor x + (alpha_j - alpha_{j-1}) dx/dalpha,
 *     z held; its stability from the lowest eigenvalue lambda_min of the full Hessian;
 *   - a bifurcation point alpha_c is a root of lambda_min(alpha) on the flat branch, located by
 *     Brent's method (to 1e-11 in alpha). There the critical mode phi (H phi = 0) spans the kernel;
 *     the branch born there is reached by one pseudo-arclength step from (x_c, alpha_c) along
 *     (+-phi, 0): its corrector solves g = 0 on the hyperplane w phi.(x - x_c) = h, which the flat
 *     branch (phi.(x - x_c) = 0, phi being out of plane) does not meet, so it converges onto the
 *     bifurcating branch whether the bifurcation is a pitchfork (alpha - alpha_c ~ h^2) or
 *     transcritical (~ h: the attraction's v_pot is not even in z);
 *   - the bifurcating branches by pseudo-arclength steps y -> y + ds t (y = (x, alpha), metric
 *     w dx.dx' + dalpha dalpha', w = 1/nv), step length at most sqrt(2) d_alpha, halved when the
 *     corrector fails or the tangent turns by more than the turn limit of branch.h (the range's
 *     grid steps of d_alpha); a fold (dalpha/ds changes sign) is
 *     located by bisection on the step length (sd_branch_fold) and the branch continued through it.
 *     Wherever a step crosses an alpha of the sweep grid, the equilibrium at exactly that alpha is
 *     added (Newton at fixed alpha from the chord), so that every branch can be compared with the
 *     kick sweep point by point and the barriers are differences at equal alpha;
 *   - energy barriers at each grid alpha where an unstable curved state separates a stable flat
 *     state from a stable curved one: Delta E_flat = E_u - E_flat (escaping from the flat state),
 *     Delta E_dome = E_u - E_dome (from the curved one), plus the fold's end point (Delta E_dome = 0
 *     there, Delta E_flat(alpha_fold) = E_fold - E_flat(alpha_fold)).
 *
 * Rigid modes: the framed disk has none (the frame holds the rim). The free disk has six; a gauge
 * holds six coordinates: x and y of the centre vertex, y of the rim vertex at angle 0, and z of the
 * three rim vertices nearest to the angles 0, 2 pi/3, 4 pi/3. An energy invariant under rigid
 * motions has zero net force and torque, so an equilibrium of the free coordinates is one of all
 * coordinates; and the Hessian on the free coordinates is the Hessian on a complement of the rigid
 * motions, which has the inertia of the full Hessian without its six zero modes (eigenvalues
 * differ, their signs and zeros do not: checked per branch against lambda_nonrigid of the
 * ungauged Hessian, results gauge_check_*). The gauge tilts a curved shape (three rim vertices at
 * z = 0), so the free disk's height is measured normal to the best-fit plane of its vertices.
 *
 * The run is serial (one thread: each branch starts where the flat branch found its bifurcation
 * point); the Hessians' gradient evaluations are the cost.
 *
 * Units: alpha 1, energies k_out R_out^2, heights R_out, eigenvalues k_out.
 */
#include <gsl/gsl_eigen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch.h"
#include "flat.h"
#include "flatinst.h"
#include "mesh.h"
#include "modes.h"
#include "tasks.h"
#include "progress.h"

/* modes computed at a bifurcation point: the critical one and two more, to tell where its cluster ends */
#define CRIT_NEV 3

enum { K_ALPHA, K_E, K_ES, K_EH, K_EK, K_EB, K_EPOT, K_DZ, K_LMIN, K_L2, K_TA, K_BRANCH, K_GRID, K_STABLE, K_GNORM, K_NCOL };
static const char *const k_name[K_NCOL] = {"alpha", "E", "E_s", "E_H", "E_K", "E_B", "E_pot", "dz", "lambda_min", "lambda_2",
                                           "dalpha_ds", "branch", "on_grid", "stable", "grad_norm"};
static const char *const k_unit[K_NCOL] = {"1", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "R",
                                           "k_out", "k_out", "1", "1", "1", "1", "k_out R"};
static const char *const k_desc[K_NCOL] = {
    "swelling factor alpha",
    "total energy E = E_s + E_B (+ E_pot)",
    "stretching (spring) energy",
    "bending energy, mean-curvature part",
    "bending energy, Gaussian part",
    "bending energy E_H + E_K",
    "attraction energy E_pot (framed disk)",
    "shape height (free disk: normal to the best-fit plane of the vertices (orthogonal regression))",
    "lowest eigenvalue of the Hessian (free coordinates; free disk: gauge held, rigid modes removed)",
    "second-lowest eigenvalue of the Hessian",
    "alpha component of the unit tangent in the metric w dx.dx' + dalpha^2 (0 at a fold; 1 on the flat branch)",
    "branch: 0 the flat branch, 1, 2, ... the branches born at its bifurcation points (in the order found)",
    "1 if alpha is a point of the sweep grid 1 + j d_alpha (comparable with the kick sweep), 2 if it is a bifurcation point's alpha on another branch, 0 otherwise",
    "1 if lambda_min > -sweep.lambda_tol (stable), 0 otherwise",
    "|grad E|_2 over the free coordinates (the equilibrium's residual)"};

typedef struct {
    int branch;
    double alpha, lam, ta, E, E_flat;
} fold_t;

#define MAX_FOLDS 16
#define MAX_PF 8

typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    sd_model *md;
    sd_branch *bf, *bd;        /* flat's workspaces: the flat branch (z held), the full one */
    int n3, framed, nev;
    double w, amin, amax, ds_max;
    /* rows of the group "continuation" */
    int n, cap;
    double *col[K_NCOL];
    /* the flat branch's grid states, for barriers at off-grid alphas */
    int nflat, flat_cap;
    double *flat_x, *flat_a;
    /* found */
    int npf;
    double pf_alpha[MAX_PF];   /* bifurcation points on the flat branch, in the order found */
    int pf_side[MAX_PF];       /* +1: alpha > 1, -1: alpha < 1 */
    int nfold;
    fold_t fold[MAX_FOLDS];
    int nbranch;
    double gauge_l[MAX_PF * 2], gauge_lnr[MAX_PF * 2];
    int ngauge;
    long newton_it, hessians;
    sd_flatinst *flat;       /* the flat branch (bf for Newton and its tangent, bd for the eigenvalues) */
    double *xw, *xw2, *t, *lam, *vec, *xc;
    sd_progress *pr;
    char err[512];
} sc_t;

/* ---- rows ---------------------------------------------------------------------------- */

/* height normal to the best-fit plane of the vertices (orthogonal regression: the normal is the
 * covariance's eigenvector of the smallest eigenvalue, so the measure turns with the shape; the
 * gauge tilts a saddle by ~20 degrees, where a vertical regression z = a + b x + c y is biased) */
static double height_plane(const sd_mesh *m, const double *x)
{
    double cen[3] = {0, 0, 0}, S[9] = {0};
    for (int i = 0; i < m->nv; i++) for (int a = 0; a < 3; a++) cen[a] += x[3 * i + a] / m->nv;
    for (int i = 0; i < m->nv; i++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) S[3 * a + b] += (x[3 * i + a] - cen[a]) * (x[3 * i + b] - cen[b]);
    gsl_matrix_view A = gsl_matrix_view_array(S, 3, 3);
    gsl_vector *ev = gsl_vector_alloc(3);
    gsl_matrix *V = gsl_matrix_alloc(3, 3);
    gsl_eigen_symmv_workspace *ws = gsl_eigen_symmv_alloc(3);
    double n[3] = {0, 0, 1};
    if (ev && V && ws && gsl_eigen_symmv(&A.matrix, ev, V, ws) == 0) {
        gsl_eigen_symmv_sort(ev, V, GSL_EIGEN_SORT_VAL_ASC);
        for (int a = 0; a < 3; a++) n[a] = gsl_matrix_get(V, a, 0);
    }
    if (ws) gsl_eigen_symmv_free(ws);
    if (V) gsl_matrix_free(V);
    if (ev) gsl_vector_free(ev);
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < m->nv; i++) {
        double h = n[0] * x[3 * i] + n[1] * x[3 * i + 1] + n[2] * x[3 * i + 2];
        lo = fmin(lo, h); hi = fmax(hi, h);
    }
    return hi - lo;
}

static double height(const sc_t *c, const double *x)
{
    return c->framed ? sd_shape_height(c->m, x) : height_plane(c->m, x);
}

/* record the equilibrium x at alpha (lam: its two lowest eigenvalues) */
static int add_row(sc_t *c, double alpha, const double *x, double ta, const double *lam, int branch, int grid)
{
    if (sd_columns_reserve(c->col, K_NCOL, c->n, &c->cap, 256)) { snprintf(c->err, sizeof c->err, "out of memory"); return 1; }
    double parts[SD_NTERMS];
    sd_model_set_alpha(c->md, alpha);
    double E = sd_model_energy(c->md, x, c->xw2, parts), g2 = 0;
    for (int k = 0; k < c->n3; k++) if (!c->md->fixed[k]) g2 += c->xw2[k] * c->xw2[k];
    double row[K_NCOL] = {alpha, E, parts[SD_TERM_STRETCH], parts[SD_TERM_BEND_H], parts[SD_TERM_BEND_K],
                          parts[SD_TERM_BEND_H] + parts[SD_TERM_BEND_K], parts[SD_TERM_ATTRACT], height(c, x), lam[0],
                          c->nev > 1 ? lam[1] : NAN, ta, branch, grid, lam[0] > -c->p->lambda_tol, sqrt(g2)};
    for (int k = 0; k < K_NCOL; k++) {
        if (!isfinite(row[k]) && k != K_L2) { snprintf(c->err, sizeof c->err, "non-finite %s at alpha = %.8f (branch %d)", k_name[k], alpha, branch); return 1; }
        c->col[k][c->n] = row[k];
    }
    c->n++;
    char what[128];
    snprintf(what, sizeof what, "branch %d alpha=%.6f dz=%.4g lambda=%.3e", branch, alpha, row[K_DZ], lam[0]);
    sd_progress_step(c->pr, what);
    if (getenv("SD_CONT_TRACE")) fprintf(stderr, "%s ta=%.4g grid=%d\n", what, ta, grid);
    return 0;
}

/* ---- the flat branch ------------------------------------------------------------------- */

/* Newton on the flat branch at alpha from x (the flat state at alpha_prev, whose Hessian bf holds),
 * tangent predictor, z held. lam (if not NULL): the lowest eigenvalues of the full Hessian. */
/* the flat state at alpha from the one at alpha_prev (branch.h's flat branch), lam its nev lowest eigenvalues */
static int flat_at(sc_t *c, double alpha_prev, double alpha, double *x, double *lam)
{
    if (sd_flat_branch_at(&c->flat->fb, alpha_prev, alpha, x, lam)) { snprintf(c->err, sizeof c->err, "%s", c->flat->fb.err); return 1; }
    return 0;
}

static int keep_flat(sc_t *c, double alpha, const double *x)
{
    if (c->nflat == c->flat_cap) {
        int nc = c->flat_cap ? 2 * c->flat_cap : 64;
        double *q = realloc(c->flat_x, sizeof(double) * (size_t)nc * (size_t)c->n3), *a;
        if (!q) return 1;
        c->flat_x = q;
        a = realloc(c->flat_a, sizeof(double) * (size_t)nc);
        if (!a) return 1;
        c->flat_a = a;
        c->flat_cap = nc;
    }
    memcpy(c->flat_x + (size_t)c->nflat * c->n3, x, sizeof(double) * (size_t)c->n3);
    c->flat_a[c->nflat++] = alpha;
    return 0;
}

/* the flat state's energy at any alpha in the traced range (Newton from the nearest grid state) */
static int flat_energy(sc_t *c, double alpha, double *E)
{
    int best = -1;
    for (int k = 0; k < c->nflat; k++)
        if (best < 0 || fabs(c->flat_a[k] - alpha) < fabs(c->flat_a[best] - alpha)) best = k;
    if (best < 0) { *E = NAN; return 0; }
    memcpy(c->xw, c->flat_x + (size_t)best * c->n3, sizeof(double) * (size_t)c->n3);
    if (flat_at(c, c->flat_a[best], c->flat_a[best], c->xw, NULL) || flat_at(c, c->flat_a[best], alpha, c->xw, NULL)) return 1;
    sd_model_set_alpha(c->md, alpha);
    *E = sd_model_energy(c->md, c->xw, NULL, NULL);
    return 0;
}

/* One direction of the flat branch: 1 -> a_end on the grid, bifurcation points located on the way. */
static int flat_leg(sc_t *c, double a_end, double *x)
{
    const sd_params *p = c->p;
    const double da = a_end > 1.0 ? p->d_alpha : -p->d_alpha;
    const int n = (int)floor(fabs(a_end - 1.0) / p->d_alpha + 1e-9);
    double lam[2], lam_prev[2], *xprev = c->vec + c->n3; /* (the second mode's slot: free here) */
    memcpy(x, c->m->x0, sizeof(double) * (size_t)c->n3);
    double a = 1.0;
    if (flat_at(c, 1.0, 1.0, x, lam_prev)) return 1;
    if (a_end > 1.0) { /* alpha = 1 once, with the up direction */
        if (add_row(c, 1.0, x, 1.0, lam_prev, 0, 1) || keep_flat(c, 1.0, x)) return 1;
    }
    for (int k = 1; k <= n; k++) {
        double an = 1.0 + k * da;
        memcpy(xprev, x, sizeof(double) * (size_t)c->n3);
        if (flat_at(c, a, an, x, lam)) {
            /* no flat equilibrium by Newton from the predictor: try two half steps, else the flat
             * branch ends here (a strongly compressed lattice can lose in-plane stability, e.g. the
             * n_B = 120 mesh of fig 5 near alpha = 1.1) */
            char why[512];
            snprintf(why, sizeof why, "%s", c->err);
            c->err[0] = 0;
            memcpy(x, xprev, sizeof(double) * (size_t)c->n3);
            double ah = 0.5 * (a + an);
            if (flat_at(c, a, a, x, NULL) || flat_at(c, a, ah, x, NULL) || flat_at(c, ah, an, x, lam)) {
                fprintf(stderr, "%swarning: the flat branch ends at alpha = %.8f: %s\n", sd_msg_prefix(), a, why);
                c->err[0] = 0;
                memcpy(x, xprev, sizeof(double) * (size_t)c->n3);
                return 0;
            }
        }
        /* where the flat state lost stability in (a, an) (below -sweep.lambda_tol): the bifurcation
         * point, then the grid point again */
        double ac;
        const sd_status cr = c->npf < MAX_PF ? sd_flatinst_crossing(c->flat, a, lam_prev[0], an, lam[0], p->lambda_tol, xprev, "bifurcation point", &ac, c->xc)
                                             : SD_RANGE_END;
        if (cr == SD_ERROR) { snprintf(c->err, sizeof c->err, "%s", c->flat->fb.err); return 1; }
        if (cr == SD_OK) {
            double *xc = c->xc, lc[2];
            if (sd_branch_modes(c->bd, ac, xc, c->nev, lc, NULL, c->err, sizeof c->err) || add_row(c, ac, xc, da > 0 ? 1.0 : -1.0, lc, 0, 0) ||
                keep_flat(c, ac, xc)) return 1;
            c->pf_alpha[c->npf] = ac;
            c->pf_side[c->npf++] = da > 0 ? 1 : -1;
            fprintf(stderr, "%scontinuation: bifurcation point of the flat branch at alpha = %.10f\n", sd_msg_prefix(), ac);
            memcpy(x, xprev, sizeof(double) * (size_t)c->n3);
            if (flat_at(c, a, a, x, NULL) || flat_at(c, a, an, x, lam)) return 1;
        }
        if (add_row(c, an, x, da > 0 ? 1.0 : -1.0, lam, 0, 1) || keep_flat(c, an, x)) return 1;
        a = an;
        memcpy(lam_prev, lam, sizeof lam);
    }
    return 0;
}

/* ---- branches born at the bifurcation points ------------------------------------------- */

static double wdist(const sc_t *c, const double *u, const double *v)
{
    double s = 0;
    for (int k = 0; k < c->n3; k++) s += (u[k] - v[k]) * (u[k] - v[k]);
    return sqrt(c->w * s);
}

/* the grid alphas (and bifurcation points' alphas) in (a0, a1] (travelling from a0 to a1), ascending in the direction of travel */
static int grid_between(const sc_t *c, double a0, double a1, double *out, int max)
{
    const double d = c->p->d_alpha, lo = fmin(a0, a1), hi = fmax(a0, a1);
    int n = 0;
    double tmp[64];
    /* the sweep's points: 1 + j d above 1, 1 + j (-d) below (the same expressions, the same doubles) */
    for (int j = (int)fmax(0.0, floor((lo - 1.0) / d)); n < 64; j++) {
        double a = 1.0 + j * d;
        if (a > hi) break;
        if (a >= lo) tmp[n++] = a;
    }
    for (int j = 1; n < 64; j++) {
        double a = 1.0 + j * (-d);
        if (a < lo) break;
        if (a <= hi && j >= (int)floor((1.0 - hi) / d)) tmp[n++] = a;
    }
    /* and the bifurcation points' alphas (where the barrier from the curved state is largest) */
    for (int q = 0; q < c->npf && n < 64; q++)
        if (c->pf_alpha[q] >= lo && c->pf_alpha[q] <= hi) tmp[n++] = c->pf_alpha[q];
    /* sort ascending, then keep (a0, a1] in the direction of travel */
    for (int i = 1; i < n; i++) for (int k = i; k > 0 && tmp[k] < tmp[k - 1]; k--) { double s = tmp[k]; tmp[k] = tmp[k - 1]; tmp[k - 1] = s; }
    int m = 0;
    if (a1 > a0) { for (int i = 0; i < n && m < max; i++) if (tmp[i] > a0 && tmp[i] <= a1) out[m++] = tmp[i]; }
    else { for (int i = n - 1; i >= 0 && m < max; i--) if (tmp[i] < a0 && tmp[i] >= a1) out[m++] = tmp[i]; }
    return m;
}

/* The equilibria at the grid alphas the chord P -> Q crosses (Newton at fixed alpha from the chord);
 * a point is kept if Newton converges, where P and Q are alike in stability to a state of the same
 * stability (not the other branch of a nearby fold), and close to the chord (at most a quarter of
 * the step away) unless all three are stable. */
static int grid_points(sc_t *c, const sd_bpoint *P, const sd_bpoint *Q, double h, double lamP, double lamQ, int id)
{
    double ag[64];
    int ng = grid_between(c, P->alpha, Q->alpha, ag, 64);
    const double tol = c->p->lambda_tol;
    for (int i = 0; i < ng; i++) {
        double s = (ag[i] - P->alpha) / (Q->alpha - P->alpha), lam[2];
        if (ag[i] == Q->alpha) continue; /* Q itself is recorded as it is */
        for (int k = 0; k < c->n3; k++) c->xw[k] = P->x[k] + s * (Q->x[k] - P->x[k]);
        memcpy(c->t, c->xw, sizeof(double) * (size_t)c->n3);
        char e[256] = "";
        sd_newton_info ni;
        int r = sd_branch_newton(c->bd, ag[i], c->xw, c->p->newton_tol, 30, &ni, e, sizeof e);
        c->newton_it += ni.iter; c->hessians += ni.hessians;
        if (r) continue;
        if (sd_branch_modes_current(c->bd, c->xw, c->nev, lam, NULL, e, sizeof e)) { snprintf(c->err, sizeof c->err, "stability at alpha = %.8f: %s", ag[i], e); return 1; }
        if ((lamP > -tol) == (lamQ > -tol) && (lam[0] > -tol) != (lamP > -tol)) continue;
        /* near the chord, unless P, Q and the point are all stable: a nearly free mode (the free
         * disk's saddle can turn in its plane at almost no cost, lambda ~ 1e-9) lets Newton move
         * far along it to an equilibrium of the same stability and energy */
        if (wdist(c, c->xw, c->t) > 0.25 * h && !(lamP > -tol && lamQ > -tol && lam[0] > -tol)) continue;
        int special = 0;
        for (int q = 0; q < c->npf; q++) special |= ag[i] == c->pf_alpha[q];
        if (add_row(c, ag[i], c->xw, P->ta + s * (Q->ta - P->ta), lam, id, special ? 2 : 1)) return 1;
    }
    return 0;
}

/* Follow the branch born at (xc, ac) along sgn phi until it leaves [alpha_min, alpha_max], returns
 * to the flat state, or cannot be continued (a warning then). Branch number id. */
static int follow(sc_t *c, const double *xc, double ac, const double *phi, double sgn, int id)
{
    const sd_params *p = c->p;
    const int n3 = c->n3;
    char e[512] = "";
    double *buf = malloc(sizeof(double) * (size_t)n3 * 4), lamP[2], lamQ[2];
    if (!buf) { snprintf(c->err, sizeof c->err, "out of memory"); return 1; }
    sd_bpoint P = {0, 0, buf, buf + n3}, Q = {0, 0, buf + 2 * n3, buf + 3 * n3};
    double n2 = 0, ninf = 0;
    for (int k = 0; k < n3; k++) { n2 += phi[k] * phi[k]; ninf = fmax(ninf, fabs(phi[k])); }
    n2 = sqrt(n2);
    memcpy(P.x, xc, sizeof(double) * (size_t)n3);
    P.alpha = ac;
    P.ta = 0;
    for (int k = 0; k < n3; k++) P.tx[k] = sgn * phi[k] / (n2 * sqrt(c->w));
    /* the first step: the mode's largest displacement a tenth of sweep.dz_flat, and shorter if
     * the corrector fails (it wanders far in alpha when the branch is steep, into v_pot's wall) */
    double h = 0.1 * p->dz_flat * sqrt(c->w) * n2 / ninf;
    sd_newton_info ni;
    int r = 1;
    for (int tries = 0; r && tries < 8; tries++, h *= 0.5) {
        if (sd_branch_hessian(c->bd, ac, xc, e, sizeof e)) { r = 2; break; }
        c->hessians++;
        e[0] = 0;
        r = sd_branch_arc_step(c->bd, &P, h, &Q, p->newton_tol, &ni, e, sizeof e);
        c->newton_it += ni.iter; c->hessians += ni.hessians;
    }
    if (r) {
        fprintf(stderr, "%swarning: branch switching at alpha = %.8f (%s side): %s\n", sd_msg_prefix(), ac, sgn > 0 ? "+" : "-", e[0] ? e : "the corrector did not converge");
        free(buf);
        return 0;
    }
    /* the branch starts at the bifurcation point itself */
    double l0[2] = {0.0, NAN};
    if (sd_branch_modes(c->bd, ac, xc, c->nev, l0, NULL, e, sizeof e) || add_row(c, ac, xc, 0.0, l0, id, 0)) goto fail;
    if (sd_branch_modes(c->bd, Q.alpha, Q.x, c->nev, lamQ, NULL, e, sizeof e) || add_row(c, Q.alpha, Q.x, Q.ta, lamQ, id, 0)) goto fail;
    c->hessians += 2;
    const double dz0 = height(c, Q.x);
    double dzmax = dz0;
    sd_bpoint tmp = P; P = Q; Q = tmp;
    memcpy(lamP, lamQ, sizeof lamP);
    h = c->ds_max;
    const double cmin = sd_branch_turn_cos((c->amax - c->amin) / p->d_alpha);
    const char *why = "";
    int after_fold = 0; /* the step after a located fold starts at dalpha/ds ~ 0: its sign says nothing */
    const int budget = 3 * (int)((c->amax - c->amin) / p->d_alpha + 1.5) + 100;
    for (int np = 0;; np++) {
        /* a budget of three steps per grid point of the range (and 100): a nearly free mode (the
         * free saddle's in-plane rotation, lambda ~ 1e-9) turns the tangent quickly and the steps
         * crawl in alpha; the branch then ends with a warning rather than take hours */
        if (np > budget) { why = "step budget (3 per grid point of the alpha range) used up: the tangent turns fast here"; break; }
        r = sd_branch_follow_step(c->bd, &P, &h, c->ds_max, cmin, SD_FOLD_TURN_ANY, &Q, p->newton_tol, &ni, &c->newton_it, &c->hessians, e, sizeof e);
        if (r) { why = e[0] ? e : "the arclength step did not converge"; break; }
        int end = 0, fold = 0;
        if (Q.alpha > c->amax || Q.alpha < c->amin) {
            /* land on the end of the range: Newton there from the tangent predictor */
            double ae = Q.alpha > c->amax ? c->amax : c->amin;
            for (int k = 0; k < n3; k++) Q.x[k] = P.x[k] + (ae - P.alpha) / P.ta * P.tx[k];
            r = sd_branch_newton(c->bd, ae, Q.x, p->newton_tol, 40, &ni, e, sizeof e);
            c->newton_it += ni.iter; c->hessians += ni.hessians;
            if (r) { why = "Newton at the end of the alpha range did not converge"; break; }
            Q.alpha = ae;
            if (sd_branch_orient(c->bd, &Q, &P, 0, e, sizeof e)) { why = e; break; }
            end = 1;
        } else if (P.ta * Q.ta < 0 && !after_fold) {
            /* passed a fold: locate it */
            if (sd_branch_fold(c->bd, &P, h, &Q, p->newton_tol, 1e-10, e, sizeof e)) { why = e; break; }
            fold = 1;
        }
        if (sd_branch_modes_current(c->bd, Q.x, c->nev, lamQ, NULL, e, sizeof e)) { snprintf(c->err, sizeof c->err, "stability: %s", e); goto fail; }
        /* the grid points on the chord (their Newton solves move bd's Hessian; Q's modes are taken first) */
        memcpy(c->lam, lamQ, sizeof lamQ);
        if (grid_points(c, &P, &Q, h, lamP[0], lamQ[0], id)) goto fail;
        if (add_row(c, Q.alpha, Q.x, Q.ta, lamQ, id, end)) goto fail;
        if (fold && c->nfold < MAX_FOLDS) {
            fold_t *f = &c->fold[c->nfold++];
            f->branch = id; f->alpha = Q.alpha; f->lam = lamQ[0]; f->ta = Q.ta; f->E = c->col[K_E][c->n - 1];
            if (flat_energy(c, Q.alpha, &f->E_flat)) goto fail;
            fprintf(stderr, "%scontinuation: fold of branch %d at alpha = %.10f (lambda_min = %.3g, dalpha/ds = %.3g)\n", sd_msg_prefix(), id, Q.alpha, lamQ[0], Q.ta);
        }
        double dz = height(c, Q.x);
        dzmax = fmax(dzmax, dz);
        if (end) break;
        if (dzmax > 4.0 * dz0 && dz < dz0) { why = ""; fprintf(stderr, "%scontinuation: branch %d returns to the flat state near alpha = %.8f\n", sd_msg_prefix(), id, Q.alpha); break; }
        tmp = P; P = Q; Q = tmp;
        memcpy(lamP, lamQ, sizeof lamP);
        after_fold = fold;
        /* (after a fold the step restarts from at least 1e-3 ds_max: the bisection's last step is tiny) */
        h = fmax(fmin(c->ds_max, 1.5 * h), fold ? 1e-3 * c->ds_max : 0.0);
    }
    if (why[0]) fprintf(stderr, "%swarning: branch %d ends at alpha = %.8f: %s\n", sd_msg_prefix(), id, P.alpha, why);
    free(buf);
    return 0;
fail:
    if (!c->err[0]) snprintf(c->err, sizeof c->err, "branch %d: %s", id, e);
    free(buf);
    return 1;
}

/* ---- the task ------------------------------------------------------------------------- */

/* nearest vertex to (px, py) among the rim (rim = 1) or all vertices */
static int nearest_vertex(const sd_mesh *m, double px, double py, int rim)
{
    int best = -1;
    double bd = INFINITY;
    for (int i = 0; i < m->nv; i++) {
        if (rim && !m->boundary[i]) continue;
        double d = hypot(m->x0[3 * i] - px, m->x0[3 * i + 1] - py);
        if (d < bd) { bd = d; best = i; }
    }
    return best;
}

/* the lowest eigenvalue outside the rigid modes of the ungauged Hessian at x (the gauge check) */
static int nonrigid_lambda(sc_t *c, const sd_model *mfree, double alpha, const double *x, double *lnr)
{
    sd_hess *hs = sd_hess_create(c->m);
    char e[256] = "";
    int rc = 0;
    sd_model_set_alpha((sd_model *)mfree, alpha);
    if (!hs || sd_hess_compute(hs, mfree, x, 0.0) || sd_hess_lowest(hs, x, NULL, lnr, e, sizeof e)) {
        snprintf(c->err, sizeof c->err, "gauge check at alpha = %.8f: %s", alpha, e[0] ? e : "Hessian failed");
        rc = 1;
    }
    sd_hess_free(hs);
    return rc;
}

/* The energy barriers (see the header): at every grid alpha where an unstable curved state separates
 * a stable flat state from a stable curved one, at the bifurcation points and at the folds of the
 * branches with an unstable part; ascending alpha. */
typedef struct {
    int n;
    double *alpha, *Eu, *dflat, *ddome; /* alpha, E of the unstable state, Delta E out of the flat state and out of the dome */
} barriers_t;

static void barriers_free(barriers_t *B) { free(B->alpha); free(B->Eu); free(B->dflat); free(B->ddome); }

/* Returns 0, or 1 (out of memory). */
static int barriers(const sc_t *c, barriers_t *B)
{
    const sd_params *p = c->p;
    const size_t nbmax = (size_t)c->n + MAX_FOLDS + MAX_PF;
    int nb = 0;
    B->alpha = malloc(sizeof(double) * nbmax); B->Eu = malloc(sizeof(double) * nbmax);
    B->dflat = malloc(sizeof(double) * nbmax); B->ddome = malloc(sizeof(double) * nbmax);
    if (!B->alpha || !B->Eu || !B->dflat || !B->ddome) return 1;
    {
        double *const *C = c->col;
        for (int r = 0; r < c->n; r++) {
            /* (an unstable state near the bifurcation point can be lower than dz_flat: it is the
             * branch, not the height, that tells it from the flat state) */
            if (C[K_BRANCH][r] < 1 || !C[K_GRID][r] || C[K_STABLE][r]) continue;
            double a = C[K_ALPHA][r], Eu = C[K_E][r], Ef = NAN, Ed = NAN;
            int dup = 0;
            for (int q = 0; q < nb; q++) if (B->alpha[q] == a) { dup = 1; if (Eu < B->Eu[q]) B->Eu[q] = Eu; }
            if (dup) continue;
            for (int q = 0; q < c->n; q++) {
                if (C[K_ALPHA][q] != a || !C[K_GRID][q] || !C[K_STABLE][q]) continue;
                if (C[K_BRANCH][q] == 0) Ef = C[K_E][q];
                else if (C[K_DZ][q] > p->dz_flat && !(Ed <= C[K_E][q])) Ed = C[K_E][q];
            }
            if (!isfinite(Ef) || !isfinite(Ed)) continue;
            B->alpha[nb] = a; B->Eu[nb] = Eu; B->dflat[nb] = Ef; B->ddome[nb] = Ed; nb++;
        }
        /* the bifurcation points: the unstable state is the flat one itself (Delta E_flat = 0), the
         * barrier from a stable curved state there is the largest of its side */
        for (int q = 0; q < c->npf; q++) {
            double a = c->pf_alpha[q], Ef = NAN, Ed = NAN;
            for (int r = 0; r < c->n; r++) {
                if (C[K_ALPHA][r] != a) continue;
                if (C[K_BRANCH][r] == 0) Ef = C[K_E][r];
                else if (C[K_GRID][r] == 2 && C[K_STABLE][r] && C[K_DZ][r] > p->dz_flat && !(Ed <= C[K_E][r])) Ed = C[K_E][r];
            }
            if (!isfinite(Ef) || !isfinite(Ed) || !(Ed < Ef)) continue;
            B->alpha[nb] = a; B->Eu[nb] = Ef; B->dflat[nb] = Ef; B->ddome[nb] = Ed; nb++;
        }
        /* the folds of the branches with an unstable part: their end points (Delta E_dome = 0 there) */
        for (int f = 0; f < c->nfold; f++) {
            int has = 0;
            for (int r = 0; r < c->n; r++)
                if (C[K_BRANCH][r] == c->fold[f].branch && !C[K_STABLE][r]) has = 1; /* (any row: a narrow band may hold no grid alpha) */
            /* ... and a stable flat state there (the nearest flat row) */
            int nr_ = -1;
            for (int r = 0; r < c->n; r++)
                if (C[K_BRANCH][r] == 0 && (nr_ < 0 || fabs(C[K_ALPHA][r] - c->fold[f].alpha) < fabs(C[K_ALPHA][nr_] - c->fold[f].alpha))) nr_ = r;
            if (!has || nr_ < 0 || !C[K_STABLE][nr_] || !isfinite(c->fold[f].E_flat)) continue;
            B->alpha[nb] = c->fold[f].alpha; B->Eu[nb] = c->fold[f].E; B->dflat[nb] = c->fold[f].E_flat; B->ddome[nb] = c->fold[f].E; nb++;
        }
        /* ascending alpha */
        for (int i = 1; i < nb; i++)
            for (int k = i; k > 0 && B->alpha[k] < B->alpha[k - 1]; k--) {
                double *arr[4] = {B->alpha, B->Eu, B->dflat, B->ddome};
                for (int q = 0; q < 4; q++) { double t = arr[q][k]; arr[q][k] = arr[q][k - 1]; arr[q][k - 1] = t; }
            }
        for (int i = 0; i < nb; i++) { B->dflat[i] = B->Eu[i] - B->dflat[i]; B->ddome[i] = B->Eu[i] - B->ddome[i]; }
    }
    B->n = nb;
    return 0;
}

/* continuation/, barrier/, mesh/ and the results. Returns 0, or non-zero (message in err). */
static int write_output(sc_t *c, const sd_mesh *m, const barriers_t *B, sd_h5 *h, char *err, size_t errlen)
{
    const sd_params *p = c->p;
    int rc = 0;
    {
        char path[96];
        for (int k = 0; k < K_NCOL && !rc; k++) {
            if (k == K_EPOT && !p->attraction) continue;
            snprintf(path, sizeof path, "continuation/%s", k_name[k]);
            if (sd_h5_series(h, path, c->col[k], (size_t)c->n, k_unit[k], k_desc[k])) rc = 1;
        }
        if (!rc && B->n > 0 &&
            (sd_h5_series(h, "barrier/alpha", B->alpha, (size_t)B->n, "1", "swelling factor (the sweep grid, and the folds)") ||
             sd_h5_series(h, "barrier/E_unstable", B->Eu, (size_t)B->n, "k_out R^2", "energy of the lowest unstable curved state at this alpha") ||
             sd_h5_series(h, "barrier/dE_flat", B->dflat, (size_t)B->n, "k_out R^2", "barrier from the stable flat state: E_unstable - E_flat") ||
             sd_h5_series(h, "barrier/dE_dome", B->ddome, (size_t)B->n, "k_out R^2", "barrier from the stable curved state: E_unstable - E_dome")))
            rc = 1;
        sd_h5_attr_int(h, "mesh", "vertices", m->nv);
        sd_h5_attr_int(h, "mesh", "edges", m->ne);
        sd_h5_attr_int(h, "mesh", "triangles", m->nt);
        sd_h5_array2(h, "mesh/x0", m->x0, (size_t)m->nv, 3, "R", "flat reference positions");
        sd_h5_iarray2(h, "mesh/triangles", m->tri, (size_t)m->nt, 3, "vertex indices, counter-clockwise from +z");
        /* results */
        double bmax_f = NAN, bmax_d = NAN;
        for (int i = 0; i < B->n; i++) {
            if (!(bmax_f >= B->dflat[i])) bmax_f = B->dflat[i];
            if (!(bmax_d >= B->ddome[i])) bmax_d = B->ddome[i];
        }
        /* the thresholds by sd_critical_alpha (task critical), for comparison */
        double crit[2] = {NAN, NAN};
        int nfe;
        char e2[256] = "";
        if (p->alpha_max > 1.0 && sd_critical_alpha(m, p, p->k_ratio, p->gamma_FvK, p->kappa_from_in, p->alpha_max, &crit[0], &nfe, e2, sizeof e2))
            fprintf(stderr, "%swarning: critical alpha (alpha > 1): %s\n", sd_msg_prefix(), e2), crit[0] = NAN;
        if (!c->framed && p->alpha_min < 1.0 && sd_critical_alpha(m, p, p->k_ratio, p->gamma_FvK, p->kappa_from_in, p->alpha_min, &crit[1], &nfe, e2, sizeof e2))
            fprintf(stderr, "%swarning: critical alpha (alpha < 1): %s\n", sd_msg_prefix(), e2), crit[1] = NAN;
        double pf_up = NAN, pf_dn = NAN;
        for (int q = 0; q < c->npf; q++) {
            if (c->pf_side[q] > 0 && !isfinite(pf_up)) pf_up = c->pf_alpha[q];
            if (c->pf_side[q] < 0 && !isfinite(pf_dn)) pf_dn = c->pf_alpha[q];
        }
        /* the fold of branch 1 (framed disk: where the dome ends on decreasing alpha) */
        const fold_t *f1 = NULL;
        for (int f = 0; f < c->nfold; f++) if (c->fold[f].branch == 1) { f1 = &c->fold[f]; break; }
        struct { const char *n; double v; const char *u, *d; } R[32];
        int nr = 0;
#define RES(N, V, U, D) do { R[nr].n = (N); R[nr].v = (V); R[nr].u = (U); R[nr].d = (D); nr++; } while (0)
        if (c->framed) {
            RES("alpha_c_f", pf_up, "1", "flat framed state unstable above: the bifurcation point on the continued flat branch (root of lambda_min)");
            RES("alpha_c_f_cont", pf_up, "1", "the same, under the name fig-8-results.tsv gives it beside the kick sweep's alpha_c_f");
            RES("alpha_c_f_critical", crit[0], "1", "the same threshold by task critical's root finder (sd_critical_alpha), for comparison");
            RES("alpha_c3_f", f1 ? f1->alpha : NAN, "1", "flat again on decreasing alpha: the fold of the dome branch (where it ends)");
            RES("alpha_c3_f_fold", f1 ? f1->alpha : NAN, "1", "the fold of the branch born at alpha_c_f (dalpha/ds = 0)");
            RES("lambda_fold", f1 ? f1->lam : NAN, "k_out", "lowest Hessian eigenvalue at the located fold (0 at an exact fold)");
            RES("dalpha_ds_fold", f1 ? f1->ta : NAN, "1", "alpha component of the unit tangent at the located fold (0 at an exact fold)");
            RES("barrier_flat_max", bmax_f, "k_out R^2", "largest barrier from the flat state to the unstable branch in the genuine band (at the fold)");
            RES("barrier_dome_max", bmax_d, "k_out R^2", "largest barrier from the dome to the unstable branch in the genuine band");
        } else {
            RES("alpha_c_e", pf_up, "1", "flat state unstable above: the bifurcation point on the continued flat branch (root of lambda_min)");
            RES("alpha_c_e_cont", pf_up, "1", "the same, under the name fig-5-results.tsv gives it beside the kick sweep's alpha_c_e");
            RES("alpha_c_e_critical", crit[0], "1", "the same threshold by sd_critical_alpha (in-plane relaxed flat state, out-of-plane block)");
            RES("alpha_c_h", pf_dn, "1", "flat state unstable below: the bifurcation point on the continued flat branch");
            RES("alpha_c_h_cont", pf_dn, "1", "the same, under the name fig-5-results.tsv gives it beside the kick sweep's alpha_c_h");
            RES("alpha_c_h_critical", crit[1], "1", "the same threshold by sd_critical_alpha");
            for (int g = 0; g < c->ngauge && g < 2; g++) {
                RES(g ? "gauge_check_lambda_2" : "gauge_check_lambda_1", c->gauge_l[g], "k_out", "lowest eigenvalue of the gauged Hessian at an end of the flat branch");
                RES(g ? "gauge_check_lambda_nonrigid_2" : "gauge_check_lambda_nonrigid_1", c->gauge_lnr[g], "k_out", "lambda_nonrigid of the ungauged Hessian at the same state (same sign)");
            }
            if (c->nfold > 0) RES("alpha_fold_1", c->fold[0].alpha, "1", "the first fold found on a bifurcating branch");
        }
        RES("branches", (double)(c->nbranch + 1), "1", "branches traced (the flat branch and those born at its bifurcation points)");
        RES("folds", (double)c->nfold, "1", "folds located on the branches");
        RES("points", (double)c->n, "1", "equilibria written (group continuation)");
        RES("newton_iterations", (double)(c->newton_it + c->flat->fb.newton_it), "1", "Newton iterations in the whole run");
        RES("hessians", (double)(c->hessians + c->flat->fb.hessians), "1", "Hessians computed (the term-by-term Hessian of stability.h)");
        RES("d_alpha", p->d_alpha, "1", "sweep grid step (the points comparable with the kick sweep)");
        RES("dz_flat", p->dz_flat, "R", "height below which a shape counts as flat");
#undef RES
        for (int q = 0; q < nr && !rc; q++)
            if (isfinite(R[q].v) && sd_h5_result(h, R[q].n, R[q].v, R[q].u, R[q].d)) rc = 1;
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
    }
    return rc;
}

/* The branches born at the flat branch's bifurcation points, each followed by follow(): both signs
 * of the critical mode when the attraction breaks the mirror symmetry z -> -z; else one (the other
 * is its mirror image). x: scratch. Returns 0, or non-zero (message in err). */
static int bifurcating_branches(sc_t *c, const sd_rings *rings, double *x, char *err, size_t errlen)
{
    const sd_params *p = c->p;
    for (int q = 0; q < c->npf; q++) {
        double ac = c->pf_alpha[q];
        /* the flat state at the bifurcation point, and its critical mode */
        int best = -1;
        for (int k = 0; k < c->nflat; k++) if (c->flat_a[k] == ac) best = k;
        memcpy(x, c->flat_x + (size_t)best * c->n3, sizeof(double) * (size_t)c->n3);
        char e[256] = "";
        /* the critical cluster of equal eigenvalues (a degenerate pair on the symmetric lattice is
         * resolved by the fixed rule of modes.h), its mean z positive first (a dome towards +z, as
         * the paper's); the modes above it only tell where the cluster ends */
        double lam[CRIT_NEV];
        sd_seed_info si;
        if (sd_branch_modes(c->bd, ac, x, CRIT_NEV, lam, c->vec, e, sizeof e) ||
            sd_seed_select(rings, c->n3, CRIT_NEV, 1, lam, c->vec, SD_SEED_LOWEST, 0, c->vec, &si, e, sizeof e)) {
            snprintf(err, errlen, "critical mode at alpha = %.8f: %s", ac, e); return 1;
        }
        c->hessians++;
        const double sg = 1.0;
        int nsides = p->attraction ? 2 : 1;
        for (int sd = 0; sd < nsides; sd++) {
            int id = ++c->nbranch;
            if (follow(c, x, ac, c->vec, sd == 0 ? sg : -sg, id)) { snprintf(err, errlen, "%s", c->err); return 1; }
        }
    }
    return 0;
}

/* The gauge check on the free disk: at the last flat grid point of each direction (and where the
 * flat branch crosses alpha = 1) the signs of the gauged lambda_min and of the ungauged
 * lambda_nonrigid (of mfree) agree; the pairs go to c->gauge_l, c->gauge_lnr. Returns 0, or non-zero. */
static int gauge_check(sc_t *c, sd_model *mfree, char *err, size_t errlen)
{
    for (int k = 0; k < c->nflat && c->ngauge < MAX_PF * 2; k++) {
        if (k != c->nflat - 1 && !(k + 1 < c->nflat && (c->flat_a[k + 1] - 1.0) * (c->flat_a[k] - 1.0) < 0)) continue;
        const double *xf = c->flat_x + (size_t)k * c->n3;
        double lnr, lam[2];
        char e[256] = "";
        if (sd_branch_modes(c->bd, c->flat_a[k], xf, 1, lam, NULL, e, sizeof e) || nonrigid_lambda(c, mfree, c->flat_a[k], xf, &lnr)) {
            snprintf(err, errlen, "%s", c->err[0] ? c->err : e); return 1;
        }
        c->gauge_l[c->ngauge] = lam[0];
        c->gauge_lnr[c->ngauge++] = lnr;
    }
    return 0;
}

sd_status sd_task_sweep_cont(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    const sd_params *p = &s->p;
    sc_t c = {.p = p, .pr = pr, .nev = 2};
    sd_mesh *m = NULL;
    sd_model *mfree = NULL;
    int rc = 0;
    double *x = NULL;
    sd_rings rings = {0};
    if (sd_mesh_disk(&m, p->n_B, p->R_in, err, errlen)) return SD_ERROR;
    c.m = m;
    c.n3 = 3 * m->nv;
    c.framed = p->framed;
    c.w = 1.0 / m->nv;
    /* the ends of the range: the last grid points (as the kick sweep's) */
    c.amin = p->alpha_min < 1.0 ? 1.0 + floor((1.0 - p->alpha_min) / p->d_alpha + 1e-9) * (-p->d_alpha) : 1.0;
    c.amax = p->alpha_max > 1.0 ? 1.0 + floor((p->alpha_max - 1.0) / p->d_alpha + 1e-9) * p->d_alpha : 1.0;
    c.ds_max = sqrt(2.0) * p->d_alpha;
    c.md = sd_model_create(m, p->k_ratio, p->gamma_FvK, p->kappa_from_in);
    x = malloc(sizeof(double) * (size_t)c.n3);
    c.xw = malloc(sizeof(double) * (size_t)c.n3);
    c.xw2 = malloc(sizeof(double) * (size_t)c.n3);
    c.t = malloc(sizeof(double) * (size_t)c.n3);
    c.lam = malloc(sizeof(double) * 4);
    c.vec = malloc(sizeof(double) * (size_t)c.n3 * CRIT_NEV);
    c.xc = malloc(sizeof(double) * (size_t)c.n3);
    if (!c.md || !x || !c.xw || !c.xw2 || !c.t || !c.lam || !c.vec || !c.xc || sd_rings_init(&rings, m, p->n_B / 4 > 4 ? p->n_B / 4 : 4)) {
        snprintf(err, errlen, "out of memory"); rc = 1; goto done;
    }
    c.md->swell = p->swell_mode ? SD_SWELL_HOMOGENEOUS : SD_SWELL_INNER_OUTER;
    if (p->framed) {
        if (sd_model_frame(c.md, p->frame_slope, p->attraction, p->lj_epsilon, p->lj_sigma, p->R_c, p->lj_weight_star)) {
            snprintf(err, errlen, "out of memory"); rc = 1; goto done;
        }
    } else {
        /* the gauge of the free disk (see the header), held through md->fixed so that every
         * Hessian is that of the free coordinates and no rigid mode is left to deflate */
        int ic = nearest_vertex(m, 0, 0, 0), r0 = nearest_vertex(m, 1, 0, 1);
        int r1 = nearest_vertex(m, cos(2 * M_PI / 3), sin(2 * M_PI / 3), 1), r2 = nearest_vertex(m, cos(4 * M_PI / 3), sin(4 * M_PI / 3), 1);
        int gi[6] = {3 * ic, 3 * ic + 1, 3 * r0 + 1, 3 * r0 + 2, 3 * r1 + 2, 3 * r2 + 2};
        c.md->fixed = calloc((size_t)c.n3, sizeof(int));
        mfree = sd_model_create(m, p->k_ratio, p->gamma_FvK, p->kappa_from_in);
        if (!c.md->fixed || !mfree) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
        mfree->swell = c.md->swell;
        for (int k = 0; k < 6; k++) c.md->fixed[gi[k]] = 1;
    }
    /* the flat branch: its tangent from the held workspace's Hessian, nev eigenvalues per point; bd also
     * follows the bifurcating branches */
    c.flat = sd_flatinst_create(c.md, SD_FLAT_TANGENT_HELD, c.nev, p->newton_tol);
    if (!c.flat) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    c.bf = c.flat->fb.held;
    c.bd = c.flat->fb.full;
    sd_branch_set_weight(c.bd, c.w);
    {
        char stage[96];
        long est = (long)((p->alpha_max - p->alpha_min) / p->d_alpha) * 3 + 10;
        snprintf(stage, sizeof stage, "continuation n_B=%d (%d vertices)", p->n_B, m->nv);
        sd_progress_stage(pr, stage, est);
    }
    double t0 = sd_wall_time();
    /* the flat branch, both directions */
    if ((p->alpha_max > 1.0 && flat_leg(&c, p->alpha_max, x)) || (p->alpha_min < 1.0 && flat_leg(&c, p->alpha_min, x))) {
        snprintf(err, errlen, "%s", c.err); rc = 1; goto done;
    }
    /* the flat branch's rows (both directions, written first) in ascending alpha: one curve */
    {
        int nf = 0;
        while (nf < c.n && c.col[K_BRANCH][nf] == 0) nf++;
        for (int i = 1; i < nf; i++)
            for (int k = i; k > 0 && c.col[K_ALPHA][k] < c.col[K_ALPHA][k - 1]; k--)
                for (int q = 0; q < K_NCOL; q++) { double t = c.col[q][k]; c.col[q][k] = c.col[q][k - 1]; c.col[q][k - 1] = t; }
    }
    if (bifurcating_branches(&c, &rings, x, err, errlen) || (mfree && gauge_check(&c, mfree, err, errlen))) { rc = 1; goto done; }
    fprintf(stderr, "%scontinuation: %d branches, %d points, %ld Hessians in %.1f s\n", sd_msg_prefix(), c.nbranch + 1, c.n, c.hessians + c.flat->fb.hessians, sd_wall_time() - t0);
    /* ---- barriers ---- */
    barriers_t Bv = {0};
    if (barriers(&c, &Bv)) { barriers_free(&Bv); snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    /* ---- output ---- */
    rc = write_output(&c, m, &Bv, h, err, errlen);
    barriers_free(&Bv);
    (void)nthreads;
done:
    sd_flatinst_free(c.flat);
    for (int k = 0; k < K_NCOL; k++) free(c.col[k]);
    free(c.flat_x); free(c.flat_a); free(x); free(c.xw); free(c.xw2); free(c.t); free(c.lam); free(c.vec); free(c.xc);
    sd_rings_free(&rings);
    sd_model_free(c.md);
    sd_model_free(mfree);
    sd_mesh_free(m);
    return rc ? SD_ERROR : SD_OK;
}
