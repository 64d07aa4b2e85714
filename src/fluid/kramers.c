/* kramers: the band's three states at any alpha and the Kramers-Langer prefactors (kramers.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "branch.h"
#include "brownian.h"
#include "flatinst.h"
#include "kramers.h"
#include "mesh.h"

struct sd_kl {
    sd_kl_input in;
    const sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw;
    int n3;
    sd_flatinst *fi;        /* the flat branch */
    sd_branch *bf, *bd;     /* its workspaces (fi's): z and frame held, the full one (frame held) */
    sd_bd *mob[2];          /* hydrodynamic and free-draining mobility, for the growth rates */
    double acf, afold;
    sd_flat_path walk;      /* the flat branch's walk from alpha = 1: the states below alpha_c,f */
    /* the kept points of the branch born at alpha_c,f: alpha, dalpha/ds, lambda_min, x, the unit tangent's x part */
    int np, cap, ifold;     /* ifold: the index of the located fold */
    double *pa, *pta, *plam, *px, *ptx;
    double *scratch;
    double *xc, *phi;       /* the flat state at alpha_c,f and its lowest mode (3 nv each, one allocation) */
    long hessians;
};

double sd_kl_alpha_cf(const sd_kl *k) { return k->acf; }
double sd_kl_alpha_fold(const sd_kl *k) { return k->afold; }
long sd_kl_hessians(const sd_kl *k) { return k->hessians + k->fi->fb.hessians; }
void sd_kl_critical_state(const sd_kl *k, double *xc, double *phi)
{
    memcpy(xc, k->xc, sizeof(double) * (size_t)k->n3);
    memcpy(phi, k->phi, sizeof(double) * (size_t)k->n3);
}
void sd_kl_fold_state(const sd_kl *k, double *x) { memcpy(x, k->px + (size_t)k->ifold * k->n3, sizeof(double) * (size_t)k->n3); }
void sd_kl_branches(sd_kl *k, sd_branch **bf, sd_branch **bd) { *bf = k->bf; *bd = k->bd; }

void sd_kl_free(sd_kl *k)
{
    if (!k) return;
    sd_flatinst_free(k->fi);
    sd_bd_free(k->mob[0]); sd_bd_free(k->mob[1]);
    sd_flat_path_free(&k->walk);
    free(k->pa); free(k->pta); free(k->plam); free(k->px); free(k->ptx);
    free(k->scratch);
    free(k->xc);
    free(k);
}

static int keep(sd_kl *k, const sd_bpoint *q, double lam)
{
    if (k->np == k->cap) {
        int nc = k->cap ? 2 * k->cap : 256;
        double **arr1[3] = {&k->pa, &k->pta, &k->plam}, **arrn[2] = {&k->px, &k->ptx};
        for (int i = 0; i < 3; i++) { double *t = realloc(*arr1[i], sizeof(double) * (size_t)nc); if (!t) return 1; *arr1[i] = t; }
        for (int i = 0; i < 2; i++) { double *t = realloc(*arrn[i], sizeof(double) * (size_t)nc * k->n3); if (!t) return 1; *arrn[i] = t; }
        k->cap = nc;
    }
    k->pa[k->np] = q->alpha; k->pta[k->np] = q->ta; k->plam[k->np] = lam;
    memcpy(k->px + (size_t)k->np * k->n3, q->x, sizeof(double) * (size_t)k->n3);
    memcpy(k->ptx + (size_t)k->np * k->n3, q->tx, sizeof(double) * (size_t)k->n3);
    k->np++;
    return 0;
}

/* the flat branch from alpha = 1 (the mesh's reference) to its instability, every state below it
 * kept; xc gets the flat state there, phi its lowest mode */
static int walk(sd_kl *k, double *xc, double *phi, char *err, size_t errlen)
{
    const double da = (k->in.alpha_max - 1.0) / k->in.steps;
    const sd_status st = sd_flatinst_walk(k->fi, k->m->x0, da, k->in.alpha_max, NULL, xc, &k->acf, &k->walk);
    if (st == SD_RANGE_END) {
        snprintf(err, errlen, "the flat state stays stable up to swim.alpha_max = %g: there is no band to escape across", k->in.alpha_max);
        return 1;
    }
    if (st != SD_OK || sd_flatinst_lowest_mode(k->fi, xc, phi)) { snprintf(err, errlen, "%s", k->fi->fb.err); return 1; }
    return 0;
}

/* the branch born at alpha_c,f on the side where alpha falls, through its fold and up the dome */
static int follow(sd_kl *k, const double *xc, const double *phi, char *err, size_t errlen)
{
    const int n3 = k->n3;
    const double tol = k->in.newton_tol, da = (k->in.alpha_max - 1.0) / k->in.steps, ds_max = sqrt(2.0) * da / 10.0, w = 1.0 / k->m->nv;
    double *buf = malloc(sizeof(double) * (size_t)n3 * 4);
    if (!buf) { snprintf(err, errlen, "out of memory"); return 1; }
    sd_bpoint P = {0, 0, buf, buf + n3}, Q = {0, 0, buf + 2 * n3, buf + 3 * n3};
    double n2 = 0, ninf = 0;
    for (int q = 0; q < n3; q++) { n2 += phi[q] * phi[q]; ninf = fmax(ninf, fabs(phi[q])); }
    n2 = sqrt(n2);
    char e[512] = "";
    sd_newton_info ni;
    int side = 0, rc = 0;
    /* the first step: the mode's largest displacement 1e-5 R, on each side until alpha falls (then
     * the steps grow by 1.5 each up to ds_max, so the saddle is sampled densely where it leaves the
     * flat state: its distance from it grows only as alpha_c,f - alpha at a transcritical point) */
    double h0 = 1e-5 * sqrt(w) * n2 / ninf;
    for (int sg = 1; sg >= -1 && !side; sg -= 2) {
        double h = h0;
        sd_status r = SD_NOT_CONVERGED;
        for (int tries = 0; r && tries < 8; tries++, h *= 0.5) {
            memcpy(P.x, xc, sizeof(double) * (size_t)n3);
            P.alpha = k->acf; P.ta = 0;
            for (int q = 0; q < n3; q++) P.tx[q] = sg * phi[q] / (n2 * sqrt(w));
            if (sd_branch_hessian(k->bd, k->acf, xc, e, sizeof e)) { r = SD_ERROR; break; }
            k->hessians++;
            r = sd_branch_arc_step(k->bd, &P, h, &Q, tol, &ni, e, sizeof e);
            k->hessians += ni.hessians;
        }
        if (!r && Q.alpha < k->acf) side = sg;
    }
    if (!side) {
        snprintf(err, errlen, "the branch born at alpha_c,f = %.8f does not turn to lower alpha on either side of the critical mode: the "
                 "bifurcation is supercritical, there is no band (frame.epsilon = 0?)", k->acf);
        rc = 1; goto done;
    }
    double lam;
    if (sd_branch_modes_current(k->bd, Q.x, 1, &lam, NULL, e, sizeof e) || keep(k, &Q, lam)) {
        snprintf(err, errlen, "the first point of the branch born at alpha_c,f: %s", e[0] ? e : "out of memory"); rc = 1; goto done;
    }
    k->hessians++;
    { sd_bpoint t = P; P = Q; Q = t; }
    double h = fmin(ds_max, 1.5 * h0);
    k->ifold = -1;
    int after_fold = 0;
    long nit = 0, nh = 0;
    for (int step = 0;; step++) {
        if (step > 4000) { snprintf(err, errlen, "the branch born at alpha_c,f: 4000 steps without passing alpha_c,f on the dome"); rc = 1; goto done; }
        int r = sd_branch_follow_step(k->bd, &P, &h, ds_max, cos(0.2), SD_FOLD_TURN_ANY, &Q, tol, &ni, &nit, &nh, e, sizeof e);
        if (r) { snprintf(err, errlen, "the branch born at alpha_c,f, at alpha = %.8f: %s", P.alpha, e[0] ? e : "the step did not converge"); rc = 1; goto done; }
        int fold = 0;
        if (k->ifold < 0 && P.ta * Q.ta < 0 && !after_fold) {
            if (sd_branch_fold(k->bd, &P, h, &Q, tol, 1e-10, e, sizeof e)) { snprintf(err, errlen, "the fold: %s", e); rc = 1; goto done; }
            fold = 1;
        }
        if (sd_branch_modes_current(k->bd, Q.x, 1, &lam, NULL, e, sizeof e) || keep(k, &Q, lam)) {
            snprintf(err, errlen, "the branch at alpha = %.8f: %s", Q.alpha, e[0] ? e : "out of memory"); rc = 1; goto done;
        }
        k->hessians++;
        if (fold) { k->ifold = k->np - 1; k->afold = Q.alpha; }
        if (Q.alpha < 1.0) { snprintf(err, errlen, "the branch born at alpha_c,f reaches alpha = 1 without a fold"); rc = 1; goto done; }
        if (k->ifold >= 0 && Q.alpha > k->acf + 2 * ds_max) break;
        { sd_bpoint t = P; P = Q; Q = t; }
        after_fold = fold;
        h = fmax(fmin(ds_max, 1.5 * h), fold ? 1e-3 * ds_max : 0.0);
    }
    k->hessians += nh;
done:
    free(buf);
    return rc;
}

sd_kl *sd_kl_create(const sd_kl_input *in, char *err, size_t errlen)
{
    sd_kl *k = calloc(1, sizeof *k);
    if (!k) { snprintf(err, errlen, "out of memory"); return NULL; }
    k->in = *in;
    k->m = in->m; k->md = in->md; k->sw = in->sw;
    const int n3 = k->n3 = 3 * in->m->nv;
    double *xc = malloc(sizeof(double) * (size_t)n3 * 2), *phi = xc ? xc + n3 : NULL;
    k->scratch = malloc(sizeof(double) * (size_t)n3);
    /* the flat branch: its tangent from the held workspace's Hessian, one eigenvalue per point */
    k->fi = sd_flatinst_create(k->md, SD_FLAT_TANGENT_HELD, 1, in->newton_tol);
    if (!xc || !k->scratch || !k->fi) { snprintf(err, errlen, "out of memory"); goto fail; }
    k->bf = k->fi->fb.held;
    k->bd = k->fi->fb.full;
    for (int mob = 0; mob < 2; mob++) {
        sd_bd_opts o = {1.0, mob, 1e-2, 0, 0.5, 1, 0, NULL};
        k->mob[mob] = sd_bd_create(k->sw, in->st, &o, err, errlen);
        if (!k->mob[mob]) goto fail;
    }
    if (walk(k, xc, phi, err, errlen) || follow(k, xc, phi, err, errlen)) goto fail;
    k->xc = xc;
    k->phi = phi;
    return k;
fail:
    free(xc);
    sd_kl_free(k);
    return NULL;
}

/* Newton at alpha from the kept point nearest in alpha among [i0, i1) whose lambda_min has the sign
 * want (-1 or +1): the tangent predictor first, the point itself if that fails. Returns SD_OK,
 * SD_NOT_CONVERGED (Newton from both) or SD_ERROR (no such point). */
static sd_status solve_from_branch(sd_kl *k, double alpha, int i0, int i1, int want, double *x, char *err, size_t errlen)
{
    const int n3 = k->n3;
    int best = -1;
    for (int i = i0; i < i1; i++)
        if ((want < 0 ? k->plam[i] < 0 : k->plam[i] > 0) && (best < 0 || fabs(k->pa[i] - alpha) < fabs(k->pa[best] - alpha))) best = i;
    if (best < 0) { snprintf(err, errlen, "no kept point of the %s part of the branch", want < 0 ? "unstable" : "stable"); return SD_ERROR; }
    const double *xb = k->px + (size_t)best * n3, *tb = k->ptx + (size_t)best * n3;
    sd_newton_info ni;
    char e[256] = "";
    for (int attempt = 0; attempt < 2; attempt++) {
        const double c = attempt == 0 && fabs(k->pta[best]) > 1e-3 ? (alpha - k->pa[best]) / k->pta[best] : 0.0;
        if (attempt == 1 && fabs(k->pta[best]) <= 1e-3) break;
        for (int q = 0; q < n3; q++) x[q] = xb[q] + c * tb[q];
        sd_status r = sd_branch_newton(k->bd, alpha, x, k->in.newton_tol, 40, &ni, e, sizeof e);
        k->hessians += ni.hessians;
        if (r == SD_OK) return SD_OK;
    }
    snprintf(err, errlen, "Newton at alpha = %.8f from the branch point at %.8f did not converge (|g| = %.3g) %s", alpha, k->pa[best], ni.gnorm, e);
    return SD_NOT_CONVERGED;
}

sd_status sd_kl_at(sd_kl *k, double alpha, sd_kl_point *pt, double *xout, char *err, size_t errlen)
{
    const int n3 = k->n3;
    if (!(alpha > k->afold && alpha < k->acf)) {
        snprintf(err, errlen, "alpha = %.8f lies outside the band (%.8f, %.8f)", alpha, k->afold, k->acf); return SD_RANGE_END;
    }
    double *buf = xout ? NULL : malloc(sizeof(double) * 3 * (size_t)n3);
    double *X = xout ? xout : buf;
    if (!X) { snprintf(err, errlen, "out of memory"); return SD_ERROR; }
    memset(pt, 0, sizeof *pt);
    pt->alpha = alpha;
    sd_status rc = SD_OK;
    char e[256] = "";
    /* the flat state: from the walk's last state below alpha */
    int iw = 0;
    for (int i = 0; i < k->walk.n; i++) if (k->walk.alpha[i] <= alpha) iw = i;
    double *xf = X, *xu = X + n3, *xd = X + 2 * n3;
    memcpy(xf, k->walk.x + (size_t)iw * n3, sizeof(double) * (size_t)n3);
    sd_newton_info ni;
    if ((rc = sd_branch_newton(k->bf, k->walk.alpha[iw], xf, k->in.newton_tol, 40, &ni, e, sizeof e)) || (rc = sd_flat_branch_at(&k->fi->fb, k->walk.alpha[iw], alpha, xf, NULL))) {
        snprintf(err, errlen, "the flat state at alpha = %.8f: %s", alpha, e[0] ? e : k->fi->fb.err); goto done;
    }
    if ((rc = solve_from_branch(k, alpha, 0, k->ifold, -1, xu, err, errlen)) || (rc = solve_from_branch(k, alpha, k->ifold + 1, k->np, +1, xd, err, errlen))) goto done;
    static const char *const what[3] = {"flat state", "saddle", "dome"};
    for (int s = 0; s < 3; s++) {
        const double *xs = X + (size_t)s * n3;
        double lam[2];
        int sign;
        sd_hess *hs = sd_branch_hess(k->bd);
        if (sd_branch_hessian(k->bd, alpha, xs, e, sizeof e) || sd_hess_logdet(hs, &pt->logdet[s], &sign, e, sizeof e) ||
            sd_branch_modes_current(k->bd, xs, 2, lam, NULL, e, sizeof e)) {
            snprintf(err, errlen, "the %s at alpha = %.8f: %s", what[s], alpha, e); rc = SD_ERROR; goto done;
        }
        k->hessians++;
        pt->lam[s] = lam[0];
        if (s == 1) pt->lam2_u = lam[1];
        if (s == 1 ? !(lam[0] < 0 && lam[1] > 0 && sign < 0) : !(lam[0] > 0 && sign > 0)) {
            snprintf(err, errlen, "the %s at alpha = %.8f has the lowest eigenvalues %.3g, %.3g (determinant sign %+d): not %s", what[s], alpha, lam[0], lam[1], sign,
                     s == 1 ? "a saddle of index 1" : "stable");
            rc = SD_ERROR; goto done;
        }
        sd_model_set_alpha(k->md, alpha);
        pt->E[s] = sd_model_energy(k->md, xs, NULL, NULL);
        pt->dz[s] = sd_shape_height(k->m, xs);
    }
    if (!(pt->dz[1] > pt->dz[0] && pt->dz[2] > pt->dz[1])) {
        snprintf(err, errlen, "at alpha = %.8f the heights of the flat state, saddle and dome are %.3g, %.3g, %.3g: not in that order (a state on another branch)",
                 alpha, pt->dz[0], pt->dz[1], pt->dz[2]);
        rc = SD_ERROR; goto done;
    }
    /* the saddle's growth rate under each mobility */
    {
        const double Z0[3] = {0, 0, 0};
        sd_model_set_alpha(k->md, alpha);
        sd_swimmer_set_state(k->sw, xu, Z0);
        for (int mob = 0; mob < 2; mob++) {
            double mu[2];
            if (sd_bd_growth_rates(k->mob[mob], 2, mu, e, sizeof e)) { snprintf(err, errlen, "the saddle's growth rate at alpha = %.8f: %s", alpha, e); rc = SD_ERROR; goto done; }
            pt->mu_u[mob] = mu[0];
            if (!(mu[0] > 0)) { snprintf(err, errlen, "the saddle at alpha = %.8f has no growing mode (largest rate %.3g)", alpha, mu[0]); rc = SD_ERROR; goto done; }
        }
    }
done:
    free(buf);
    return rc;
}

double sd_kl_prefactor(const sd_kl_point *pt, int well, int mob)
{
    return pt->mu_u[mob] / (2 * M_PI) * exp(0.5 * (pt->logdet[well] - pt->logdet[1]));
}
