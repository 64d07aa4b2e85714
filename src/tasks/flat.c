/* flat: the flat state and its threshold. See flat.h. */
#include "flat.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "relax.h"
#include "stability.h"

sd_model *sd_scene_model(const sd_mesh *m, const sd_params *p, double k_ratio, double gamma, int kin)
{
    sd_model *md = sd_model_create(m, k_ratio, gamma, kin);
    if (!md) return NULL;
    md->swell = p->swell_mode ? SD_SWELL_HOMOGENEOUS : SD_SWELL_INNER_OUTER;
    if (p->framed && sd_model_frame(md, p->frame_slope, p->attraction, p->lj_epsilon, p->lj_sigma, p->R_c, p->lj_weight_star)) {
        sd_model_free(md);
        return NULL;
    }
    return md;
}

int sd_flat_lambda(sd_model *md, double alpha, double *x, double grad_tol, int max_iter, double *lambda,
                   char *err, size_t errlen)
{
    const sd_mesh *m = md->mesh;
    int *fixed = calloc(3 * (size_t)m->nv, sizeof(int));
    sd_hess *hs = sd_hess_create(m);
    int rc = 0;
    if (!fixed || !hs) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    for (int i = 0; i < m->nv; i++) { fixed[3 * i + 2] = 1; x[3 * i + 2] = 0.0; }
    if (md->fixed) for (int k = 0; k < 3 * m->nv; k++) fixed[k] |= md->fixed[k];
    sd_model_set_alpha(md, alpha);
    sd_relax_info info;
    if (sd_relax(md, x, fixed, grad_tol, max_iter, &info) == SD_ERROR) {
        snprintf(err, errlen, "in-plane relaxation failed at alpha = %.6g", alpha);
        rc = 1;
        goto done;
    }
    /* the flat state must be a real in-plane equilibrium of an unfolded lattice: a soft, strongly
     * compressed inner disk (k_in/k_out = 0.01 near alpha = 1.1) loses in-plane stability first and
     * its triangles collapse, and the out-of-plane eigenvalue of such a state means nothing (warm
     * starts would carry the collapse to other alphas) */
    double amin = INFINITY;
    for (int t = 0; t < m->nt; t++) {
        const int *v = m->tri + 3 * t;
        double ax = x[3 * v[1]] - x[3 * v[0]], ay = x[3 * v[1] + 1] - x[3 * v[0] + 1];
        double bx = x[3 * v[2]] - x[3 * v[0]], by = x[3 * v[2] + 1] - x[3 * v[0] + 1];
        amin = fmin(amin, 0.5 * (ax * by - ay * bx));
    }
    const double aref = 0.05 * m->l0 * m->l0; /* a near-equilateral triangle has ~0.43 l0^2 */
    /* (a stop at the line search's rounding limit is accepted up to |grad E| = 1e-6: tight tolerances
     * such as 1e-11 end there near 1e-8 on fine meshes, a collapsing lattice far above) */
    const int maxiter = info.status == SD_NOT_CONVERGED && !info.rounding;
    const int stuck = maxiter ? info.gnorm > 100.0 * grad_tol : info.status != SD_OK && info.gnorm > fmax(100.0 * grad_tol, 1e-6);
    if (stuck || amin < aref) {
        snprintf(err, errlen, "no flat state at alpha = %.6g: the in-plane relaxation stopped (%s) at |grad E| = %.3g "
                 "(relax.grad_tol = %.3g) with smallest triangle area %.3g l0^2; %s", alpha, sd_relax_stop_name(&info),
                 info.gnorm, grad_tol, amin / (m->l0 * m->l0),
                 amin < aref ? "the compressed flat lattice is unstable in its plane before it buckles"
                 : maxiter ? "raise relax.max_iter" : "the minimiser cannot get closer in floating point");
        rc = 1;
        goto done;
    }
    /* the out-of-plane block only: at the flat state it decouples exactly from the in-plane one,
     * and an in-plane instability of the strongly compressed spring lattice (seen at
     * gamma_FvK = 200, k_in/k_out = 0.24, alpha ~ 1.1 on the n_B = 120 mesh) is not the buckling
     * threshold; held are the in-plane coordinates and whatever the frame holds */
    for (int i = 0; i < m->nv; i++) { fixed[3 * i] = fixed[3 * i + 1] = 1; fixed[3 * i + 2] = md->fixed ? md->fixed[3 * i + 2] : 0; }
    if (sd_hess_compute_held(hs, md, x, 0.0, fixed) || sd_hess_lowest(hs, x, NULL, lambda, err, errlen)) {
        if (!err[0]) snprintf(err, errlen, "Hessian failed at alpha = %.6g", alpha);
        rc = 1;
    }
done:
    free(fixed);
    sd_hess_free(hs);
    return rc;
}

typedef struct {
    sd_model *md;
    double *x;
    const sd_params *p;
    int failed;
    char err[256];
    int nfeval;
    double memo_a[8], memo_f[8]; /* values already computed (the relaxation is warm-started, so a */
    int nmemo;                   /* second evaluation at the same alpha could differ in the last digits) */
} crit_ctx;

static double crit_f(double alpha, void *vp)
{
    crit_ctx *c = vp;
    for (int k = 0; k < c->nmemo && k < 8; k++)
        if (c->memo_a[k] == alpha) return c->memo_f[k];
    double lam = 0.0;
    c->nfeval++;
    if (c->failed) return 0.0;
    if (sd_flat_lambda(c->md, alpha, c->x, c->p->grad_tol, c->p->max_iter, &lam, c->err, sizeof c->err)) {
        c->failed = 1;
        return 0.0;
    }
    c->memo_a[c->nmemo % 8] = alpha;
    c->memo_f[c->nmemo % 8] = lam;
    c->nmemo++;
    return lam;
}

/* alpha_c for one (mesh, k_ratio, gamma, kappa convention), searched between 1 and a_end
 * (a_end > 1: swelling, elliptic side; a_end < 1: shrinking, hyperbolic side).
 * Returns 0 and *ac, or non-zero. */
int sd_critical_alpha(const sd_mesh *m, const sd_params *p, double kr, double gamma, int kin, double a_end,
                        double *ac, int *nfeval, char *err, size_t errlen)
{
    sd_model *md = sd_scene_model(m, p, kr, gamma, kin);
    double *x = malloc(sizeof(double) * 3 * (size_t)m->nv);
    gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    int rc = 0;
    if (!md || !x || !sv) { snprintf(err, errlen, "out of memory"); rc = 1; goto done; }
    memcpy(x, m->x0, sizeof(double) * 3 * (size_t)m->nv);
    crit_ctx c = {.md = md, .x = x, .p = p};
    /* bracket: start at half the plate estimate 3.83^2/gamma and widen geometrically */
    const double span = fabs(a_end - 1.0), dir = a_end > 1.0 ? 1.0 : -1.0;
    double d = fmin(0.5 * 14.67 / gamma, 0.5 * span);
    double lo = 1.0, hi = 1.0 + dir * d;
    double flo = crit_f(lo, &c), fhi = crit_f(hi, &c);
    while (!c.failed && fhi > 0 && d < span) {
        lo = hi; flo = fhi;
        d = fmin(1.6 * d, span);
        hi = 1.0 + dir * d;
        fhi = crit_f(hi, &c);
    }
    if (c.failed) { snprintf(err, errlen, "%s", c.err); rc = 1; goto done; }
    if (!(flo > 0 && fhi < 0)) {
        snprintf(err, errlen, "critical: no sign change of lambda_nonrigid between 1 and %g (gamma_FvK = %g, k_in/k_out = %g)",
                 a_end, gamma, kr);
        rc = 1;
        goto done;
    }
    gsl_function F = {crit_f, &c};
    if (gsl_root_fsolver_set(sv, &F, fmin(lo, hi), fmax(lo, hi)) != GSL_SUCCESS) {
        snprintf(err, errlen, "critical: root bracket [%g, %g] rejected by the solver", fmin(lo, hi), fmax(lo, hi));
        rc = 1;
        goto done;
    }
    int status = GSL_CONTINUE;
    for (int it = 0; it < 100 && status == GSL_CONTINUE && !c.failed; it++) {
        gsl_root_fsolver_iterate(sv);
        status = gsl_root_test_interval(gsl_root_fsolver_x_lower(sv), gsl_root_fsolver_x_upper(sv), p->crit_tol, 0.0);
    }
    if (c.failed) { snprintf(err, errlen, "%s", c.err); rc = 1; goto done; }
    *ac = gsl_root_fsolver_root(sv);
    *nfeval = c.nfeval;
done:
    if (sv) gsl_root_fsolver_free(sv);
    free(x);
    sd_model_free(md);
    return rc;
}

