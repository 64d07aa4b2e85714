/* tasks: the sweep (fig 5) and critical (fig 6) drivers. See tasks.h. */
#include "tasks.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "checkpoint.h"
#include "flat.h"
#include "energy.h"
#include "mesh.h"
#include "relax.h"
#include "stability.h"
#include "progress.h"


/* ---- sweep ---------------------------------------------------------------------------- */

enum { C_ALPHA, C_E, C_ES, C_EH, C_EK, C_EB, C_EPOT, C_DZ, C_LMIN, C_LNR, C_GNORM, C_ITER, C_NFEV, C_NCOL };
static const char *const col_name[C_NCOL] = {"alpha", "E", "E_s", "E_H", "E_K", "E_B", "E_pot", "dz", "lambda_min",
                                             "lambda_nonrigid", "grad_norm", "iterations", "evaluations"};
static const char *const col_unit[C_NCOL] = {"1", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2", "k_out R^2",
                                             "R", "k_out", "k_out", "k_out R", "1", "1"};
static const char *const col_desc[C_NCOL] = {
    "swelling factor alpha",
    "total energy E = E_s + E_B (+ E_pot)",
    "stretching (spring) energy",
    "bending energy, mean-curvature part sum_i (A_i/3) kappa 2 H_i^2",
    "bending energy, Gaussian part -sum_i (A_i/3) kappa (2/3) K_i",
    "bending energy E_H + E_K",
    "attraction energy E_pot = sum_i w_i v_pot(z_i) (framed disk)",
    "shape height max z - min z",
    "lowest Hessian eigenvalue (rigid zero modes included, as in the paper; clamped: of the free coordinates)",
    "lowest Hessian eigenvalue outside the rigid-motion subspace (clamped: = lambda_min)",
    "final |grad E| of the minimisation",
    "minimiser iterations",
    "energy+gradient evaluations of the minimisation"};

typedef struct {
    const char *name;   /* HDF5 group */
    int n;              /* points */
    double *v[C_NCOL];  /* series */
    double *pos;        /* n x 3 nv vertex positions, or NULL */
    int n3;
} leg_t;

static int leg_alloc(leg_t *L, const char *name, int n, int n3)
{
    L->name = name;
    L->n = n;
    L->n3 = n3;
    if (n3 > 0) {
        L->pos = calloc((size_t)(n > 0 ? n : 1) * (size_t)n3, sizeof(double));
        if (!L->pos) return 1;
    }
    for (int c = 0; c < C_NCOL; c++) {
        L->v[c] = calloc((size_t)(n > 0 ? n : 1), sizeof(double));
        if (!L->v[c]) return 1;
    }
    return 0;
}

static void leg_free(leg_t *L)
{
    free(L->pos);
    for (int c = 0; c < C_NCOL; c++) free(L->v[c]);
}

/* One direction: legs out (1 -> alpha_end) and back (-> 1), continuing from the same state. */
typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    double alpha_end;
    unsigned long seed;
    leg_t out, back;
    int failed;
    char err[256];
    long done;
    int n_maxiter, n_rounding; /* points whose minimisation did not reach relax.grad_tol */
    int n_floor;               /* ... of them, at the rounding limit within reach of its floor (relax.h) */
    double worst_g, worst_alpha;
    int d; /* which direction (0: alpha > 1, 1: alpha < 1): names its checkpoint file */
} sweep_dir_t;

/* ---- checkpoints (snapdisk run --resume, checkpoint.h) ----------------------------------
 * A sweep direction saves its whole state as OUT.h5.ckpt<d>: the points done, the shape, the RNG
 * state, the series so far and the convergence counters. That is all a point depends on (the
 * minimiser, Hessian and ARPACK start afresh at each point), so a resumed run gives the same
 * dataset as an uninterrupted one. */
enum { CK_NPARTS = 7 + 2 * (C_NCOL + 1) };

/* the parts of a direction's checkpoint; returns their count */
static int ck_parts(sweep_dir_t *b, gsl_rng *rng, double *x, sd_ckpt_part *pt)
{
    int n = 0;
    pt[n++] = (sd_ckpt_part){&b->n_maxiter, sizeof b->n_maxiter};
    pt[n++] = (sd_ckpt_part){&b->n_rounding, sizeof b->n_rounding};
    pt[n++] = (sd_ckpt_part){&b->n_floor, sizeof b->n_floor};
    pt[n++] = (sd_ckpt_part){&b->worst_g, sizeof b->worst_g};
    pt[n++] = (sd_ckpt_part){&b->worst_alpha, sizeof b->worst_alpha};
    pt[n++] = (sd_ckpt_part){gsl_rng_state(rng), gsl_rng_size(rng)};
    pt[n++] = (sd_ckpt_part){x, sizeof(double) * 3 * (size_t)b->m->nv};
    leg_t *legs[2] = {&b->out, &b->back};
    for (int l = 0; l < 2; l++) {
        for (int c = 0; c < C_NCOL; c++) pt[n++] = (sd_ckpt_part){legs[l]->v[c], sizeof(double) * (size_t)legs[l]->n};
        pt[n++] = (sd_ckpt_part){legs[l]->pos, legs[l]->pos ? sizeof(double) * (size_t)legs[l]->n * (size_t)legs[l]->n3 : 0};
    }
    return n;
}

static int sweep_point(sweep_dir_t *b, sd_model *md, sd_hess *hs, gsl_rng *rng, double *x, double alpha, leg_t *L, int k)
{
    const sd_params *p = b->p;
    sd_model_set_alpha(md, alpha);
    sd_kick(x, b->m->nv, p->delta_max, rng, md->fixed);
    sd_relax_info info;
    sd_status st = sd_relax(md, x, md->fixed, p->grad_tol, p->max_iter, &info);
    if (st == SD_ERROR) {
        snprintf(b->err, sizeof b->err, "minimisation failed at alpha = %.6g: energy not finite%s", alpha,
                 md->w_att ? " (a vertex reached the singular wall of v_pot below the frame)" : "");
        return 1;
    }
    double parts[SD_NTERMS];
    double E = sd_model_energy(md, x, NULL, parts);
    double lmin = NAN, lnr = NAN;
    if (p->hessian) {
        char e2[200] = "";
        if (sd_hess_compute(hs, md, x, 0.0) || sd_hess_lowest(hs, x, &lmin, &lnr, e2, sizeof e2)) {
            snprintf(b->err, sizeof b->err, "Hessian at alpha = %.6g: %s", alpha, e2[0] ? e2 : "energy not finite");
            return 1;
        }
    }
    if (info.gnorm >= p->grad_tol) {
        /* a point at the line search's rounding limit within SD_RELAX_FLOOR_FACTOR of its rounding
         * floor (relax.h; with the Hessian's bound on its largest eigenvalue) went as far as double
         * precision takes L-BFGS: counted apart, not warned of; the others are */
        if (info.rounding && p->hessian && info.gnorm < SD_RELAX_FLOOR_FACTOR * sd_relax_floor(parts, sd_hess_gershgorin(hs)))
            b->n_floor++;
        else {
            if (!info.rounding) b->n_maxiter++; else b->n_rounding++;
            if (info.gnorm > b->worst_g) { b->worst_g = info.gnorm; b->worst_alpha = alpha; }
        }
    }
    double row[C_NCOL] = {alpha, E, parts[SD_TERM_STRETCH], parts[SD_TERM_BEND_H], parts[SD_TERM_BEND_K],
                          parts[SD_TERM_BEND_H] + parts[SD_TERM_BEND_K], parts[SD_TERM_ATTRACT], sd_shape_height(b->m, x), lmin, lnr,
                          info.gnorm, info.iter, (double)info.nfev};
    for (int c = 0; c < C_NCOL; c++) {
        if (!isfinite(row[c]) && !((c == C_LMIN || c == C_LNR) && !p->hessian)) {
            snprintf(b->err, sizeof b->err, "non-finite %s at alpha = %.6g: numerical blow-up", col_name[c], alpha);
            return 1;
        }
        L->v[c][k] = row[c];
    }
    if (L->pos) memcpy(L->pos + (size_t)k * (size_t)L->n3, x, sizeof(double) * (size_t)L->n3);
    return 0;
}

static void run_branch(sweep_dir_t *b, sd_progress *pr)
{
    const sd_mesh *m = b->m;
    const sd_params *p = b->p;
    sd_model *md = sd_scene_model(m, p, p->k_ratio, p->gamma_FvK, p->kappa_from_in);
    sd_hess *hs = p->hessian ? sd_hess_create(m) : NULL;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    double *x = malloc(sizeof(double) * 3 * (size_t)m->nv);
    if (!md || (p->hessian && !hs) || !rng || !x) {
        snprintf(b->err, sizeof b->err, "out of memory");
        b->failed = 1;
        goto done;
    }
    gsl_rng_set(rng, b->seed);
    memcpy(x, m->x0, sizeof(double) * 3 * (size_t)m->nv);
    const double da = b->alpha_end >= 1.0 ? p->d_alpha : -p->d_alpha;
    /* the points in order: out: alpha_k = 1 + k da, k = 0..n-1 ; back: alpha = 1 + (n-2-k) da */
    const int npts = b->out.n + b->back.n;
    sd_ckpt_part ck[CK_NPARTS];
    const int nck = ck_parts(b, rng, x, ck);
    char tag[4];
    snprintf(tag, sizeof tag, "%d", b->d);
    long start = sd_ckpt_resuming() && npts > 0 ? sd_ckpt_load(tag, ck, nck) : 0;
    if (start > npts) start = 0;
    if (start > 0) {
#pragma omp critical(progress)
        fprintf(stderr, "%s%s: resumed from its checkpoint after %ld of %d points\n", sd_msg_prefix(), b->out.name, start, npts);
    }
    double last_ck = sd_wall_time();
    for (int g = 0; g < npts && !b->failed; g++) {
        int back = g >= b->out.n, k = back ? g - b->out.n : g;
        leg_t *L = back ? &b->back : &b->out;
        double a = back ? 1.0 + (b->out.n - 2 - k) * da : 1.0 + k * da;
        if (g >= start && sweep_point(b, md, hs, rng, x, a, L, k)) b->failed = 1;
        if (!b->failed && g >= start && g + 1 < npts && sd_ckpt_due(&last_ck)) sd_ckpt_save(tag, g + 1, ck, nck);
#pragma omp critical(progress)
        {
            char what[96];
            snprintf(what, sizeof what, "alpha=%.4f dz=%.3g%s", a, L->v[C_DZ][k], g < start ? " (checkpoint)" : "");
            sd_progress_step(pr, what);
        }
    }
done:
    free(x);
    if (rng) gsl_rng_free(rng);
    sd_hess_free(hs);
    sd_model_free(md);
}

static int write_leg(sd_h5 *h, const leg_t *L, int hessian, int attraction)
{
    char path[128];
    for (int c = 0; c < C_NCOL; c++) {
        if (!hessian && (c == C_LMIN || c == C_LNR)) continue;
        if (!attraction && c == C_EPOT) continue; /* a model has only the terms its scene declares */
        snprintf(path, sizeof path, "%s/%s", L->name, col_name[c]);
        if (sd_h5_series(h, path, L->v[c], (size_t)L->n, col_unit[c], col_desc[c])) return 1;
    }
    if (L->pos) {
        snprintf(path, sizeof path, "%s/positions", L->name);
        if (sd_h5_array2(h, path, L->pos, (size_t)L->n, (size_t)L->n3, "R",
                         "relaxed vertex positions, one row per sweep point: x0 y0 z0 x1 y1 z1 ... (topology in /mesh)"))
            return 1;
    }
    return 0;
}

/* First alpha (in leg order) where the shape is curved; NAN if none. */
static double first_curved(const leg_t *L, double dz_flat)
{
    for (int k = 0; k < L->n; k++) if (L->v[C_DZ][k] > dz_flat) return L->v[C_ALPHA][k];
    return NAN;
}

/* Zero crossing of lambda_nonrigid along the flat states of the out leg, by linear interpolation
 * between the last point with lambda >= 0 and the next one (lambda < 0). NAN if not found. */
static double lambda_crossing(const leg_t *L, double dz_flat)
{
    for (int k = 1; k < L->n; k++) {
        if (L->v[C_DZ][k] > dz_flat) break;
        double l0 = L->v[C_LNR][k - 1], l1 = L->v[C_LNR][k];
        if (l0 >= 0 && l1 < 0) {
            double a0 = L->v[C_ALPHA][k - 1], a1 = L->v[C_ALPHA][k];
            return a0 + (a1 - a0) * l0 / (l0 - l1);
        }
    }
    return NAN;
}

/* Where the back leg becomes flat: extrapolate dz^2, linear in alpha near a supercritical
 * pitchfork, from the last (up to) four curved points to zero. NAN if it never flattens. */
static double flatten_point(const leg_t *L, double dz_flat)
{
    int last = -1;
    for (int k = 0; k < L->n; k++) if (L->v[C_DZ][k] > dz_flat) last = k;
    if (last < 0 || last == L->n - 1) return NAN;
    int k0 = last - 3 < 0 ? 0 : last - 3, n = last - k0 + 1;
    if (n < 2) return L->v[C_ALPHA][last];
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = k0; k <= last; k++) {
        double a = L->v[C_ALPHA][k], y = L->v[C_DZ][k] * L->v[C_DZ][k];
        sx += a; sy += y; sxx += a * a; sxy += a * y;
    }
    double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), icpt = (sy - slope * sx) / n;
    double a0 = -icpt / slope;
    /* keep it between the last curved and the first flat point */
    double lo = fmin(L->v[C_ALPHA][last], L->v[C_ALPHA][last + 1]), hi = fmax(L->v[C_ALPHA][last], L->v[C_ALPHA][last + 1]);
    return isfinite(a0) && a0 >= lo && a0 <= hi ? a0 : 0.5 * (lo + hi);
}

/* The free disk's transitions (figs 5, 6): alpha_c,e and alpha_c,h (ce, ch: the roots of the
 * flat state's lowest eigenvalue) and what the kick sweep's legs show of them. Returns 0, or
 * non-zero. */
static int free_results(sd_h5 *h, const sd_params *p, const leg_t *eu, const leg_t *ed, const leg_t *hd, const leg_t *hu, double ce, double ch)
{
    int rc = 0;
    double v[10] = {
        ce, first_curved(eu, p->dz_flat), flatten_point(ed, p->dz_flat), p->hessian ? lambda_crossing(eu, p->dz_flat) : NAN,
        ch, first_curved(hd, p->dz_flat), flatten_point(hu, p->dz_flat), p->hessian ? lambda_crossing(hd, p->dz_flat) : NAN,
        p->d_alpha, p->dz_flat};
    const char *nm[10] = {"alpha_c_e", "alpha_c2_e", "alpha_c_e_flatten", "alpha_c_e_sweep",
                          "alpha_c_h", "alpha_c2_h", "alpha_c_h_flatten", "alpha_c_h_sweep", "d_alpha", "dz_flat"};
    const char *un[10] = {"1", "1", "1", "1", "1", "1", "1", "1", "1", "R"};
    const char *ds[10] = {
        "flat state unstable above (root of the flat state's lowest non-rigid Hessian eigenvalue)",
        "snap into the elliptic dome on increasing alpha (first curved sweep point)",
        "dome flattens on decreasing alpha (dz^2 extrapolated to zero)",
        "lambda_nonrigid of the kicked flat sweep states crosses zero (interpolated), alpha>1",
        "flat state unstable below (root of the flat state's lowest non-rigid Hessian eigenvalue)",
        "snap into the saddle on decreasing alpha (first curved sweep point)",
        "saddle flattens on increasing alpha (dz^2 extrapolated to zero)",
        "lambda_nonrigid of the kicked flat sweep states crosses zero (interpolated), alpha<1",
        "sweep resolution in alpha",
        "height below which a shape counts as flat"};
    for (int k = 0; k < 10 && !rc; k++)
        if (isfinite(v[k]) && sd_h5_result(h, nm[k], v[k], un[k], ds[k])) rc = 1;
    for (int k = 0; k < 8; k++)
        if (!isfinite(v[k]) && k != 3 && k != 7) fprintf(stderr, "%swarning: %s not found in the sweep range\n", sd_msg_prefix(), nm[k]);
    return rc;
}

/* The framed disk's transitions (fig 8): the snap up, the flat state again on the way down, the
 * genuine and pseudo-hysteresis bands, from the up leg eu and the down leg ed (ce: alpha_c,f).
 * Returns 0, or non-zero. */
static int framed_results(sd_h5 *h, const sd_params *p, const sd_mesh *m, const leg_t *eu, const leg_t *ed, double ce)
{
    int rc = 0;
    /* framed disk (fig 8): snap on the way up, flat again on the way down, and the bands */
    double c2 = first_curved(eu, p->dz_flat), c3 = NAN, last_curved = NAN;
    for (int k = 0; k < ed->n; k++) {
        if (ed->v[C_DZ][k] > p->dz_flat) last_curved = ed->v[C_ALPHA][k];
        else if (isfinite(last_curved) && !isfinite(c3)) c3 = ed->v[C_ALPHA][k];
    }
    /* genuine hysteresis: between c3 and c_f both branches stable (lambda_min > -tol);
     * pseudo-hysteresis: between c_f and c2 the flat up-branch is unstable */
    int n_gen = 0, n_gen_stable = 0, n_pse = 0, n_pse_unstable = 0;
    if (p->hessian) {
        for (int k = 0; k < eu->n; k++) {
            double a = eu->v[C_ALPHA][k];
            if (a >= c3 && a < ce) { n_gen++; n_gen_stable += eu->v[C_LMIN][k] > -p->lambda_tol; }
            if (a > ce && a < c2) { n_pse++; n_pse_unstable += eu->v[C_LMIN][k] < -p->lambda_tol; }
        }
        for (int k = 0; k < ed->n; k++) {
            double a = ed->v[C_ALPHA][k];
            if (a >= c3 && a < ce) { n_gen++; n_gen_stable += ed->v[C_LMIN][k] > -p->lambda_tol; }
        }
    }
    /* the up-leg states before the snap that are not flat: a weakly buckled branch */
    double dz_int = 0.0;
    for (int k = 0; k < eu->n && eu->v[C_ALPHA][k] < c2; k++) dz_int = fmax(dz_int, eu->v[C_DZ][k]);
    /* the attracted area sum_i w_i: pi R_c^2 only as far as the mesh resolves the circle r = R_c */
    if (p->attraction) {
        sd_model *md = sd_scene_model(m, p, p->k_ratio, p->gamma_FvK, p->kappa_from_in);
        double A = 0.0;
        for (int i = 0; md && i < m->nv; i++) A += md->w_att[i];
        if (md && sd_h5_result(h, "attraction_area", A, "R^2", "sum of the attraction weights w_i (pi R_c^2 in the continuum)")) rc = 1;
        sd_model_free(md);
    }
    double v[10] = {ce, c2, c3, last_curved, n_gen ? (double)n_gen_stable / n_gen : NAN,
                    n_pse ? (double)n_pse_unstable / n_pse : NAN, dz_int, p->d_alpha, p->dz_flat, p->delta_max};
    const char *nm[10] = {"alpha_c_f", "alpha_c2_f", "alpha_c3_f", "alpha_c3_f_last_curved", "genuine_band_stable_fraction",
                          "pseudo_band_unstable_fraction", "pre_snap_dz_max", "d_alpha", "dz_flat", "delta_max"};
    const char *un[10] = {"1", "1", "1", "1", "1", "1", "R", "1", "R", "R"};
    const char *ds[10] = {
        "flat framed state unstable above (root of its lowest Hessian eigenvalue)",
        "snap into the dome on increasing alpha (first curved sweep point)",
        "flat again on decreasing alpha (first flat sweep point)",
        "last curved sweep point on decreasing alpha",
        "fraction of sweep points in [alpha_c3_f, alpha_c_f) (both branches) with lambda_min > -lambda_tol",
        "fraction of flat up-sweep points in (alpha_c_f, alpha_c2_f) with lambda_min < -lambda_tol",
        "largest height on the way up before the snap (a weakly buckled branch if well above the kicks)",
        "sweep resolution in alpha",
        "height below which a shape counts as flat",
        "kick amplitude"};
    for (int k = 0; k < 10 && !rc; k++)
        if (isfinite(v[k]) && sd_h5_result(h, nm[k], v[k], un[k], ds[k])) rc = 1;
    for (int k = 0; k < 3; k++)
        if (!isfinite(v[k])) fprintf(stderr, "%swarning: %s not found in the sweep range\n", sd_msg_prefix(), nm[k]);
    return rc;
}

/* sweep.method = "kicks": the two legs in parallel, then the transitions read off them */
static sd_status sweep_kicks(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    const sd_params *p = &s->p;
    sd_mesh *m;
    if (sd_mesh_disk(&m, p->n_B, p->R_in, err, errlen)) return SD_ERROR;
    sweep_dir_t br[2];
    memset(br, 0, sizeof br);
    const double ends[2] = {p->alpha_max, p->alpha_min};
    const char *names[2][2] = {{"sweep_e_up", "sweep_e_down"}, {"sweep_h_down", "sweep_h_up"}};
    long total = 0;
    int rc = 0;
    for (int d = 0; d < 2; d++) {
        br[d].p = p;
        br[d].m = m;
        br[d].alpha_end = ends[d];
        br[d].seed = (unsigned long)p->seed * 2u + (unsigned long)d;
        br[d].d = d;
        int n = (int)floor(fabs(ends[d] - 1.0) / p->d_alpha + 1e-9) + 1; /* includes alpha = 1 */
        if (fabs(ends[d] - 1.0) < 1e-15) n = 0;
        int n3 = p->save_shapes ? 3 * m->nv : 0;
        if (leg_alloc(&br[d].out, names[d][0], n, n3) || leg_alloc(&br[d].back, names[d][1], n > 0 ? n - 1 : 0, n3)) {
            snprintf(err, errlen, "out of memory");
            rc = 1;
        }
        total += n + (n > 0 ? n - 1 : 0);
    }
    if (!rc) {
        char stage[64];
        snprintf(stage, sizeof stage, "sweep n_B=%d (%d vertices)", p->n_B, m->nv);
        sd_progress_stage(pr, stage, total);
#pragma omp parallel for num_threads(nthreads > 1 ? 2 : 1) schedule(static, 1)
        for (int d = 0; d < 2; d++) run_branch(&br[d], pr);
        for (int d = 0; d < 2; d++)
            if (br[d].failed) { snprintf(err, errlen, "%s", br[d].err); rc = 1; break; }
    }
    if (!rc) { /* a minimisation that did not converge says so, with its residual */
        int nmi = br[0].n_maxiter + br[1].n_maxiter, nro = br[0].n_rounding + br[1].n_rounding;
        int w = br[1].worst_g > br[0].worst_g;
        /* what to change: more iterations for the first kind; for the second, whose energy differences
         * fall below the energy's rounding, a tolerance the minimiser can reach, or Newton (the points
         * within reach of their rounding floor are not among them: n_floor) */
        if (nmi + nro > 0)
            fprintf(stderr, "%swarning: %d of %ld sweep points not converged to relax.grad_tol = %.3g (%d stopped at "
                    "relax.max_iter = %d, %d at the rounding limit of the line search above %g times its rounding floor; "
                    "%d more within it are accepted, results/points_at_rounding_floor); largest residual |grad E| = %.3g at "
                    "alpha = %.6g (the grad_norm series has every point's)%s%s\n", sd_msg_prefix(), nmi + nro, total, p->grad_tol, nmi, p->max_iter,
                    nro, SD_RELAX_FLOOR_FACTOR, br[0].n_floor + br[1].n_floor, br[w].worst_g, br[w].worst_alpha, nmi ? "; a larger relax.max_iter lets the first ones go on" : "",
                    nro ? "; at the rounding limit the energy's differences are below its rounding, so L-BFGS cannot reduce "
                          "|grad E| further on this mesh: a relax.grad_tol at or above that residual accepts these points, "
                          "sweep.method = \"continuation\" converges every point by Newton to continuation.newton_tol" : "");
    }
    if (!rc) {
        for (int d = 0; d < 2 && !rc; d++)
            if (br[d].out.n > 0 && (write_leg(h, &br[d].out, p->hessian, p->attraction) || write_leg(h, &br[d].back, p->hessian, p->attraction))) rc = 1;
        sd_h5_attr_int(h, "mesh", "vertices", m->nv);
        sd_h5_attr_int(h, "mesh", "edges", m->ne);
        sd_h5_attr_int(h, "mesh", "triangles", m->nt);
        sd_h5_array2(h, "mesh/x0", m->x0, (size_t)m->nv, 3, "R", "flat reference positions");
        sd_h5_iarray2(h, "mesh/triangles", m->tri, (size_t)m->nt, 3, "vertex indices, counter-clockwise from +z");
        /* derived numbers: transitions */
        const leg_t *eu = &br[0].out, *ed = &br[0].back, *hd = &br[1].out, *hu = &br[1].back;
        /* the genuine thresholds, exactly: where the flat state loses stability (root of the
         * lowest non-rigid eigenvalue of the in-plane relaxed flat disk, as in task critical) */
        double ce = NAN, ch = NAN;
        int nfe;
        char e2[256] = "";
        if (p->alpha_max > 1.0 && sd_critical_alpha(m, p, p->k_ratio, p->gamma_FvK, p->kappa_from_in, p->alpha_max, &ce, &nfe, e2, sizeof e2))
            fprintf(stderr, "%swarning: alpha_c_e: %s\n", sd_msg_prefix(), e2), ce = NAN;
        if (p->alpha_min < 1.0 && sd_critical_alpha(m, p, p->k_ratio, p->gamma_FvK, p->kappa_from_in, p->alpha_min, &ch, &nfe, e2, sizeof e2))
            fprintf(stderr, "%swarning: alpha_c_h: %s\n", sd_msg_prefix(), e2), ch = NAN;
        if (!rc) rc = p->framed ? framed_results(h, p, m, eu, ed, ce) : free_results(h, p, eu, ed, hd, hu, ce, ch);
        if (!rc && p->hessian) {
            char what[300];
            snprintf(what, sizeof what, "sweep points whose minimisation ended at the line search's rounding limit above relax.grad_tol but within %g "
                     "times the rounding floor sqrt(2 lambda_max eps sum_t |E_t|) (relax.h): converged as far as double precision takes L-BFGS",
                     SD_RELAX_FLOOR_FACTOR);
            if (sd_h5_result(h, "points_at_rounding_floor", (double)(br[0].n_floor + br[1].n_floor), "1", what)) rc = 1;
        }
        if (rc) snprintf(err, errlen, "%s", sd_h5_error(h));
    }
    for (int d = 0; d < 2; d++) { leg_free(&br[d].out); leg_free(&br[d].back); }
    sd_mesh_free(m);
    return rc ? SD_ERROR : SD_OK;
}

/* The sweep's methods, by sweep.method (the order of its names in scene.c) */
static sd_status (*const sweep_methods[])(const sd_scene *, sd_h5 *, sd_progress *, int, char *, size_t) = {
    [SD_SWEEP_KICKS] = sweep_kicks,
    [SD_SWEEP_CONTINUATION] = sd_task_sweep_cont,
};

sd_status sd_task_sweep(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    return sweep_methods[s->p.sweep_method](s, h, pr, nthreads, err, errlen);
}

/* ---- critical ------------------------------------------------------------------------- */

/* the critical task's columns */
enum { CRIT_NCOL = 10 };

/* The critical task's output: its columns (critical/) and one result per point, named by what
 * the scene scans. Returns 0, or non-zero (sd_h5_error). */
static int write_critical(sd_h5 *h, const sd_params *p, double *const *col, int N)
{
    int rc = 0;
    const char *nm[CRIT_NCOL] = {"n_B", "k_ratio", "kappa_from_in", "gamma_FvK", "alpha_c", "alpha_c_minus_1_times_gamma", "evaluations",
                            "epsilon", "alpha_c_theory_printed", "alpha_c_theory_plane_stress"};
    const char *un[CRIT_NCOL] = {"1", "1", "1", "1", "1", "1", "1", "k_out", "1", "1"};
    const char *ds[CRIT_NCOL] = {"boundary vertices", "k_in/k_out", "1 if kappa_B is defined with Y_2D of k_in, 0 if of k_out",
                            "Foppl-von Karman number", "critical swelling factor (the flat state loses stability)",
                            "(alpha_c - 1) gamma_FvK; free-disk plate theory: 3.83^2 = 14.67",
                            "stability evaluations (relaxation + Hessian) used by the root finder",
                            "attraction depth, an energy per area (k_out R^2 / R^2; 0 without attraction)",
                            "1 + 2 sqrt(kappa_B v''(0))/Y_2D, whole-area attraction, as printed",
                            "the same with the plane-stress pre-stress Y_2D (alpha-1)/(1-nu)"};
    char path[64];
    for (int c = 0; c < CRIT_NCOL && !rc; c++) {
        if (c >= 7 && !p->attraction) continue;
        snprintf(path, sizeof path, "critical/%s", nm[c]);
        if (sd_h5_series(h, path, col[c], (size_t)N, un[c], ds[c])) rc = 1;
    }
    for (int q = 0; q < N && !rc; q++) {
        char name[128], desc[200];
        /* the results' names: alpha_c_e_g<gamma>_k<k_in/k_out> (framed: alpha_c_f_g<gamma>[_eps<eps>]),
         * with the kappa convention and n_B appended where the scene scans several */
        int n = p->framed ? (p->attraction ? snprintf(name, sizeof name, "alpha_c_f_g%g_eps%g", col[3][q], col[7][q])
                                                  : snprintf(name, sizeof name, "alpha_c_f_g%g", col[3][q]))
                                 : snprintf(name, sizeof name, "alpha_c_e_g%g_k%g", col[3][q], col[1][q]);
        if (col[2][q] != p->crit_kappa_in[0]) n += snprintf(name + n, sizeof name - n, "_kappa_%s", col[2][q] ? "in" : "out");
        if (col[0][q] != p->crit_nB[p->n_nB - 1]) snprintf(name + n, sizeof name - n, "_nB%g", col[0][q]);
        snprintf(desc, sizeof desc, "%s at gamma_FvK=%g, k_in/k_out=%g, kappa_B from %s, n_B=%g, eps=%g",
                 p->framed ? "alpha_c,f" : "alpha_c,e", col[3][q], col[1][q], col[2][q] ? "k_in" : "k_out", col[0][q], col[7][q]);
        if (sd_h5_result(h, name, col[4][q], "1", desc)) rc = 1;
    }
    return rc;
}

sd_status sd_task_critical(const sd_scene *s, sd_h5 *h, sd_progress *pr, int nthreads, char *err, size_t errlen)
{
    const sd_params *p = &s->p;
    const int neps = p->attraction ? p->n_eps : 1;
    const int N = p->n_nB * p->n_kratio * p->n_kappa * p->n_gamma * neps;
    double *col[CRIT_NCOL];
    for (int c = 0; c < CRIT_NCOL; c++) col[c] = calloc((size_t)N, sizeof(double));
    sd_mesh **mesh = calloc((size_t)p->n_nB, sizeof *mesh);
    char *ok = NULL; /* the points done */
    int rc = 0;
    for (int c = 0; c < CRIT_NCOL; c++) if (!col[c]) rc = 1;
    if (rc || !mesh) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    for (int b = 0; b < p->n_nB && !rc; b++)
        if (sd_mesh_disk(&mesh[b], p->crit_nB[b], p->R_in, err, errlen)) rc = 1;
    if (rc) goto done;
    sd_progress_stage(pr, p->framed ? "critical alpha_c,f" : "critical alpha_c,e", N);
    /* checkpoint (checkpoint.h, tag "crit"): which points are done and the columns so far; each
     * point starts afresh from the flat mesh, so the points left give what they would have */
    ok = calloc((size_t)N > 0 ? (size_t)N : 1, 1);
    if (!ok) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    sd_ckpt_part ck[CRIT_NCOL + 1];
    ck[0] = (sd_ckpt_part){ok, (size_t)N};
    for (int c = 0; c < CRIT_NCOL; c++) ck[c + 1] = (sd_ckpt_part){col[c], sizeof(double) * (size_t)N};
    long ndone = sd_ckpt_resuming() ? sd_ckpt_load("crit", ck, CRIT_NCOL + 1) : 0;
    if (ndone > 0) {
        ndone = 0;
        for (int q = 0; q < N; q++) ndone += ok[q] != 0;
        fprintf(stderr, "%scritical: resumed from its checkpoint after %ld of %d points\n", sd_msg_prefix(), ndone, N);
    }
    double last_ck = sd_wall_time();
    int failed = 0;
    char ferr[256] = "";
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 1)
    for (int q = 0; q < N; q++) {
        if (failed) continue;
        if (ok[q]) {
#pragma omp critical(progress)
            sd_progress_step(pr, "(checkpoint)");
            continue;
        }
        int ie = q % neps, r = q / neps;
        int g = r % p->n_gamma; r /= p->n_gamma;
        int kk = r % p->n_kappa; r /= p->n_kappa;
        int kr = r % p->n_kratio, b = r / p->n_kratio;
        double ac = NAN;
        int nfe = 0;
        char e2[256] = "";
        sd_params pq = *p;
        if (p->attraction) pq.lj_epsilon = p->crit_eps[ie];
        if (sd_critical_alpha(mesh[b], &pq, p->crit_kratio[kr], p->crit_gamma[g], p->crit_kappa_in[kk], p->crit_alpha_hi, &ac, &nfe, e2,
                         sizeof e2)) {
#pragma omp critical(crit_err)
            { failed = 1; snprintf(ferr, sizeof ferr, "%s", e2); }
            continue;
        }
        col[0][q] = p->crit_nB[b];
        col[1][q] = p->crit_kratio[kr];
        col[2][q] = p->crit_kappa_in[kk];
        col[3][q] = p->crit_gamma[g];
        col[4][q] = ac;
        col[5][q] = (ac - 1.0) * p->crit_gamma[g];
        col[6][q] = nfe;
        col[7][q] = p->attraction ? pq.lj_epsilon : 0.0;
        /* the paper's linear theory for an attraction over the whole disk, as printed
         * (pre-stress Y_2D (alpha-1)) and with the plane-stress pre-stress Y_2D (alpha-1)/(1-nu) */
        {
            double k = p->kappa_from_in ? p->crit_kratio[kr] : 1.0, kap = sd_kappa_from_gamma(k, p->crit_gamma[g]), Y = 2.0 * k / sqrt(3.0);
            double vpp = 36.0 * pow(2.0, 2.0 / 3.0) * col[7][q] / (p->lj_sigma * p->lj_sigma);
            col[8][q] = 1.0 + 2.0 * sqrt(kap * vpp) / Y;
            col[9][q] = 1.0 + 2.0 * sqrt(kap * vpp) / Y * (2.0 / 3.0);
        }
#pragma omp critical(crit_ckpt)
        {
            ok[q] = 1;
            ndone++;
            if (ndone < N && sd_ckpt_due(&last_ck)) sd_ckpt_save("crit", ndone, ck, CRIT_NCOL + 1);
        }
#pragma omp critical(progress)
        {
            char what[128];
            snprintf(what, sizeof what, "n_B=%d k=%g kappa=%s gamma=%g alpha_c=%.6f", p->crit_nB[b], p->crit_kratio[kr],
                     p->crit_kappa_in[kk] ? "k_in" : "k_out", p->crit_gamma[g], ac);
            sd_progress_step(pr, what);
        }
    }
    if (failed) { snprintf(err, errlen, "%s", ferr); rc = 1; goto done; }
    if (write_critical(h, p, col, N)) { snprintf(err, errlen, "%s", sd_h5_error(h)); rc = 1; }
done:
    free(ok);
    for (int c = 0; c < CRIT_NCOL; c++) free(col[c]);
    if (mesh) for (int b = 0; b < p->n_nB; b++) sd_mesh_free(mesh[b]);
    free(mesh);
    return rc ? SD_ERROR : SD_OK;
}

int sd_outcome_recorded(sd_status o) { return o == SD_OK || o == SD_MESH_FOLDED; }

int sd_run_outcome(sd_h5 *h, sd_status o, const char *message)
{
    if (sd_h5_result_str(h, "outcome", sd_status_name(o),
                         "how the run ended: ok, or mesh_folded (a triangle collapsed during a snap: no value on this mesh, only the scene and this outcome written)"))
        return 1;
    if (o != SD_OK && sd_h5_result_str(h, "outcome_message", message, "why the run ended as its outcome says")) return 1;
    return 0;
}
