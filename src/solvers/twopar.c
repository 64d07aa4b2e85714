/* twopar: the bordered test function, its derivatives and the Newton locations of alpha_c,f and of
 * the fold (twopar.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "twopar.h"

static double dot(const double *a, const double *b, int n)
{
    double s = 0;
    for (int k = 0; k < n; k++) s += a[k] * b[k];
    return s;
}

static int n3_of(sd_branch *b) { return 3 * sd_branch_model(b)->mesh->nv; }

sd_status sd_tp_bordered(sd_branch *b, const double *bvec, double *g, double *v, char *err, size_t errlen)
{
    const int n3 = n3_of(b);
    double *u = malloc(sizeof(double) * (size_t)n3);
    if (!u) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    memcpy(u, bvec, sizeof(double) * (size_t)n3);
    const int *held = sd_branch_held(b);
    for (int k = 0; k < n3; k++) if (held[k]) u[k] = 0;
    if (sd_hess_solve(sd_branch_hess(b), u, err, errlen)) { free(u); return SD_ERROR; }
    const double s = dot(bvec, u, n3);
    if (!(fabs(s) > 0) || !isfinite(s)) { snprintf(err, errlen, "the bordered system is singular (b' H^-1 b = %g)", s); free(u); return SD_ERROR; }
    *g = -1.0 / s;
    if (v) for (int k = 0; k < n3; k++) v[k] = u[k] / s;
    free(u);
    return SD_OK;
}

void sd_tp_hessvec(sd_branch *b, double alpha, const double *x, const double *u, double *y)
{
    const int n3 = n3_of(b);
    double *xp = malloc(sizeof(double) * (size_t)n3 * 2), *gm = xp ? xp + n3 : NULL;
    if (!xp) { for (int k = 0; k < n3; k++) y[k] = NAN; return; }
    const double nu = sqrt(dot(u, u, n3)), e = nu > 0 ? 1e-5 / nu : 0;
    if (!(e > 0)) { memset(y, 0, sizeof(double) * (size_t)n3); free(xp); return; }
    for (int k = 0; k < n3; k++) xp[k] = x[k] + e * u[k];
    sd_branch_grad(b, alpha, xp, y);
    for (int k = 0; k < n3; k++) xp[k] = x[k] - e * u[k];
    sd_branch_grad(b, alpha, xp, gm);
    for (int k = 0; k < n3; k++) y[k] = (y[k] - gm[k]) / (2 * e);
    free(xp);
}

/* d/dt [H(x + t d, alpha + t da) u] at t = 0 into y, by central differences of Hessian-vector
 * products with step t = 1e-4 / max(|d|, |da|) */
static int dhess_vec(sd_branch *b, double alpha, const double *x, const double *d, double da, const double *u, double *y)
{
    const int n3 = n3_of(b);
    double *xs = malloc(sizeof(double) * (size_t)n3 * 2), *ym = xs ? xs + n3 : NULL;
    if (!xs) return 1;
    const double nd = fmax(sqrt(dot(d, d, n3)), fabs(da)), t = 1e-4 / nd;
    for (int k = 0; k < n3; k++) xs[k] = x[k] + t * d[k];
    sd_tp_hessvec(b, alpha + t * da, xs, u, y);
    for (int k = 0; k < n3; k++) xs[k] = x[k] - t * d[k];
    sd_tp_hessvec(b, alpha - t * da, xs, u, ym);
    for (int k = 0; k < n3; k++) y[k] = (y[k] - ym[k]) / (2 * t);
    sd_model_set_alpha(sd_branch_model(b), alpha);
    free(xs);
    return 0;
}

sd_status sd_tp_fold_derivs(sd_branch *b, double alpha, const double *x, const double *bvec, double sign, double *g, double *v, double *gx,
                            double *galpha, char *err, size_t errlen)
{
    const int n3 = n3_of(b);
    if (sd_branch_hessian(b, alpha, x, err, errlen) || sd_tp_bordered(b, bvec, g, v, err, errlen)) return SD_ERROR;
    double *y = malloc(sizeof(double) * (size_t)n3), *zero = calloc((size_t)n3, sizeof(double));
    if (!y || !zero || dhess_vec(b, alpha, x, v, 0.0, v, gx) || dhess_vec(b, alpha, x, zero, 1.0, v, y)) {
        free(y); free(zero); snprintf(err, errlen, "out of memory"); return SD_ERROR;
    }
    const int *held = sd_branch_held(b);
    for (int k = 0; k < n3; k++) gx[k] = held[k] ? 0.0 : sign * gx[k];
    *galpha = sign * dot(v, y, n3);
    free(y); free(zero);
    return SD_OK;
}

sd_status sd_tp_flat_g(sd_flatinst *fi, double alpha, const double *x, const double *bvec, double sign, double *g, double *dg, double *v,
                       char *err, size_t errlen)
{
    const int n3 = fi->n3;
    sd_branch *full = fi->fb.full, *held = fi->fb.held;
    double *t = malloc(sizeof(double) * (size_t)n3 * 3), *vv = t ? t + n3 : NULL, *y = t ? vv + n3 : NULL;
    sd_status rc = SD_ERROR;
    if (!t) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    /* the flat tangent from the held workspace (its Hessian is regular where the full one is singular) */
    if (sd_branch_hessian(held, alpha, x, err, errlen) || sd_branch_tangent(held, alpha, x, t, err, errlen)) goto done;
    fi->fb.hessians++;
    if (sd_branch_hessian(full, alpha, x, err, errlen) || sd_tp_bordered(full, bvec, g, vv, err, errlen)) goto done;
    fi->fb.hessians++;
    if (dhess_vec(full, alpha, x, t, 1.0, vv, y)) { snprintf(err, errlen, "out of memory"); goto done; }
    *dg = sign * dot(vv, y, n3);
    if (v) memcpy(v, vv, sizeof(double) * (size_t)n3);
    rc = SD_OK;
done:
    free(t);
    return rc;
}

static void unit(double *v, int n)
{
    const double s = sqrt(dot(v, v, n));
    if (s > 0) for (int k = 0; k < n; k++) v[k] /= s;
}

sd_status sd_tp_flat_locate(sd_flatinst *fi, double *alpha, double *x, double *bvec, double alpha_tol, sd_tp_info *info, char *err,
                            size_t errlen)
{
    const int n3 = fi->n3;
    const long h0 = fi->fb.hessians;
    double *v = malloc(sizeof(double) * (size_t)n3), a = *alpha, g = NAN, dg = NAN, da = NAN;
    sd_status rc = SD_NOT_CONVERGED;
    memset(info, 0, sizeof *info);
    if (!v) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    /* the flat state at the start, for the model at its current second parameter */
    if (sd_flat_branch_at(&fi->fb, a, a, x, NULL)) { snprintf(err, errlen, "the flat state at alpha = %.10f: %s", a, fi->fb.err); rc = SD_ERROR; goto done; }
    for (int it = 0; it < 40; it++) {
        if (sd_tp_flat_g(fi, a, x, bvec, -1.0, &g, &dg, v, err, errlen)) { rc = SD_ERROR; goto done; }
        info->iter = it + 1;
        if (!(dg != 0) || !isfinite(dg)) { snprintf(err, errlen, "alpha_c,f: dg/dalpha = %g at alpha = %.10f", dg, a); rc = SD_ERROR; goto done; }
        da = -g / dg;
        if (fabs(da) < alpha_tol) { rc = SD_OK; break; }
        da = fmax(-0.02, fmin(0.02, da));
        if (sd_flat_branch_at(&fi->fb, a, a + da, x, NULL)) {
            snprintf(err, errlen, "the flat state at alpha = %.10f: %s", a + da, fi->fb.err); rc = SD_ERROR; goto done;
        }
        a += da;
    }
    if (rc == SD_NOT_CONVERGED) snprintf(err, errlen, "alpha_c,f: Newton on the bordered test function did not converge in 40 iterations (last step %.3g)", da);
    else {
        memcpy(bvec, v, sizeof(double) * (size_t)n3);
        unit(bvec, n3);
        *alpha = a;
    }
    double gr = sd_branch_grad(fi->fb.held, a, x, v);
    info->g = g; info->dg = dg; info->dalpha = da; info->gnorm = gr; info->hessians = fi->fb.hessians - h0;
done:
    free(v);
    return rc;
}

sd_status sd_tp_fold_locate(sd_branch *b, double *alpha, double *x, double *bvec, double newton_tol, double alpha_tol, sd_tp_info *info,
                            char *err, size_t errlen)
{
    const int n3 = n3_of(b);
    double *buf = malloc(sizeof(double) * (size_t)n3 * 5);
    double *v = buf, *gx = buf + n3, *G = buf + 2 * n3, *Ga = buf + 3 * n3, *xt = buf + 4 * n3;
    double a = *alpha, g = NAN, ga = NAN, da = NAN, gn = NAN;
    sd_status rc = SD_NOT_CONVERGED;
    memset(info, 0, sizeof *info);
    if (!buf) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    memcpy(xt, x, sizeof(double) * (size_t)n3);
    sd_hess *H = sd_branch_hess(b);
    for (int it = 0; it < 40; it++) {
        if (sd_tp_fold_derivs(b, a, xt, bvec, -1.0, &g, v, gx, &ga, err, errlen)) { rc = SD_ERROR; goto done; }
        info->hessians++;
        info->iter = it + 1;
        gn = sd_branch_grad(b, a, xt, G);
        sd_branch_galpha(b, a, xt, Ga);
        if (!isfinite(gn) || sd_hess_solve(H, G, err, errlen) || sd_hess_solve(H, Ga, err, errlen)) {
            if (!isfinite(gn)) snprintf(err, errlen, "the energy is not finite at alpha = %.10f", a);
            rc = SD_ERROR; goto done;
        }
        const double den = ga - dot(gx, Ga, n3);
        da = (-g + dot(gx, G, n3)) / den;
        if (!isfinite(da) || fabs(da) > 0.05) { snprintf(err, errlen, "the fold: the Newton step in alpha is %.3g at alpha = %.10f", da, a); rc = SD_NOT_CONVERGED; goto done; }
        for (int k = 0; k < n3; k++) xt[k] -= G[k] + Ga[k] * da;
        a += da;
        gn = sd_branch_grad(b, a, xt, G);
        if (fabs(da) < alpha_tol && gn < newton_tol) { rc = SD_OK; break; }
    }
    if (rc == SD_NOT_CONVERGED) snprintf(err, errlen, "the fold: Newton on the augmented system did not converge in 40 iterations (last step %.3g, |grad E| = %.3g)", da, gn);
    else {
        memcpy(x, xt, sizeof(double) * (size_t)n3);
        *alpha = a;
        memcpy(bvec, v, sizeof(double) * (size_t)n3);
        unit(bvec, n3);
    }
    info->g = g; info->dg = ga; info->dalpha = da; info->gnorm = gn;
done:
    free(buf);
    return rc;
}

double sd_tp_cubic(sd_branch *b, double alpha, const double *x, const double *phi)
{
    const int n3 = n3_of(b);
    double *y = malloc(sizeof(double) * (size_t)n3);
    if (!y || dhess_vec(b, alpha, x, phi, 0.0, phi, y)) { free(y); return NAN; }
    const double c = dot(phi, y, n3);
    free(y);
    return c;
}
