/* relax: L-BFGS (liblbfgs) over the free coordinates of the model; seeded kicks. */
#include "relax.h"

#include <gsl/gsl_randist.h>
#include <lbfgs.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const sd_model *md;
    double *x, *g;      /* full 3*nv work vectors */
    const int *map;     /* free index -> full index; NULL when every coordinate is free */
    double tol;
    long nfev;
    int iter, iter0; /* iterations so far; those of the earlier restarts */
    double gnorm;
} ctx_t;

static lbfgsfloatval_t evaluate(void *p, const lbfgsfloatval_t *v, lbfgsfloatval_t *gv, const int n,
                                const lbfgsfloatval_t step)
{
    ctx_t *c = p;
    c->nfev++;
    if (!c->map) {
        double E = sd_model_energy(c->md, v, gv, NULL);
        return isfinite(E) ? E : HUGE_VAL;
    }
    for (int k = 0; k < n; k++) c->x[c->map[k]] = v[k];
    double E = sd_model_energy(c->md, c->x, c->g, NULL);
    for (int k = 0; k < n; k++) gv[k] = c->g[c->map[k]];
    return isfinite(E) ? E : HUGE_VAL;
}

static int progress(void *p, const lbfgsfloatval_t *v, const lbfgsfloatval_t *gv, const lbfgsfloatval_t fx,
                    const lbfgsfloatval_t xnorm, const lbfgsfloatval_t gnorm, const lbfgsfloatval_t step, int n,
                    int k, int ls)
{
    ctx_t *c = p;
    c->iter = c->iter0 + k;
    c->gnorm = gnorm;
    return gnorm < c->tol; /* non-zero stops the minimiser: our convergence test */
}

const char *sd_relax_stop_name(const sd_relax_info *info)
{
    switch (info->status) {
    case SD_OK: return "converged";
    case SD_NOT_CONVERGED: return info->rounding ? "rounding limit" : "max_iter reached";
    default: return "error";
    }
}

/* |grad E| over the free coordinates at x, and the energy there in *E */
static double gnorm_free(const ctx_t *c, const double *x, int n3, const int *fixed, double *E_out)
{
    double E = sd_model_energy(c->md, x, c->g, NULL), s = 0.0;
    *E_out = E;
    if (!isfinite(E)) return INFINITY;
    for (int k = 0; k < n3; k++) if (!fixed || !fixed[k]) s += c->g[k] * c->g[k];
    return sqrt(s);
}

sd_status sd_relax(const sd_model *md, double *x, const int *fixed, double grad_tol, int max_iter, sd_relax_info *info)
{
    const int n3 = 3 * md->mesh->nv;
    sd_relax_info dummy;
    if (!info) info = &dummy;
    memset(info, 0, sizeof *info);
    int *map = NULL, nf = n3;
    double *g = malloc(sizeof *g * (size_t)n3);
    lbfgsfloatval_t *v = lbfgs_malloc(n3);
    if (fixed) {
        map = malloc(sizeof *map * (size_t)n3);
        nf = 0;
        for (int k = 0; map && k < n3; k++) if (!fixed[k]) map[nf++] = k;
    }
    if (!g || !v || (fixed && !map)) {
        free(g); free(map); lbfgs_free(v);
        return info->status = SD_ERROR;
    }
    for (int k = 0; k < nf; k++) v[k] = x[map ? map[k] : k];
    ctx_t c = {md, x, g, map, grad_tol, 0, 0, 0, INFINITY};
    double E; /* the energy at x, from each gnorm_free */
    c.gnorm = gnorm_free(&c, x, n3, fixed, &E);
    sd_status st;
    int rounding = 0;
    if (!isfinite(c.gnorm)) {
        st = SD_ERROR;
    } else if (c.gnorm < grad_tol || nf == 0) {
        st = SD_OK;
    } else {
        lbfgs_parameter_t par;
        lbfgs_parameter_init(&par);
        par.m = 10;
        par.epsilon = 1e-300; /* our own absolute test in progress() decides */
        par.max_iterations = max_iter;
        par.linesearch = LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
        par.max_linesearch = 60;
        /* A line search that fails above grad_tol is restarted from where it stopped with a fresh
         * history, as long as each attempt lowers the energy: the failures come at |grad E| ~ 1e-5 as
         * well as at the rounding limit, and which points they strike moved with the gradient's
         * rounding (a framed disk's sweep point stopped on a saddle-like state, lambda_min < 0, |grad E|
         * = 1.4e-5; eps = 0 swam 3e-7 R per cycle from one such point). */
        double f_prev = E;
        for (int attempt = 0;; attempt++) {
            lbfgsfloatval_t fx;
            par.max_iterations = max_iter - c.iter;
            int rc = par.max_iterations > 0 ? lbfgs(nf, v, &fx, evaluate, progress, &c, &par) : LBFGSERR_MAXIMUMITERATION;
            for (int k = 0; k < nf; k++) x[map ? map[k] : k] = v[k];
            c.gnorm = gnorm_free(&c, x, n3, fixed, &E);
            c.iter0 = c.iter;
            rounding = 0;
            if (c.gnorm < grad_tol) st = SD_OK;
            else if (rc == LBFGSERR_MAXIMUMITERATION) st = SD_NOT_CONVERGED;
            else if (!isfinite(c.gnorm) || rc == LBFGSERR_OUTOFMEMORY || rc == LBFGSERR_INVALID_N) st = SD_ERROR;
            else { st = SD_NOT_CONVERGED; rounding = 1; }
            if (!rounding || attempt >= 20 || !(E < f_prev)) break;
            f_prev = E;
        }
    }
    info->status = st;
    info->rounding = rounding;
    info->iter = c.iter;
    info->nfev = c.nfev;
    info->gnorm = c.gnorm;
    info->E = E;
    free(g); free(map); lbfgs_free(v);
    return st;
}

double sd_relax_floor(const double parts[SD_NTERMS], double lam_max)
{
    double sa = 0;
    for (int t = 0; t < SD_NTERMS; t++) sa += fabs(parts[t]);
    return sqrt(2.0 * lam_max * DBL_EPSILON * sa);
}

void sd_kick(double *x, int nv, double delta_max, gsl_rng *rng, const int *fixed)
{
    if (delta_max <= 0.0) return;
    for (int i = 0; i < nv; i++) {
        double d[3];
        gsl_ran_dir_3d(rng, &d[0], &d[1], &d[2]);
        double r = delta_max * cbrt(gsl_rng_uniform(rng));
        for (int c = 0; c < 3; c++)
            if (!fixed || !fixed[3 * i + c]) x[3 * i + c] += r * d[c];
    }
}
